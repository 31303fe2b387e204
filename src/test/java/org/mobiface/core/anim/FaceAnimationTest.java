package org.mobiface.core.anim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.management.ManagementFactory;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.script.Emotion;
import org.mobiface.core.speech.EmotionSpan;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;

/**
 * The whole animation: target layout, invariants over random utterances, determinism, no
 * allocation.
 */
class FaceAnimationTest {
    private static final int V = 16;

    @Test
    void targetsAreVisemesThenEmotionsThenBlinkThenTheLipsTogetherVariantsThenTheUpperFaces() {
        FaceAnimation a =
                TestUtterances.animate(TestUtterances.of("pau", 100), AnimationOptions.defaults());
        assertEquals(V + 19, a.targetCount());
        assertEquals("viseme1", a.targetNames().get(0));
        assertEquals(
                List.of("anger", "disgust", "joy", "fear", "surprise", "sadness", "blink"),
                a.targetNames().subList(V, V + 7));
        assertEquals(
                List.of(
                        "angerClosed",
                        "disgustClosed",
                        "joyClosed",
                        "fearClosed",
                        "surpriseClosed",
                        "sadnessClosed"),
                a.targetNames().subList(V + 7, V + 13));
        assertEquals(
                List.of(
                        "angerUpper",
                        "disgustUpper",
                        "joyUpper",
                        "fearUpper",
                        "surpriseUpper",
                        "sadnessUpper"),
                a.targetNames().subList(V + 13, V + 19));
        assertEquals(V + 2, a.targetIndex("joy"));
        assertEquals(-1, a.targetIndex("neutral"));
    }

    @Test
    void defaultsAreCoarticulatedLayeredSeedZeroBlinking() {
        AnimationOptions d = AnimationOptions.defaults();
        assertEquals(InterpolationMode.COARTICULATED, d.interpolation());
        assertEquals(BlendMode.LAYERED, d.blend());
        assertEquals(0, d.seed());
        assertTrue(d.blink());
        assertEquals("neutral", d.silenceTarget());
        assertEquals(d, d.toBuilder().build());
    }

    @Test
    void weightsStayInUnitRangeAndSumsObeyTheBlendForRandomUtterances() {
        for (long seed = 0; seed < 40; seed++) {
            Utterance u = TestUtterances.random(seed);
            for (InterpolationMode mode : InterpolationMode.values()) {
                for (BlendMode blend : BlendMode.values()) {
                    AnimationOptions o =
                            AnimationOptions.builder()
                                    .interpolation(mode)
                                    .blend(blend)
                                    .seed(seed)
                                    .build();
                    FaceAnimation a = TestUtterances.animate(u, o);
                    float[] w = new float[a.targetCount()];
                    for (double t = -0.1; t <= a.durationSeconds() + 0.1; t += 0.0047) {
                        a.evaluate(t, w);
                        double visemes = 0;
                        double emotions = 0;
                        double wholeEmotions = 0; // each emotion with its two parts
                        double all = 0;
                        for (int i = 0; i < w.length; i++) {
                            assertTrue(
                                    w[i] >= 0 && w[i] <= 1, o + " t=" + t + " w" + i + "=" + w[i]);
                            all += w[i];
                            if (i < V) {
                                visemes += w[i];
                            } else if (i < V + 6) {
                                emotions += w[i];
                            }
                            if (i >= V && i < V + 6 || i >= V + 7) {
                                wholeEmotions += w[i];
                            }
                        }
                        assertTrue(visemes <= 1 + 1e-5, o + " t=" + t + " viseme sum " + visemes);
                        if (blend == BlendMode.PAPER) {
                            assertTrue(all <= 1.0, o + " t=" + t + " sum " + all);
                        } else {
                            assertTrue(
                                    emotions <= 1 + 1e-5, o + " t=" + t + " emotions " + emotions);
                            assertTrue(
                                    wholeEmotions <= 1 + 1e-5,
                                    o + " t=" + t + " emotions with parts " + wholeEmotions);
                        }
                        if (blend == BlendMode.PAPER) {
                            for (int i = V + 13; i < V + 19; i++) {
                                assertEquals(0f, w[i], o + " t=" + t + " paper upper part");
                            }
                        }
                    }
                    if (mode == InterpolationMode.COARTICULATED && blend == BlendMode.LAYERED) {
                        CoarticulatedVisemeTrackTest.assertContactAtCentres(
                                u, a, "b", "m", "p", "em", "f", "v");
                    }
                }
            }
        }
    }

