package org.mobiface.core.mesh;

import java.util.List;

/**
 * All morph targets of a model packed into flat arrays for blending: target {@code t} owns entries
 * {@code start[t] .. start[t+1]} of {@link #vertex3}, and three components each of the delta arrays
 * from {@code 3·start[t]}. Vertex indices are stored pre-multiplied by 3 (the offset of the
 * vertex's x in a position array), which saves a multiply per moved vertex in the hot loop.
 *
 * <p>Immutable after construction (the arrays are not exposed outside the package).
 */
final class SparseTargets {
    final int[] start;
    final int[] vertex3;
    final float[] positionDeltas;
    final float[] normalDeltas;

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
    }

    private static boolean kept(int[] sortedOnly, int vertex) {
        return sortedOnly == null || java.util.Arrays.binarySearch(sortedOnly, vertex) >= 0;
    }

    int targetCount() {
        return start.length - 1;
    }
}
