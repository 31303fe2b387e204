package org.mobiface.core.align;

/**
 * Dynamic time warping of two feature sequences (Sakoe and Chiba, "Dynamic programming algorithm
 * optimization for spoken word recognition", IEEE Trans. ASSP 26(1), 1978), in bounded memory by
 * the multi-resolution scheme of FastDTW (Salvador and Chan, "Toward accurate dynamic time warping
 * in linear time and space", Intelligent Data Analysis 11(5), 2007).
 *
 * <p>Local distance: Euclidean between feature rows. Steps (1,0), (0,1), (1,1), each adding the
 * distance of the cell entered (the "symmetric1" pattern aeneas uses); the path runs from (0,0) to
 * (n-1,m-1). Sequences whose cost matrix has at most {@value #FULL_CELLS} cells are aligned
 * exactly; longer ones are halved (neighbouring rows averaged), aligned recursively, and the coarse
 * path, projected to the full resolution and widened by {@code radius} cells on every side, is the
 * search window at full resolution. Memory and time are then O((n + m) · radius) instead of O(n ·
 * m): one hour of audio at 5 ms frames and radius 20 needs about 80 MB, not 2.6 TB.
 *
 * <p>Stages: {@link #align} → {@link #coarsen} → {@link #projectWindow} → {@link #windowed}. The
 * accumulated cost is kept per window row (jagged arrays); the path is traced back from it without
 * a second matrix. Thread-safe (no state).
 */
public final class Dtw {
    /** Cost matrices up to this size are computed in full (4 MB of floats). */
    static final long FULL_CELLS = 1L << 20;

    private Dtw() {}

    /** The optimal path (within the multi-resolution window) from (0,0) to (n-1,m-1). */
    public static WarpPath align(float[][] a, float[][] b, int radius) {
        if (a.length == 0 || b.length == 0) {
            throw new IllegalArgumentException("empty sequence: " + a.length + " x " + b.length);
        }
        if ((long) a.length * b.length <= FULL_CELLS || a.length < 4 || b.length < 4) {
            int[] lo = new int[a.length];
            int[] hi = new int[a.length];
            java.util.Arrays.fill(hi, b.length - 1);
            return windowed(a, b, lo, hi);
        }
        WarpPath coarse = align(coarsen(a), coarsen(b), radius);
        int[][] window = projectWindow(coarse, a.length, b.length, radius);
        return windowed(a, b, window[0], window[1]);
    }

    /** Halves the sequence: row k is the mean of rows 2k and 2k+1. */
    static float[][] coarsen(float[][] a) {
        int n = (a.length + 1) / 2;
        int d = a[0].length;
        float[][] c = new float[n][d];
        for (int k = 0; k < n; k++) {
            int i = 2 * k;
            if (i + 1 < a.length) {
                for (int f = 0; f < d; f++) {
                    c[k][f] = 0.5f * (a[i][f] + a[i + 1][f]);
                }
            } else {
                System.arraycopy(a[i], 0, c[k], 0, d);
            }
        }
        return c;
    }

    /**
     * The cells of the coarse path at full resolution, widened by radius: for each row i of the
     * fine matrix the column range {@code [lo[i], hi[i]]}.
     */
    static int[][] projectWindow(WarpPath coarse, int n, int m, int radius) {
        int[] lo = new int[n];
        int[] hi = new int[n];
        java.util.Arrays.fill(lo, Integer.MAX_VALUE);
        java.util.Arrays.fill(hi, -1);
        for (int k = 0; k < coarse.length(); k++) {
            int i0 = 2 * coarse.a(k);
            int j0 = 2 * coarse.b(k);
            for (int i = i0; i < Math.min(i0 + 2, n); i++) {
                lo[i] = Math.min(lo[i], j0);
                hi[i] = Math.max(hi[i], Math.min(j0 + 1, m - 1));
            }
        }
        // Rows past the coarse path (odd n) inherit the last row's range.
        for (int i = 1; i < n; i++) {
            if (hi[i] < 0) {
                lo[i] = lo[i - 1];
                hi[i] = hi[i - 1];
            }
        }
        int[] wlo = new int[n];
        int[] whi = new int[n];
        for (int i = 0; i < n; i++) {
            int l = Integer.MAX_VALUE;
            int h = -1;
            for (int k = Math.max(0, i - radius); k <= Math.min(n - 1, i + radius); k++) {
                l = Math.min(l, lo[k]);
                h = Math.max(h, hi[k]);
            }
            wlo[i] = Math.max(0, l - radius);
            whi[i] = Math.min(m - 1, h + radius);
        }
        wlo[0] = 0;
        whi[n - 1] = m - 1;
        return new int[][] {wlo, whi};
    }

    /** Exact DTW restricted to the window {@code [lo[i], hi[i]]} of each row. */
    static WarpPath windowed(float[][] a, float[][] b, int[] lo, int[] hi) {
        int n = a.length;
        float[][] acc = new float[n][];
        for (int i = 0; i < n; i++) {
            float[] row = new float[hi[i] - lo[i] + 1];
            acc[i] = row;
            for (int j = lo[i]; j <= hi[i]; j++) {
                double d = distance(a[i], b[j]);
                double best;
                if (i == 0 && j == 0) {
                    best = 0;
                } else {
                    best = Double.POSITIVE_INFINITY;
                    if (j > lo[i]) {
                        best = row[j - 1 - lo[i]];
                    }
                    if (i > 0) {
                        best = Math.min(best, at(acc, lo, hi, i - 1, j));
                        best = Math.min(best, at(acc, lo, hi, i - 1, j - 1));
                    }
                }
                row[j - lo[i]] = (float) (best + d);
            }
        }
        int m1 = b.length - 1;
        if (Float.isInfinite(at(acc, lo, hi, n - 1, m1))) {
            throw new IllegalStateException("the DTW window does not connect the corners");
        }
        // Trace back.
        int cap = n + b.length;
        int[] pa = new int[cap];
        int[] pb = new int[cap];
        int len = 0;
        int i = n - 1;
        int j = m1;
        double total = at(acc, lo, hi, i, j);
        while (true) {
            pa[len] = i;
            pb[len] = j;
            len++;
            if (i == 0 && j == 0) {
                break;
            }
            float diag = i > 0 && j > 0 ? at(acc, lo, hi, i - 1, j - 1) : Float.POSITIVE_INFINITY;
            float up = i > 0 ? at(acc, lo, hi, i - 1, j) : Float.POSITIVE_INFINITY;
            float left = j > 0 ? at(acc, lo, hi, i, j - 1) : Float.POSITIVE_INFINITY;
            if (diag <= up && diag <= left) {
                i--;
                j--;
            } else if (up <= left) {
                i--;
            } else {
                j--;
            }
        }
        int[] ra = new int[len];
        int[] rb = new int[len];
        for (int k = 0; k < len; k++) {
            ra[k] = pa[len - 1 - k];
            rb[k] = pb[len - 1 - k];
        }
        return new WarpPath(ra, rb, total);
    }

    private static float at(float[][] acc, int[] lo, int[] hi, int i, int j) {
        if (i < 0 || j < lo[i] || j > hi[i]) {
            return Float.POSITIVE_INFINITY;
        }
        return acc[i][j - lo[i]];
    }

    static double distance(float[] x, float[] y) {
        double s = 0;
        for (int f = 0; f < x.length; f++) {
            double d = x[f] - y[f];
            s += d * d;
        }
        return Math.sqrt(s);
    }
}
