package org.mobiface.core.mesh;

import java.util.Arrays;

/**
 * The one-ring of a position vertex: its neighbours and what kind of edge leads to each. Filled by
 * {@link Connectivity#ring} ({@link #clear}, {@link #add} per triangle side, {@link #finish});
 * scratch, overwritten by every fill. Not thread-safe.
 */
final class VertexRing {
    int size;
    int[] vertex = new int[16];
    int[] triangles = new int[16]; // how many live triangles share the edge
    int[] part = new int[16];
    int[] wedgeSelf = new int[16];
    int[] wedgeOther = new int[16];
    boolean[] forward = new boolean[16]; // self -> other in the first triangle's order
    boolean[] feature = new boolean[16];
    boolean[] open = new boolean[16]; // exactly one triangle
    int features;
    int opens;
    boolean nonManifold;

    /** Bit v % 64 set for every neighbour v: most vertices not in the ring need no search. */
    private long present;

    /** Empties the ring for the next fill. */
    void clear() {
        size = 0;
        present = 0;
    }

    int indexOf(int v) {
        if ((present & (1L << v)) == 0) {
            return -1;
        }
        for (int k = 0; k < size; k++) {
            if (vertex[k] == v) {
                return k;
            }
        }
        return -1;
    }

    void add(int other, int partOf, int ws, int wo, boolean fwd) {
        int k = indexOf(other);
        if (k < 0) {
            if (size == vertex.length) {
                int m = size * 2;
                vertex = Arrays.copyOf(vertex, m);
                triangles = Arrays.copyOf(triangles, m);
                part = Arrays.copyOf(part, m);
                wedgeSelf = Arrays.copyOf(wedgeSelf, m);
                wedgeOther = Arrays.copyOf(wedgeOther, m);
                forward = Arrays.copyOf(forward, m);
                feature = Arrays.copyOf(feature, m);
                open = Arrays.copyOf(open, m);
            }
            k = size++;
            present |= 1L << other;
            vertex[k] = other;
            triangles[k] = 1;
            part[k] = partOf;
            wedgeSelf[k] = ws;
            wedgeOther[k] = wo;
            forward[k] = fwd;
            feature[k] = false;
            return;
        }
        triangles[k]++;
        // A second triangle on the edge: an ordinary edge only if it is the same part, the
        // same vertex indices (no UV seam) and consistently oriented (opposite direction).
        if (triangles[k] == 2
                && (part[k] != partOf
                        || wedgeSelf[k] != ws
                        || wedgeOther[k] != wo
                        || forward[k] == fwd)) {
            feature[k] = true;
        }
    }

    void finish() {
        features = 0;
        opens = 0;
        nonManifold = false;
        for (int k = 0; k < size; k++) {
            open[k] = triangles[k] == 1;
            if (triangles[k] != 2) {
                feature[k] = true;
            }
            if (triangles[k] > 2) {
                nonManifold = true;
            }
            if (feature[k]) {
                features++;
            }
            if (open[k]) {
                opens++;
            }
        }
    }
}
