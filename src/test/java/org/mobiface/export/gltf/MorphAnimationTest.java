package org.mobiface.export.gltf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class MorphAnimationTest {
    @Test
    void sparseKeepsOnlyTheCornersOfPiecewiseLinearWeights() {
        // Target 0 ramps up over keys 0-10 and holds; target 1 holds then drops at 15-20.
        int n = 21;
        float[] t = new float[n];
        float[] w = new float[n * 2];
        for (int k = 0; k < n; k++) {
            t[k] = k / 30f;
            w[2 * k] = Math.min(1f, k / 10f);
            w[2 * k + 1] = k < 15 ? 0.5f : 0.5f - 0.1f * (k - 15);
        }
        MorphAnimation s = new MorphAnimation("a", t, w, 2, null).sparse(1e-4);
        float[] kept = s.times();
        assertEquals(4, kept.length, "keys 0, 10, 15, 20");
        assertEquals(t[10], kept[1]);
        assertEquals(t[15], kept[2]);
    }

    @Test
    void sparseStaysWithinItsErrorEverywhere() {
        Random r = new Random(7);
        int n = 300;
        int targets = 5;
        float[] t = new float[n];
        float[] w = new float[n * targets];
        for (int k = 0; k < n; k++) {
            t[k] = k / 30f;
            for (int j = 0; j < targets; j++) {
                w[k * targets + j] =
                        (float)
                                (0.5
                                        + 0.5 * Math.sin(k * 0.02 * (j + 1))
                                        + 0.0005 * r.nextGaussian());
            }
        }
        MorphAnimation dense = new MorphAnimation("a", t, w, targets, null);
        MorphAnimation sparse = dense.sparse(0.01);
        assertTrue(sparse.keyCount() < n / 2, sparse.keyCount() + " keys");
        for (int step = 0; step < 10 * n; step++) {
            double time = step / (10.0 * 30.0); // ten samples per key interval
            for (int j = 0; j < targets; j++) {
                assertEquals(dense.sample(time, j), sparse.sample(time, j), 0.01 + 1e-6);
            }
        }
    }

    @Test
    void keyTimesMustIncrease() {
        assertThrows(
                IllegalArgumentException.class,
                () -> new MorphAnimation("a", new float[] {0, 0}, new float[2], 1, null));
    }
}
