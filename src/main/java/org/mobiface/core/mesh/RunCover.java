package org.mobiface.core.mesh;

import java.util.Arrays;

/**
 * Which parts of a blend's output the targets' runs cover, for {@link FixedPointBlender}, fixed
 * once per model so that a frame plans nothing: the intervals some target's run covers ({@link
 * #touchedStart}: the blend accumulates there with guard bits; elsewhere the output is the 16.16
 * base whatever the weights), and for each target t the touched intervals its own runs leave out
 * ({@link #shiftedStart}: where the guard bits are dropped after the passes when t's pass comes
 * last and drops them itself as it adds). Both are lists of {@code [start, end)} in output
 * components, increasing, adjacent intervals merged. The default head (36 targets): 2 touched
 * intervals (74 % of the components) and up to 4 per target at its 922-triangle level, 14 (59 %)
 * and up to 46 on the master.
 *
 * <p>Built by cutting the output at every boundary of every target's runs into pieces, each with
 * the set of targets whose runs cover all of it. Immutable after construction.
 */
final class RunCover {
    final int[] touchedStart;
    final int[] touchedEnd;

    /**
     * Target t's intervals are entries {@code shiftedFrom[t] .. shiftedFrom[t+1]} of {@link
     * #shiftedStart} and {@link #shiftedEnd}.
     */
    final int[] shiftedFrom;

    final int[] shiftedStart;
    final int[] shiftedEnd;

    private final int[] covered;

    /**
     * @param length the output's length in components
     */
    RunCover(SparseTargets.Runs runs, int length) {
        int targets = runs.start.length - 1;
        int words = Math.max(1, (targets + 63) >>> 6);
        int[] cuts = new int[2 * runs.offset.length + 2];
        int n = 0;
        cuts[n++] = 0;
        cuts[n++] = length;
        for (int r = 0; r < runs.offset.length; r++) {
            cuts[n++] = runs.offset[r];
            cuts[n++] = runs.offset[r] + runs.length[r];
        }
        Arrays.sort(cuts, 0, n);
        int distinct = 0;
        for (int i = 0; i < n; i++) {
            if (distinct == 0 || cuts[i] != cuts[distinct - 1]) {
                cuts[distinct++] = cuts[i];
            }
        }
        int pieces = distinct - 1;
        long[] mask = new long[pieces * words];
        this.covered = new int[targets];
        for (int t = 0; t < targets; t++) {
            for (int r = runs.start[t]; r < runs.start[t + 1]; r++) {
                int from = Arrays.binarySearch(cuts, 0, distinct, runs.offset[r]);
                int to = Arrays.binarySearch(cuts, 0, distinct, runs.offset[r] + runs.length[r]);
                for (int k = from; k < to; k++) {
                    mask[k * words + (t >>> 6)] |= 1L << t;
                }
                covered[t] += runs.length[r];
            }
        }
        int[] start = new int[pieces];
        int[] end = new int[pieces];
        int n1 = intervals(cuts, mask, pieces, words, -1, start, end);
        this.touchedStart = Arrays.copyOf(start, n1);
        this.touchedEnd = Arrays.copyOf(end, n1);
        this.shiftedFrom = new int[targets + 1];
        int[] allStart = new int[targets * pieces];
        int[] allEnd = new int[targets * pieces];
        for (int t = 0; t < targets; t++) {
            int c = intervals(cuts, mask, pieces, words, t, start, end);
            System.arraycopy(start, 0, allStart, shiftedFrom[t], c);
            System.arraycopy(end, 0, allEnd, shiftedFrom[t], c);
            shiftedFrom[t + 1] = shiftedFrom[t] + c;
        }
        this.shiftedStart = Arrays.copyOf(allStart, shiftedFrom[targets]);
        this.shiftedEnd = Arrays.copyOf(allEnd, shiftedFrom[targets]);
    }

    /**
     * The merged intervals of the pieces some target covers, those target {@code except} covers
     * left out (−1: none left out).
     */
    private static int intervals(
            int[] cuts, long[] mask, int pieces, int words, int except, int[] start, int[] end) {
        int n = 0;
        for (int k = 0; k < pieces; k++) {
            boolean any = false;
            for (int j = 0; j < words; j++) {
                any |= mask[k * words + j] != 0;
            }
            boolean left = except >= 0 && (mask[k * words + (except >>> 6)] & (1L << except)) != 0;
            if (!any || left) {
                continue;
            }
            if (n > 0 && end[n - 1] == cuts[k]) {
                end[n - 1] = cuts[k + 1];
            } else {
                start[n] = cuts[k];
                end[n] = cuts[k + 1];
                n++;
            }
        }
        return n;
    }

    /** How many output components target t's runs cover. */
    int covered(int t) {
        return covered[t];
    }
}