    @Test
    void sameInputsAndSeedGiveIdenticalWeights() {
        Utterance u = TestUtterances.random(99);
        for (InterpolationMode mode : InterpolationMode.values()) {
            AnimationOptions o = AnimationOptions.builder().interpolation(mode).seed(5).build();
            FaceAnimation a = TestUtterances.animate(u, o);
            FaceAnimation b = TestUtterances.animate(TestUtterances.random(99), o);
            float[] wa = new float[a.targetCount()];
            float[] wb = new float[b.targetCount()];
            for (double t = 0; t <= a.durationSeconds(); t += 0.01) {
                a.evaluate(t, wa);
                b.evaluate(t, wb);
                assertArrayEquals(wa, wb, "t=" + t);
            }
        }
    }

    @Test
    void evaluateAllocatesNothing() {
        com.sun.management.ThreadMXBean threads =
                (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        assertTrue(threads.isThreadAllocatedMemorySupported());
        threads.setThreadAllocatedMemoryEnabled(true);
        // Control: the counter sees a small allocation.
        long start = threads.getCurrentThreadAllocatedBytes();
        float[] control = new float[1000];
        assertTrue(threads.getCurrentThreadAllocatedBytes() - start >= 4000, "counter works");
        assertEquals(1000, control.length);
        Utterance u = TestUtterances.random(7);
        for (InterpolationMode mode : InterpolationMode.values()) {
            for (BlendMode blend : BlendMode.values()) {
                FaceAnimation a = TestUtterances.animate(u, TestUtterances.options(mode, blend));
                float[] w = new float[a.targetCount()];
                double step = a.durationSeconds() / 997;
                for (int i = 0; i < 20_000; i++) { // warm up: let the JIT settle
                    a.evaluate((i % 1000) * step, w);
                }
                // The least of five rounds: a call that allocates shows in every round (200,000
                // calls), while the JIT's own one-off work (a recompilation under load allocated
                // 1440 bytes once) shows in one at most.
                long allocated = Long.MAX_VALUE;
                for (int round = 0; round < 5; round++) {
                    long before = threads.getCurrentThreadAllocatedBytes();
                    for (int i = 0; i < 200_000; i++) {
                        a.evaluate((i % 1000) * step, w);
                    }
                    allocated =
                            Math.min(allocated, threads.getCurrentThreadAllocatedBytes() - before);
                }
                assertTrue(allocated < 1024, mode + "/" + blend + ": " + allocated + " bytes");
            }
        }
    }

    @Test
    void keysMustLineUpWithPhones() {
        Utterance u = TestUtterances.of("pau", 100, "m", 50);
        List<TimedLabel> keys = TestUtterances.keys(u);
        List<TimedLabel> tooFew = keys.subList(0, 1);
        assertThrows(
                IllegalArgumentException.class,
                () ->
                        FaceAnimation.build(
                                u, tooFew, TestUtterances.VISEMES, AnimationOptions.defaults()));
        List<TimedLabel> shifted = new ArrayList<>(keys);
        shifted.set(1, shifted.get(1).shifted(1));
        assertThrows(
                IllegalArgumentException.class,
                () ->
                        FaceAnimation.build(
                                u, shifted, TestUtterances.VISEMES, AnimationOptions.defaults()));
    }

    @Test
    void unknownTargetIsAOneLineUserError() {
        Utterance u = TestUtterances.of("pau", 100, "m", 50);
        List<TimedLabel> keys = new ArrayList<>(TestUtterances.keys(u));
        keys.set(1, new TimedLabel("lips", 100, 150));
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () ->
                                FaceAnimation.build(
                                        u,
                                        keys,
                                        TestUtterances.VISEMES,
                                        AnimationOptions.defaults()));
        assertTrue(e.getMessage().contains("key 1"), e.getMessage());
        assertTrue(e.getMessage().contains("'lips'"), e.getMessage());
    }

    @Test
    void targetNamesMustBeDistinct() {
        Utterance u = TestUtterances.of("pau", 100);
        List<TimedLabel> keys = TestUtterances.keys(u);
        assertThrows(
                IllegalArgumentException.class,
                () -> FaceAnimation.build(u, keys, List.of("a", "a"), AnimationOptions.defaults()));
        assertThrows(
                IllegalArgumentException.class,
                () -> FaceAnimation.build(u, keys, List.of("joy"), AnimationOptions.defaults()));
        assertThrows(
                IllegalArgumentException.class,
                () ->
                        FaceAnimation.build(
                                u, keys, List.of("neutral"), AnimationOptions.defaults()));
    }

