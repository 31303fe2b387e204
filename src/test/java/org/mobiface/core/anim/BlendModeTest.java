package org.mobiface.core.anim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;

/** The blend rules on hand-made raw weights: 2 visemes, 6 emotions, blink (9 targets). */
class BlendModeTest {
    @Test
    void namesRoundTrip() {
        assertEquals(BlendMode.PAPER, BlendMode.fromName("paper"));
        assertEquals(BlendMode.LAYERED, BlendMode.fromName("LAYERED"));
        InvalidInputException e =
                assertThrows(InvalidInputException.class, () -> BlendMode.fromName("add"));
        assertEquals("--blend", e.field());
        assertEquals("expected paper or layered", e.reason());
    }

    @Test
    void paperScalesEverythingAlikeWhenTheSumExceedsOne() {
        float[] w = {0.6f, 0.4f, 0, 0, 0.5f, 0, 0, 0, 0.5f}; // sum 2
        BlendMode.PAPER.apply(w, 2, 6, 9, 0f);
        assertArrayEquals(new float[] {0.3f, 0.2f, 0, 0, 0.25f, 0, 0, 0, 0.25f}, w, 1e-6f);
        double sum = 0;
        for (float x : w) {
            sum += x;
        }
        assertTrue(sum <= 1.0, "sum " + sum);
    }

    @Test
    void paperLeavesASumBelowOneAlone() {
        float[] w = {0.2f, 0.3f, 0, 0, 0.1f, 0, 0, 0, 0.3f};
        float[] before = w.clone();
        BlendMode.PAPER.apply(w, 2, 6, 9, 0f);
        assertArrayEquals(before, w);
    }

    @Test
    void layeredCapsEmotionsAndHalvesThemUnderFullSpeechButLeavesBlink() {
        float[] w = {1f, 0, 0.8f, 0, 0.8f, 0, 0, 0, 1f}; // emotions sum 1.6, speech 1
        BlendMode.LAYERED.apply(w, 2, 6, 9, 0f);
        assertEquals(1f, w[0]);
        assertEquals(0.25f, w[2], 1e-6f); // 0.8 / 1.6 * (1 - 0.5)
        assertEquals(0.25f, w[4], 1e-6f);
        assertEquals(1f, w[8]);
    }

    @Test
    void layeredKeepsEmotionInFullWithoutSpeech() {
        float[] w = {0, 0, 0, 0, 0.7f, 0, 0, 0, 0};
        BlendMode.LAYERED.apply(w, 2, 6, 9, 0f);
        assertEquals(0.7f, w[4]);
    }

    @Test
    void roundingAndNaNAreClampedIntoUnitRange() {
        float[] w = {1.0000001f, Float.NaN, -0f, 0, 0, 0, 0, 0, -1e-9f};
        BlendMode.LAYERED.apply(w, 2, 6, 9, 0f);
        for (float x : w) {
            assertTrue(x >= 0 && x <= 1, "weight " + x);
        }
    }
}
