package org.mobiface.core.align;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** DTW finds a known warp; the multi-resolution path equals the full one on a long sequence. */
class DtwTest {
    /**
     * A random walk of 3-D features, smooth enough that neighbouring frames resemble each other.
     */
    private static float[][] walk(int n, long seed) {
        Random r = new Random(seed);
        float[][] a = new float[n][3];
        float[] x = new float[3];
        for (int i = 0; i < n; i++) {
            for (int f = 0; f < 3; f++) {
                x[f] += (float) r.nextGaussian();
                a[i][f] = x[f];
            }
        }
        return a;
    }

    /** b = a played with frame i of a at time warp(i): a piecewise tempo change. */
    private static float[][] warped(float[][] a, int[] where) {
        int m = where[a.length - 1] + 1;
        float[][] b = new float[m][];
        int i = 0;
        for (int j = 0; j < m; j++) {
            while (i + 1 < a.length && where[i + 1] <= j) {
                i++;
            }
            b[j] = a[i].clone();
        }
        return b;
    }

    @Test
    void aStretchedCopyIsFoundExactly() {
        float[][] a = walk(300, 1);
        int[] where = new int[a.length];
        for (int i = 0; i < a.length; i++) {
            where[i] = i < 150 ? 2 * i : 300 + (i - 150); // half speed, then normal
        }
        float[][] b = warped(a, where);
        WarpPath p = Dtw.align(a, b, 5);
        int[][] cols = p.columnsPerRow(a.length);
        for (int i = 0; i < a.length; i++) {
            assertEquals(where[i], cols[0][i], "first column of row " + i);
        }
        assertEquals(0.0, p.cost(), 1e-9);
    }

    @Test
    void multiResolutionMatchesTheFullMatrix() {
        float[][] a = walk(2000, 2);
        int[] where = new int[a.length];
        double t = 0;
        Random r = new Random(3);
        for (int i = 0; i < a.length; i++) {
            where[i] = (int) t;
            t += 0.7 + 0.6 * r.nextDouble();
        }
        float[][] b = warped(a, where);
        for (float[] row : b) {
            row[0] += 0.3f * (float) r.nextGaussian(); // not a perfect copy
        }
        assertTrue((long) a.length * b.length > Dtw.FULL_CELLS, "takes the multi-resolution path");
        WarpPath fast = Dtw.align(a, b, 20);
        int[] lo = new int[a.length];
        int[] hi = new int[a.length];
        java.util.Arrays.fill(hi, b.length - 1);
        WarpPath full = Dtw.windowed(a, b, lo, hi);
        assertEquals(full.cost(), fast.cost(), 1e-3 * full.cost(), "same optimum");
    }

    @Test
    void theBoundaryMapIsMonotoneAndSpansBothEnds() {
        float[][] a = walk(50, 4);
        float[][] b = walk(80, 5);
        WarpPath p = Dtw.align(a, b, 5);
        double[] map = ForcedAligner.boundaryMap(p, a.length, b.length);
        assertEquals(0, map[0]);
        assertEquals(b.length, map[a.length]);
        for (int k = 1; k <= a.length; k++) {
            assertTrue(map[k] >= map[k - 1], "monotone at " + k);
        }
    }
}
