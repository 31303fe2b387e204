package org.mobiface.core.mesh;

import java.util.Arrays;

/**
 * The collapse candidates: each position vertex's allowed collapses sorted by (cost, v), and a
 * binary min-heap of the vertices keyed on (cost, u) of their cheapest remaining one. Its top is
 * the minimum over every candidate in (cost, u, v) order, the order a heap of all candidates would
 * pop them in, without the stale entries that heap would keep: re-ranking a vertex replaces its
 * list ({@link #set}). The heap keeps each entry's cost beside it, so sifting compares two doubles
 * of one array instead of reaching into two vertices' lists. A candidate whose cost was a lower
 * bound can be raised to its full cost where it stands ({@link #raiseTop}, for the interior error)
 * and is then taken only if it is still the cheapest; setting its vertex's list again forgets the
 * raise. Not thread-safe: one per simplification.
 */
final class CollapseQueue {
    private final int[][] to;
    private final double[][] cost;
    private final double[][] base; // the cost each entry was set with: what listed() gives
    private final boolean[][] raised; // the entry's cost was raised by raiseTop
    private final int[] count;
    private final int[] head;
    private final int[] heap;
    private final double[] key; // by heap index: the cost of heap[i]'s cheapest candidate
    private final int[] slot; // index in heap, -1 when absent
    private final int[] stamp; // the collapse count when the list was set
    private int size;

    CollapseQueue(int vertices) {
        to = new int[vertices][];
        cost = new double[vertices][];
        base = new double[vertices][];
        raised = new boolean[vertices][];
        count = new int[vertices];
        head = new int[vertices];
        heap = new int[vertices];
        key = new double[vertices];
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
                return base[u][i];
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
            base[u] = new double[Math.max(n, 8)];
            raised[u] = new boolean[Math.max(n, 8)];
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
        System.arraycopy(c, 0, base[u], 0, n);
        Arrays.fill(raised[u], 0, n, false);
        count[u] = n;
        head[u] = 0;
        update(u);
    }

    /** Whether the top candidate's cost was raised ({@link #raiseTop}) since its list was set. */
    boolean topRaised() {
        int u = heap[0];
        return raised[u][head[u]];
    }

    /**
     * Raises the top candidate's cost to {@code c} (at least its cost now) and marks it raised: it
     * moves to its place in its vertex's list, and the vertex to its place in the heap. {@link
     * #listed} still gives the cost the list was set with.
     */
    void raiseTop(double c) {
        int u = heap[0];
        int[] t = to[u];
        double[] k = cost[u];
        double[] b = base[u];
        boolean[] r = raised[u];
        int i = head[u];
        int v = t[i];
        double bv = b[i];
        while (i + 1 < count[u] && (k[i + 1] < c || (k[i + 1] == c && t[i + 1] < v))) {
            t[i] = t[i + 1];
            k[i] = k[i + 1];
            b[i] = b[i + 1];
            r[i] = r[i + 1];
            i++;
        }
        t[i] = v;
        k[i] = c;
        b[i] = bv;
        r[i] = true;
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
                --size;
                slot[u] = -1;
                if (i < size) {
                    put(i, heap[size], key[size]);
                    siftDown(siftUp(i));
                }
            }
            return;
        }
        if (i < 0) {
            i = size++;
        }
        put(i, u, cost[u][head[u]]);
        siftDown(siftUp(i));
    }

    private int siftUp(int i) {
        int u = heap[i];
        double ku = key[i];
        while (i > 0) {
            int parent = (i - 1) >>> 1;
            if (!less(ku, u, key[parent], heap[parent])) {
                break;
            }
            put(i, heap[parent], key[parent]);
            i = parent;
        }
        put(i, u, ku);
        return i;
    }

    private void put(int i, int u, double k) {
        heap[i] = u;
        key[i] = k;
        slot[u] = i;
    }

    private void siftDown(int i) {
        int u = heap[i];
        double ku = key[i];
        while (true) {
            int child = 2 * i + 1;
            if (child >= size) {
                break;
            }
            if (child + 1 < size
                    && less(key[child + 1], heap[child + 1], key[child], heap[child])) {
                child++;
            }
            if (!less(key[child], heap[child], ku, u)) {
                break;
            }
            put(i, heap[child], key[child]);
            i = child;
        }
        put(i, u, ku);
    }

    /** (cost, vertex) order: a's entry before b's. */
    private static boolean less(double ca, int a, double cb, int b) {
        if (ca != cb) {
            return ca < cb;
        }
        return a < b;
    }
}
