package org.mobiface.core.align;

/**
 * A monotone warping path: pairs (a(k), b(k)) from (0,0) to (n-1,m-1), each step (1,0), (0,1) or
 * (1,1), with its accumulated cost. Immutable and thread-safe.
 */
public final class WarpPath {
    private final int[] a;
    private final int[] b;
    private final double cost;

    WarpPath(int[] a, int[] b, double cost) {
        this.a = a;
        this.b = b;
        this.cost = cost;
    }

    public int length() {
        return a.length;
    }

    public int a(int k) {
        return a[k];
    }

    public int b(int k) {
        return b[k];
    }

    /** Sum of the local distances of the cells on the path. */
    public double cost() {
        return cost;
    }

    /** The mean local distance per cell of the path. */
    public double meanCost() {
        return cost / a.length;
    }

    /**
     * For each row i of the first sequence, the first and last column of the second that the path
     * pairs with it: {@code {first[], last[]}}.
     */
    public int[][] columnsPerRow(int n) {
        int[] first = new int[n];
        int[] last = new int[n];
        java.util.Arrays.fill(first, -1);
        for (int k = 0; k < a.length; k++) {
            int i = a[k];
            if (first[i] < 0) {
                first[i] = b[k];
            }
            last[i] = b[k];
        }
        return new int[][] {first, last};
    }
}
