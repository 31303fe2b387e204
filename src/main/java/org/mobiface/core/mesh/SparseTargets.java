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
