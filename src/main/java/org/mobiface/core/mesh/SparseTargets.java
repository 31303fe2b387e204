package org.mobiface.core.mesh;

import java.util.List;

/**
 * All morph targets of a model packed into flat arrays for blending: target {@code t} owns entries
 * {@code start[t] .. start[t+1]} of {@link #vertex3}, and three components each of the delta arrays
 * from {@code 3·start[t]}. Vertex indices are stored pre-multiplied by 3 (the offset of the
 * vertex's x in a position array).
 *
 * <p>The blenders walk the entries as <em>runs</em>: maximal stretches of a target's entries whose
 * vertices are consecutive. Run {@code r} of target {@code t} ({@code runStart[t] <= r <
 * runStart[t+1]}) covers {@code runLength[r]} components (3 per vertex) of the output from {@code
 * runOffset[r]}. For the hot loop the blenders lay each target's deltas out at the output's own
 * indices ({@link #atOutput}), so a run is {@code for i in run: out[i] += w·d[i]}: one index for
 * both arrays, which HotSpot's C2 vectorises (with two different offsets into two arrays of one
 * type it cannot rule out that they overlap, and stays scalar). The generated head's targets move
 * regions whose vertices are numbered row by row, so runs are long (about 60 vertices in the
 * master, 2 to 8 at the handset levels). The sums are the same, in the same order, as the
 * vertex-by-vertex walk.
 *
 * <p>Immutable after construction (the arrays are not exposed outside the package).
 */
final class SparseTargets {
    /**
     * The widest gap between two runs of a target that the blenders bridge, in components (32
     * vertices). Measured with {@code bench blend --interleaved} on the default head's 922 level,
     * all targets, float ÷ copy-only floor: 4.71 unbridged, 2.14 at 24, 1.66 at 96, 1.75 at 192,
     * 1.90 at 768, 1.92 bridging whole targets (BENCHMARKS.md).
     */
    static final int BRIDGED_GAP = 96;

    final int[] start;
    final int[] vertex3;
    final float[] positionDeltas;
    final float[] normalDeltas;
    final int[] runStart;
    final int[] runOffset;
    final int[] runLength;

    SparseTargets(List<MorphTarget> targets) {
        this(targets, null);
    }

    /**
     * @param only keep just the entries of these vertices (any order), or null for all
     */
    SparseTargets(List<MorphTarget> targets, int[] only) {
        int[] keep = only == null ? null : only.clone();
        if (keep != null) {
            java.util.Arrays.sort(keep);
        }
        start = new int[targets.size() + 1];
        for (int t = 0; t < targets.size(); t++) {
            int[] v = targets.get(t).verticesView();
            int n = 0;
            for (int j = 0; j < v.length; j++) {
                if (kept(keep, v[j])) {
                    n++;
                }
            }
            start[t + 1] = start[t] + n;
        }
        int total = start[targets.size()];
        vertex3 = new int[total];
        positionDeltas = new float[total * 3];
        normalDeltas = new float[total * 3];
        for (int t = 0; t < targets.size(); t++) {
            MorphTarget mt = targets.get(t);
            int[] v = mt.verticesView();
            for (int j = 0, e = start[t]; j < v.length; j++) {
                if (kept(keep, v[j])) {
                    vertex3[e] = v[j] * 3;
                    System.arraycopy(mt.positionDeltasView(), 3 * j, positionDeltas, 3 * e, 3);
                    System.arraycopy(mt.normalDeltasView(), 3 * j, normalDeltas, 3 * e, 3);
                    e++;
                }
            }
        }
        runStart = new int[targets.size() + 1];
        int runs = 0;
        for (int t = 0; t < targets.size(); t++) {
            for (int e = start[t]; e < start[t + 1]; e++) {
                if (e == start[t] || vertex3[e] != vertex3[e - 1] + 3) {
                    runs++;
                }
            }
            runStart[t + 1] = runs;
        }
        runOffset = new int[runs];
        runLength = new int[runs];
        int r = -1;
        for (int t = 0; t < targets.size(); t++) {
            for (int e = start[t]; e < start[t + 1]; e++) {
                if (e == start[t] || vertex3[e] != vertex3[e - 1] + 3) {
                    r++;
                    runOffset[r] = vertex3[e];
                }
                runLength[r] += 3;
            }
        }
    }

