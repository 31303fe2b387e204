package org.mobiface.core.anim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/**
 * Linear is the paper's equations 1 and 2 exactly; smooth keeps its keyframes and is monotone
 * between them. Expected values are worked out by hand from the phone times (1 sample = 1 ms).
 */
class KeyframeVisemeTrackTest {
    private static final int V2 = 1; // viseme2: aa
    private static final int V3 = 2; // viseme3: m

    // Keys: rest @0, viseme3 @0.100, viseme2 @0.180, rest @0.400, and the closing rest @0.500.
    private static final FaceAnimation LINEAR = animate("m", InterpolationMode.LINEAR);

    private static final FaceAnimation SMOOTH = animate("m", InterpolationMode.SMOOTH);

    private static final int V5 = 4; // viseme5: t

    // The same keys with a /t/, which holds no contact: smooth is then eased linear exactly.
    private static final FaceAnimation LINEAR_T = animate("t", InterpolationMode.LINEAR);

    private static final FaceAnimation SMOOTH_T = animate("t", InterpolationMode.SMOOTH);

    private static FaceAnimation animate(String consonant, InterpolationMode mode) {
        return TestUtterances.animate(
                TestUtterances.of("pau", 100, consonant, 80, "aa", 220, "pau", 100),
                AnimationOptions.builder().interpolation(mode).blink(false).build());
    }

    private static float[] at(FaceAnimation a, double t) {
        float[] w = new float[a.targetCount()];
        a.evaluate(t, w);
        return w;
    }

    private static void assertOnly(float[] w, int i, double wi, int j, double wj) {
        for (int k = 0; k < 16; k++) {
            double expected = k == i ? wi : k == j ? wj : 0;
            if (i == j && k == i) {
                expected = wi + wj;
            }
            assertEquals(expected, w[k], 1e-6, "viseme" + (k + 1));
        }
    }

    @Test
    void linearIsEquationsOneAndTwo() {
        // From rest (t0 = 0) to viseme3 (t1 = 0.1): rest adds nothing, viseme3 = ω.
        assertOnly(at(LINEAR, 0.0), V3, 0, V3, 0);
        assertOnly(at(LINEAR, 0.05), V3, 0.5, V3, 0); // ω = 0.05 / 0.1
        assertOnly(at(LINEAR, 0.075), V3, 0.75, V3, 0);
        // viseme3 (0.1) to viseme2 (0.18): 1 − ω and ω.
        assertOnly(at(LINEAR, 0.1), V3, 1, V2, 0);
        assertOnly(at(LINEAR, 0.12), V3, 0.75, V2, 0.25); // ω = 0.02 / 0.08
        assertOnly(at(LINEAR, 0.16), V3, 0.25, V2, 0.75); // ω = 0.06 / 0.08
        // viseme2 (0.18) to rest (0.4): viseme2 = 1 − ω.
        assertOnly(at(LINEAR, 0.18), V2, 1, V2, 0);
        assertOnly(at(LINEAR, 0.29), V2, 0.5, V2, 0); // ω = 0.11 / 0.22
        assertOnly(at(LINEAR, 0.345), V2, 0.25, V2, 0); // ω = 0.165 / 0.22
        // Rest to rest, and after the end.
        assertOnly(at(LINEAR, 0.45), V2, 0, V2, 0);
        assertOnly(at(LINEAR, 0.5), V2, 0, V2, 0);
    }

    @Test
    void theEndClosesOnARestKeyframeAtTheLastPhoneEnd() {
        // No trailing pause: viseme2 (0.08) fades to the closing rest key at 0.3.
        FaceAnimation a =
                TestUtterances.animate(
                        TestUtterances.of("m", 80, "aa", 220),
                        TestUtterances.options(InterpolationMode.LINEAR, BlendMode.PAPER));
        assertOnly(at(a, 0.0), V3, 1, V3, 0);
        assertOnly(at(a, 0.19), V2, 0.5, V2, 0); // ω = 0.11 / 0.22
        assertOnly(at(a, 0.3), V2, 0, V2, 0);
    }

    @Test
    void equalVisemesInARowAddUpToOne() {
        FaceAnimation a =
                TestUtterances.animate(
                        TestUtterances.of("m", 50, "b", 50, "pau", 50),
                        TestUtterances.options(InterpolationMode.LINEAR, BlendMode.LAYERED));
        assertOnly(at(a, 0.025), V3, 1, V3, 0);
    }

    @Test
    void timeIsClamped() {
        assertOnly(at(LINEAR, -3), V3, 0, V3, 0);
        assertOnly(at(LINEAR, Double.NaN), V3, 0, V3, 0);
        assertEquals(0.5, LINEAR.durationSeconds(), 1e-12);
        float[] end = at(LINEAR, 0.5);
        float[] past = at(LINEAR, 99);
        for (int k = 0; k < end.length; k++) {
            assertEquals(end[k], past[k]);
        }
    }

    @Test
    void smoothMatchesLinearAtKeyframesAndHalfway() {
        double[] keys = {0.0, 0.1, 0.18, 0.4, 0.5};
        for (double k : keys) {
            float[] l = at(LINEAR_T, k);
            float[] s = at(SMOOTH_T, k);
            for (int i = 0; i < 16; i++) {
                assertEquals(l[i], s[i], 1e-6, "t=" + k + " viseme" + (i + 1));
            }
        }
        // smoothstep(0.5) = 0.5, smoothstep(0.25) = 0.15625
        assertOnly(at(SMOOTH_T, 0.14), V5, 0.5, V2, 0.5);
        assertOnly(at(SMOOTH_T, 0.12), V5, 1 - 0.15625, V2, 0.15625);
    }

    @Test
    void smoothIsMonotoneBetweenKeyframes() {
        // viseme5 falls and viseme2 rises between 0.1 and 0.18; viseme2 falls until 0.4.
        float prev3 = 2;
        float prev2 = -1;
        for (int i = 0; i <= 400; i++) {
            float[] w = at(SMOOTH_T, 0.1 + 0.08 * i / 400);
            assertTrue(w[V5] <= prev3 && w[V2] >= prev2, "at step " + i);
            prev3 = w[V5];
            prev2 = w[V2];
        }
        float prev = 2;
        for (int i = 0; i <= 400; i++) {
            float[] w = at(SMOOTH_T, 0.18 + 0.22 * i / 400);
            assertTrue(w[V2] <= prev, "at step " + i);
            prev = w[V2];
        }
        assertEquals(1f, at(SMOOTH_T, 0.18)[V2], 1e-6);
    }

    @Test
    void smoothHoldsTheClosureOverTheWholePhoneAndLinearStaysThePaper() {
        // /m/ from 0.100 to 0.180: smooth holds viseme3 at 1 throughout, every other viseme 0.
        for (int i = 0; i <= 80; i++) {
            assertOnly(at(SMOOTH, 0.1 + 0.08 * i / 80.0 - (i == 80 ? 1e-9 : 0)), V3, 1, V3, 0);
        }
        // and eases in before it, from the previous centre on (no jump)
        assertTrue(at(SMOOTH, 0.07)[V3] > at(LINEAR, 0.07)[V3]);
        // linear is still equations 1 and 2 inside the phone
        assertOnly(at(LINEAR, 0.12), V3, 0.75, V2, 0.25);
    }
}
