package org.mobiface.core.mesh;

import java.util.Arrays;

/**
 * The collapse candidates: each position vertex's allowed collapses sorted by (cost, v), and a
 * binary min-heap of the vertices keyed on (cost, u) of their cheapest remaining one. Its top is
 * the minimum over every candidate in (cost, u, v) order, the order a heap of all candidates would
 * pop them in, without the stale entries that heap would keep: re-ranking a vertex replaces its
 * list ({@link #set}). Not thread-safe: one per simplification.
 */
final class CollapseQueue {
    private final int[][] to;
    private final double[][] cost;
    private final int[] count;
    private final int[] head;
    private final int[] heap;
    private final int[] slot; // index in heap, -1 when absent
    private final int[] stamp; // the collapse count when the list was set
    private int size;

    CollapseQueue(int vertices) {
        to = new int[vertices][];
        cost = new double[vertices][];
        count = new int[vertices];
        head = new int[vertices];
        heap = new int[vertices];
        slot = new int[vertices];
        Arrays.fill(slot, -1);
        stamp = new int[vertices];
    }

    /**
     * The cost u's list gave the collapse into v, or NaN when the list lacks it or was set before
     * {@code since} (a collapse count).
     */
    double listed(int u, int v, int since) {
        if (stamp[u] < since) {
            return Double.NaN;
        }
        for (int i = 0; i < count[u]; i++) {
            if (to[u][i] == v) {
                return cost[u][i];
            }
        }
        return Double.NaN;
    }

    boolean isEmpty() {
        return size == 0;
    }

    /** Replaces u's candidates by the first n of (vs, cs), in any order, at collapse count s. */
    void set(int u, int[] vs, double[] cs, int n, int s) {
        stamp[u] = s;
        if (to[u] == null || to[u].length < n) {
            to[u] = new int[Math.max(n, 8)];
            cost[u] = new double[Math.max(n, 8)];
        }
        int[] t = to[u];
        double[] c = cost[u];
        for (int i = 0; i < n; i++) {
            // insertion by (cost, v): the lists are a ring long
            double ci = cs[i];
            int vi = vs[i];
            int j = i;
            while (j > 0 && (c[j - 1] > ci || (c[j - 1] == ci && t[j - 1] > vi))) {
                t[j] = t[j - 1];
                c[j] = c[j - 1];
                j--;
            }
            t[j] = vi;
            c[j] = ci;
        }
        count[u] = n;
        head[u] = 0;
        update(u);
    }

    int topFrom() {
        return heap[0];
    }

    int topTo() {
        int u = heap[0];
        return to[u][head[u]];
    }

    double topCost() {
        int u = heap[0];
        return cost[u][head[u]];
    }

    /** Consumes the top candidate; its vertex's next one takes its place. */
    void advance() {
        int u = heap[0];
        head[u]++;
        update(u);
    }

    /** Puts u where its current cheapest candidate belongs, or out when it has none. */
    private void update(int u) {
        int i = slot[u];
        if (head[u] >= count[u]) {
            if (i >= 0) {
                int last = heap[--size];
                slot[u] = -1;
                if (i < size) {
                    put(i, last);
                    siftDown(siftUp(i));
                }
            }
            return;
        }
        if (i < 0) {
            i = size++;
            put(i, u);
        }
        siftDown(siftUp(i));
    }

    private int siftUp(int i) {
        int u = heap[i];
        while (i > 0) {
            int parent = (i - 1) >>> 1;
            if (!less(u, heap[parent])) {
                break;
            }
            put(i, heap[parent]);
            i = parent;
        }
        put(i, u);
        return i;
    }

    private void put(int i, int u) {
        heap[i] = u;
        slot[u] = i;
    }

    private void siftDown(int i) {
        int u = heap[i];
        while (true) {
            int child = 2 * i + 1;
            if (child >= size) {
                break;
            }
            if (child + 1 < size && less(heap[child + 1], heap[child])) {
                child++;
            }
            if (!less(heap[child], u)) {
                break;
            }
            put(i, heap[child]);
            i = child;
        }
        put(i, u);
    }

    private boolean less(int a, int b) {
        double ca = cost[a][head[a]], cb = cost[b][head[b]];
        if (ca != cb) {
            return ca < cb;
        }
        return a < b;
    }
}