    /**
     * A target's runs as a blender walks them: run {@code r} of target {@code t} ({@code start[t]
     * <= r < start[t+1]}) covers {@code length[r]} output components from {@code offset[r]}.
     */
    static final class Runs {
        final int[] start;
        final int[] offset;
        final int[] length;

        Runs(int[] start, int[] offset, int[] length) {
            this.start = start;
            this.offset = offset;
            this.length = length;
        }
    }

    /** The exact runs: consecutive vertices only. */
    Runs runs() {
        return new Runs(runStart, runOffset, runLength);
    }

    /**
     * The runs with gaps of at most {@code maxGap} components between two runs of a target bridged:
     * the deltas laid out by {@link #atOutput} are zero there, so the bridged loop adds {@code w·0}
     * to the components in between. At the handset levels a target moves runs of 2 to 8 vertices a
     * few vertices apart, and each run paid a vector loop's set-up for a handful of elements.
     *
     * <p>Adding {@code w·0} leaves every value as it was, with two exceptions: a non-finite weight
     * makes NaN (the caller keeps the exact runs for those), and {@code -0.0 + +0.0} is {@code
     * +0.0}. A sum is {@code -0.0} only when both terms are, so a component is safe to bridge when
     * its starting value is not {@code -0.0}: a gap is bridged only if no component in it starts as
     * {@code -0.0} in {@code startValues} (each array given; none for the fixed-point blender,
     * whose {@code product(w, 0)} is exactly 0). So the bridged blend gives the same bits.
     *
     * @param startValues the output's starting values per array the runs serve (the base positions,
     *     the base normals), for the {@code -0.0} check
     */
    Runs bridged(int maxGap, float[]... startValues) {
        int targets = targetCount();
        int[] start = new int[targets + 1];
        int[] offset = new int[runOffset.length];
        int[] length = new int[runLength.length];
        int n = 0;
        for (int t = 0; t < targets; t++) {
            for (int r = runStart[t]; r < runStart[t + 1]; r++) {
                int end = n > start[t] ? offset[n - 1] + length[n - 1] : -1;
                int gap = runOffset[r] - end;
                if (end >= 0 && gap <= maxGap && noNegativeZero(startValues, end, runOffset[r])) {
                    length[n - 1] = runOffset[r] + runLength[r] - offset[n - 1];
                } else {
                    offset[n] = runOffset[r];
                    length[n] = runLength[r];
                    n++;
                }
            }
            start[t + 1] = n;
        }
        return new Runs(
                start, java.util.Arrays.copyOf(offset, n), java.util.Arrays.copyOf(length, n));
    }

    private static boolean noNegativeZero(float[][] arrays, int from, int to) {
        for (float[] a : arrays) {
            for (int i = from; i < to; i++) {
                if (Float.floatToRawIntBits(a[i]) == 0x80000000) {
                    return false;
                }
            }
        }
        return true;
    }

    /**
     * Each target's packed deltas (3 per entry, like {@link #positionDeltas}) placed at the output
     * indices of its vertices, zero between them, up to its last vertex. The cost is memory: per
     * target, as many components as the output has up to that vertex (the default head's master, 30
     * targets: about 7 MB for positions and normals; its 922-triangle level: 0.4 MB).
     */
    float[][] atOutput(float[] packed) {
        float[][] out = new float[targetCount()][];
        for (int t = 0; t < out.length; t++) {
            float[] d = new float[extent(t)];
            for (int e = start[t]; e < start[t + 1]; e++) {
                System.arraycopy(packed, 3 * e, d, vertex3[e], 3);
            }
            out[t] = d;
        }
        return out;
    }

    /** {@link #atOutput(float[])} for the fixed-point blender's int deltas. */
    int[][] atOutput(int[] packed) {
        int[][] out = new int[targetCount()][];
        for (int t = 0; t < out.length; t++) {
            int[] d = new int[extent(t)];
            for (int e = start[t]; e < start[t + 1]; e++) {
                System.arraycopy(packed, 3 * e, d, vertex3[e], 3);
            }
            out[t] = d;
        }
        return out;
    }

    /** One past the last output component target t moves. */
    private int extent(int t) {
        return start[t + 1] == start[t] ? 0 : vertex3[start[t + 1] - 1] + 3;
    }

    private static boolean kept(int[] sortedOnly, int vertex) {
        return sortedOnly == null || java.util.Arrays.binarySearch(sortedOnly, vertex) >= 0;
    }

    int targetCount() {
        return start.length - 1;
    }
}