    @Test
    void customSilenceTargetIsRest() {
        Utterance u = TestUtterances.of("pau", 100, "m", 100);
        List<TimedLabel> keys = new ArrayList<>();
        keys.add(new TimedLabel("sil", 0, 100));
        keys.add(new TimedLabel("viseme3", 100, 200));
        FaceAnimation a =
                FaceAnimation.build(
                        u,
                        keys,
                        TestUtterances.VISEMES,
                        AnimationOptions.builder()
                                .interpolation(InterpolationMode.LINEAR)
                                .silenceTarget("sil")
                                .blink(false)
                                .build());
        float[] w = new float[a.targetCount()];
        a.evaluate(0.05, w);
        assertEquals(0.5f, w[2], 1e-6f);
    }

    /**
     * The emulator's preview keys (issue 9): under paper the overlay is followed by the paper's
     * rule again, so the sum of all weights stays at most 1 with a full preview during speech;
     * under layered the previewed emotion reads at the preview's level. The lips-together split
     * after it keeps both.
     */
    @Test
    void anEmotionPreviewUnderPaperKeepsTheSumOfAllWeightsAtMostOne() {
        for (long seed = 0; seed < 10; seed++) {
            Utterance u = TestUtterances.random(seed);
            FaceAnimation paper =
                    TestUtterances.animate(
                            u, AnimationOptions.builder().blend(BlendMode.PAPER).build());
            FaceAnimation layered = TestUtterances.animate(u, AnimationOptions.defaults());
            int surprise = paper.targetIndex("surprise");
            int closed = paper.targetIndex("surpriseClosed");
            int upper = paper.targetIndex("surpriseUpper");
            float[] w = new float[paper.targetCount()];
            for (double t = 0; t < paper.durationSeconds(); t += 0.013) {
                paper.evaluate(t, w, surprise, 1f);
                double sum = 0;
                for (float x : w) {
                    assertTrue(x >= 0 && x <= 1, "weight " + x);
                    sum += x;
                }
                assertTrue(sum <= 1 + 1e-5, "paper sum with the preview at " + t + ": " + sum);
                layered.evaluate(t, w, surprise, 1f);
                assertEquals(1f, w[surprise] + w[closed], 1e-5f, "layered preview at " + t);
                assertEquals(0f, w[upper], 1e-5f, "a full preview is the whole face");
            }
        }
    }

    /**
     * Under layered the speech attenuation takes only the emotion's lower face: at every time the
     * emotion and its lips-together variant together carry (1 − 0.5·S) of the emotion's weight, S
     * the viseme sum, and the upper-face part the rest, so the three add up to the weight the
     * emotion has without speech (its ramps, the same utterance with every phone silent).
     */
    @Test
    void underLayeredTheUpperFaceKeepsTheWholeEmotionAndTheLowerFaceGivesWay() {
        List<EmotionSpan> joy08 = List.of(new EmotionSpan(Emotion.JOY, 0.8, 0, 1280));
        Utterance joyful =
                TestUtterances.of(joy08, "pau", 300, "aa", 200, "m", 80, "aa", 300, "pau", 400);
        Utterance silent = TestUtterances.of(joy08, "pau", 1280);
        AnimationOptions o = AnimationOptions.builder().blink(false).build();
        FaceAnimation a = TestUtterances.animate(joyful, o);
        FaceAnimation alone = TestUtterances.animate(silent, o);
        int joy = a.targetIndex("joy");
        int closed = a.targetIndex("joyClosed");
        int upper = a.targetIndex("joyUpper");
        float[] w = new float[a.targetCount()];
        float[] wAlone = new float[alone.targetCount()];
        int speaking = 0;
        for (double t = 0; t < a.durationSeconds(); t += 0.01) {
            a.evaluate(t, w);
            alone.evaluate(t, wAlone);
            double s = 0;
            for (int i = 0; i < V; i++) {
                s += w[i];
            }
            double whole = wAlone[joy];
            assertEquals(0f, wAlone[upper], "no speech, no split");
            assertEquals(whole, w[joy] + w[closed] + w[upper], 1e-5, "t=" + t);
            assertEquals(whole * (1 - 0.5 * s), w[joy] + w[closed], 1e-5, "t=" + t);
            if (s > 0.99 && whole > 0.7) {
                assertEquals(0.4, w[upper], 0.01, "half the joy in the upper part at " + t);
                speaking++;
            }
        }
        assertTrue(speaking >= 5, "frames of full articulation: " + speaking);
    }
}
