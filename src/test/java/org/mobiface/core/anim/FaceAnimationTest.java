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
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;

/**
 * The whole animation: target layout, invariants over random utterances, determinism, no
 * allocation.
 */
class FaceAnimationTest {
    private static final int V = 16;

    @Test
    void targetsAreVisemesThenEmotionsThenBlinkThenTheLipsTogetherVariants() {
        FaceAnimation a =
                TestUtterances.animate(TestUtterances.of("pau", 100), AnimationOptions.defaults());
        assertEquals(V + 13, a.targetCount());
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
                        }
                        assertTrue(visemes <= 1 + 1e-5, o + " t=" + t + " viseme sum " + visemes);
                        if (blend == BlendMode.PAPER) {
                            assertTrue(all <= 1.0, o + " t=" + t + " sum " + all);
                        } else {
                            assertTrue(
                                    emotions <= 1 + 1e-5, o + " t=" + t + " emotions " + emotions);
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
                long before = threads.getCurrentThreadAllocatedBytes();
                for (int i = 0; i < 200_000; i++) {
                    a.evaluate((i % 1000) * step, w);
                }
                long allocated = threads.getCurrentThreadAllocatedBytes() - before;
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
            }
        }
    }
}
