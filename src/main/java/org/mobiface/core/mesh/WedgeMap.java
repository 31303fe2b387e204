package org.mobiface.core.mesh;

import java.util.Arrays;

/**
 * A collapse's wedge map: each vertex index (wedge) of the removed position vertex u goes to the
 * index of the kept vertex v it shares a triangle with, so UV seams survive the collapse. Filled by
 * the check, read by the collapse. A few entries; linear search. Not thread-safe.
 */
final class WedgeMap {
    int[] from = new int[8];
    int[] to = new int[8];
    int size;

    void clear() {
        size = 0;
    }

    int find(int wedge) {
        for (int m = 0; m < size; m++) {
            if (from[m] == wedge) {
                return m;
            }
        }
        return -1;
    }

    void add(int wedge, int into) {
        if (size == from.length) {
            from = Arrays.copyOf(from, size * 2);
            to = Arrays.copyOf(to, size * 2);
        }
        from[size] = wedge;
        to[size++] = into;
    }
}
