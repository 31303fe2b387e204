package org.mobiface.core.mesh;

/**
 * Each position vertex's error quadric per error pose (Garland-Heckbert), with the neutral area it
 * covers and a cache of its quadric's value at its own position. The simplifier's {@code
 * computePoseQuadrics} fills it; {@link #merge} sums a removed vertex into the kept one; {@link
 * #collapseCost} fills the cache and otherwise only reads. Not thread-safe: one per simplification.
 *
 * <p>For a plane n·x + d = 0 (|n| = 1) the squared distance of x is x̄ᵀ K x̄ with K = [n nᵀ, n d; n
 * dᵀ, d²], x̄ = (x, 1); K is stored as its 10 distinct coefficients at {@code (vertex * poses +
 * pose) * 10}, a vertex's poses side by side.
 */
final class PoseQuadrics {
    /** The poses counted in the error: all when morph-aware, the neutral only otherwise. */
    final int poses;

    final double[] quadric;

    /** By position vertex, neutral, for error normalisation. */
    final double[] vertexArea;

    /** By position vertex: the collapse count after the last collapse into it (0: none yet). */
    final int[] changed;

    private final double[] selfCost; // (vertex * poses + pose): Q_v(x_v), while selfCostValid[v]
    private final boolean[] selfCostValid;

    PoseQuadrics(int vertexCount, int poses) {
        this.poses = poses;
        this.quadric = new double[poses * vertexCount * 10];
        this.selfCost = new double[poses * vertexCount];
        this.selfCostValid = new boolean[vertexCount];
        this.changed = new int[vertexCount];
        this.vertexArea = new double[vertexCount];
    }

    /** Adds plane a·x + b·y + c·z + d = 0 with weight w to vertex r's quadric in pose p. */
    void addPlane(int p, int r, double a, double b, double c, double d, double w) {
        int q = (r * poses + p) * 10;
        quadric[q] += w * a * a;
        quadric[q + 1] += w * b * b;
        quadric[q + 2] += w * c * c;
        quadric[q + 3] += w * a * b;
        quadric[q + 4] += w * a * c;
        quadric[q + 5] += w * b * c;
        quadric[q + 6] += w * a * d;
        quadric[q + 7] += w * b * d;
        quadric[q + 8] += w * c * d;
        quadric[q + 9] += w * d * d;
    }

    /**
     * (Q_u + Q_v)(x_v) summed over the error poses: the Garland-Heckbert cost of collapsing u into
     * v. Q_v(x_v) depends on v alone and is kept per pose until v's quadric changes ({@link
     * #merge}).
     */
    double collapseCost(int u, int v, PosePositions positions) {
        double[] pos = positions.xyz;
        int all = positions.count;
        if (!selfCostValid[v]) {
            for (int p = 0; p < poses; p++) {
                int q = (v * poses + p) * 10, o = (v * all + p) * 3;
                selfCost[v * poses + p] = quadricAt(q, pos[o], pos[o + 1], pos[o + 2]);
            }
            selfCostValid[v] = true;
        }
        double sum = 0;
        for (int p = 0; p < poses; p++) {
            int o = (v * all + p) * 3;
            double e = 0;
            e += quadricAt((u * poses + p) * 10, pos[o], pos[o + 1], pos[o + 2]);
            e += selfCost[v * poses + p];
            sum += Math.max(e, 0);
        }
        return sum;
    }

    /** The quadric at {@code q} evaluated at (x, y, z). */
    private double quadricAt(int q, double x, double y, double z) {
        return quadric[q] * x * x
                + quadric[q + 1] * y * y
                + quadric[q + 2] * z * z
                + 2
                        * (quadric[q + 3] * x * y
                                + quadric[q + 4] * x * z
                                + quadric[q + 5] * y * z
                                + quadric[q + 6] * x
                                + quadric[q + 7] * y
                                + quadric[q + 8] * z)
                + quadric[q + 9];
    }

    /** Sums u's quadrics and area into v's, after collapse number {@code stamp} - 1. */
    void merge(int u, int v, int stamp) {
        for (int p = 0; p < poses; p++) {
            int qu = (u * poses + p) * 10, qv = (v * poses + p) * 10;
            for (int k = 0; k < 10; k++) {
                quadric[qv + k] += quadric[qu + k];
            }
        }
        selfCostValid[v] = false;
        changed[v] = stamp;
        vertexArea[v] += vertexArea[u];
    }
}
