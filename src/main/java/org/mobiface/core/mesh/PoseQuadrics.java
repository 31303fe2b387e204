package org.mobiface.core.mesh;

import java.util.Arrays;

/**
 * Each position vertex's error quadric per error pose (Garland-Heckbert), with the neutral area it
 * covers, the poses in which it has a quadric of its own, and a cache of its quadric's value at its
 * own position. The simplifier's {@code computePoseQuadrics} fills it (marks {@link #evaluated},
 * {@link #addPlane} where it is set, then {@link #keepStill}); {@link #merge} sums a removed vertex
 * into the kept one; {@link #collapseCost} fills the cache and otherwise only reads. Not
 * thread-safe: one per simplification.
 *
 * <p>For a plane n·x + d = 0 (|n| = 1) the squared distance of x is x̄ᵀ K x̄ with K = [n nᵀ, n d; n
 * dᵀ, d²], x̄ = (x, 1); K is stored as its 10 distinct coefficients at {@code (vertex * poses +
 * pose) * 10}, a vertex's poses side by side.
 *
 * <p>Sparse poses: in a pose that moves none of the corners of a vertex's triangles, its quadric
 * sums the same planes in the same order as the neutral's before the point quadric, so it is that
 * sum bit for bit, the {@link #still} quadric, and the vertex is where it is in the neutral. Such a
 * pose's slot in {@link #quadric} is neither filled nor read: its {@link #evaluated} bit is clear,
 * and every reader takes the still quadric and the neutral position instead.
 */
final class PoseQuadrics {
    /** The poses counted in the error: all when morph-aware, the neutral only otherwise. */
    final int poses;

    final double[] quadric;

    /**
     * By position vertex, 10 coefficients: its quadric in a pose where none of its triangles move,
     * the neutral's planes without the tie-breaking point quadric ({@link #keepStill}).
     */
    final double[] still;

    /** Longs per vertex in {@link #evaluated}: one bit per error pose. */
    final int words;

    /**
     * By position vertex, {@link #words} longs: bit p is set where pose p's slot of {@link
     * #quadric} holds the vertex's quadric, always for the neutral (its point quadric); clear where
     * that quadric is {@link #still} and the vertex's position the neutral's (the slot is unused).
     */
    final long[] evaluated;

    /** By position vertex, neutral, for error normalisation. */
    final double[] vertexArea;

    /** By position vertex: the collapse count after the last collapse into it (0: none yet). */
    final int[] changed;

    private final double[] selfCost; // (vertex * poses + pose): Q_v(x_v), while selfCostValid[v]
    private final double[] stillSelfCost; // by vertex: its still quadric at its neutral position
    private final boolean[] selfCostValid;
    private final double[] term; // collapseCost's scratch, by pose
    private final double[] sum = new double[10]; // placedCost's scratch
    private double[] poseSum; // by vertex, 10: see poseSum(int); made at the first placement
    private boolean[] poseSumValid;

    /**
     * The summed quadric's 3x3 part is solved only when |det| exceeds this fraction of its
     * (trace-like) scale cubed; below, it is nearly singular and the optimum is not trusted.
     */
    static final double CONDITION = 1e-9;

    /** The optimum is used only within this many edge lengths of the edge's midpoint. */
    static final double REACH = 1.0;

    PoseQuadrics(int vertexCount, int poses) {
        this.poses = poses;
        this.words = (poses + 63) >>> 6;
        this.quadric = new double[poses * vertexCount * 10];
        this.still = new double[vertexCount * 10];
        this.evaluated = new long[vertexCount * words];
        this.selfCost = new double[poses * vertexCount];
        this.stillSelfCost = new double[vertexCount];
        this.selfCostValid = new boolean[vertexCount];
        this.term = new double[poses];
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

    /** Whether pose p's slot of position vertex r is used ({@link #evaluated}). */
    boolean evaluates(int r, int p) {
        return (evaluated[r * words + (p >>> 6)] & (1L << p)) != 0;
    }

    /**
     * Once every plane is added and before the neutral's point quadric is: keeps position vertex
     * r's neutral quadric as its {@link #still} one.
     */
    void keepStill(int r) {
        System.arraycopy(quadric, r * poses * 10, still, r * 10, 10);
    }

    /**
     * (Q_u + Q_v)(x_v) summed over the error poses: the Garland-Heckbert cost of collapsing u into
     * v. Q_v(x_v) depends on v alone and is kept per pose until v's quadric changes ({@link
     * #merge}). A pose that neither u nor v {@link #evaluated evaluates} adds the still quadrics'
     * term at v's neutral position, found once per call: the same double that evaluating the pose's
     * quadrics would give, in the same place of the sum. The evaluated poses are visited by their
     * bits and the terms summed afterwards in pose order, so the loop over the poses does not
     * branch.
     */
    double collapseCost(int u, int v, PosePositions positions) {
        double[] pos = positions.xyz;
        int all = positions.count;
        int o0 = v * all * 3;
        double x0 = pos[o0], y0 = pos[o0 + 1], z0 = pos[o0 + 2];
        if (!selfCostValid[v]) {
            double self = quadricAt(still, v * 10, x0, y0, z0);
            stillSelfCost[v] = self;
            Arrays.fill(selfCost, v * poses, (v + 1) * poses, self);
            for (int w = 0; w < words; w++) {
                for (long m = evaluated[v * words + w]; m != 0; m &= m - 1) {
                    int p = (w << 6) + Long.numberOfTrailingZeros(m);
                    int o = (v * all + p) * 3;
                    selfCost[v * poses + p] =
                            quadricAt(
                                    quadric, (v * poses + p) * 10, pos[o], pos[o + 1], pos[o + 2]);
                }
            }
            selfCostValid[v] = true;
        }
        // Each pose's term, then their sum in pose order.
        double e0 = 0;
        e0 += quadricAt(still, u * 10, x0, y0, z0);
        e0 += stillSelfCost[v];
        Arrays.fill(term, Math.max(e0, 0));
        for (int w = 0; w < words; w++) {
            long mu = evaluated[u * words + w];
            for (long m = mu | evaluated[v * words + w]; m != 0; m &= m - 1) {
                int p = (w << 6) + Long.numberOfTrailingZeros(m);
                int o = (v * all + p) * 3;
                double e = 0;
                e +=
                        (mu & (1L << p)) != 0
                                ? quadricAt(
                                        quadric,
                                        (u * poses + p) * 10,
                                        pos[o],
                                        pos[o + 1],
                                        pos[o + 2])
                                : quadricAt(still, u * 10, pos[o], pos[o + 1], pos[o + 2]);
                e += selfCost[v * poses + p];
                term[p] = Math.max(e, 0);
            }
        }
        double sum = 0;
        for (int p = 0; p < poses; p++) {
            sum += term[p];
        }
        return sum;
    }

    /**
     * The cost of merging u and v into one vertex at a free position, the same in every pose (both
     * are moved by no target): Σ over the error poses of (Q_u + Q_v)(x), minimised over the
     * quadric's optimum (Garland-Heckbert: the 3x3 system of the summed quadric, skipped when it is
     * ill-conditioned or lands far from the edge), the midpoint and both endpoints. Writes the
     * chosen x into {@code at} and returns the cost. Reads only.
     */
    double placedCost(int u, int v, PosePositions positions, double[] at) {
        double[] s = sum;
        double[] su = poseSum(u), sv = poseSum(v);
        for (int k = 0; k < 10; k++) {
            s[k] = su[u * 10 + k] + sv[v * 10 + k];
        }
        double[] pos = positions.xyz;
        int ou = u * positions.count * 3, ov = v * positions.count * 3;
        double ux = pos[ou], uy = pos[ou + 1], uz = pos[ou + 2];
        double vx = pos[ov], vy = pos[ov + 1], vz = pos[ov + 2];
        at[0] = vx;
        at[1] = vy;
        at[2] = vz;
        double best = quadricAt(s, 0, vx, vy, vz);
        best = better(s, ux, uy, uz, best, at);
        double mx = (ux + vx) / 2, my = (uy + vy) / 2, mz = (uz + vz) / 2;
        best = better(s, (float) mx, (float) my, (float) mz, best, at);
        // A = [s0 s3 s4; s3 s1 s5; s4 s5 s2], A x = -(s6, s7, s8), by Cramer's rule.
        double a = s[0], b = s[3], c = s[4], d = s[1], f = s[5], g = s[2];
        double c0 = d * g - f * f, c1 = f * c - b * g, c2 = b * f - d * c;
        double det = a * c0 + b * c1 + c * c2;
        double norm = Math.abs(a) + Math.abs(d) + Math.abs(g);
        if (norm > 0 && Math.abs(det) > CONDITION * norm * norm * norm) {
            double rx = -s[6], ry = -s[7], rz = -s[8];
            // in float, as the output stores it
            double x = (float) ((c0 * rx + c1 * ry + c2 * rz) / det);
            double y = (float) ((c1 * rx + (a * g - c * c) * ry + (b * c - a * f) * rz) / det);
            double z = (float) ((c2 * rx + (b * c - a * f) * ry + (a * d - b * b) * rz) / det);
            double ex = vx - ux, ey = vy - uy, ez = vz - uz;
            double len2 = ex * ex + ey * ey + ez * ez;
            double dx = x - mx, dy = y - my, dz = z - mz;
            if (dx * dx + dy * dy + dz * dz <= REACH * REACH * len2) {
                best = better(s, x, y, z, best, at);
            }
        }
        return Math.max(best, 0);
    }

    /**
     * The quadric s at (x, y, z), written into {@code at} if it is below {@code best}; the lower.
     */
    private static double better(
            double[] s, double x, double y, double z, double best, double[] at) {
        double e = quadricAt(s, 0, x, y, z);
        if (e < best) {
            at[0] = x;
            at[1] = y;
            at[2] = z;
            return e;
        }
        return best;
    }

    /**
     * The array holding position vertex r's quadric summed over the error poses at {@code r * 10}
     * (the still quadric standing in for the unused slots), summed now if {@link #merge} changed
     * it.
     */
    private double[] poseSum(int r) {
        if (poseSum == null) {
            poseSum = new double[selfCostValid.length * 10];
            poseSumValid = new boolean[selfCostValid.length];
        }
        if (!poseSumValid[r]) {
            int o = r * 10;
            Arrays.fill(poseSum, o, o + 10, 0);
            for (int p = 0; p < poses; p++) {
                int q = evaluates(r, p) ? (r * poses + p) * 10 : -1;
                for (int k = 0; k < 10; k++) {
                    poseSum[o + k] += q >= 0 ? quadric[q + k] : still[o + k];
                }
            }
            poseSumValid[r] = true;
        }
        return poseSum;
    }

    /** The quadric at {@code q[o]} evaluated at (x, y, z). */
    private static double quadricAt(double[] q, int o, double x, double y, double z) {
        return q[o] * x * x
                + q[o + 1] * y * y
                + q[o + 2] * z * z
                + 2
                        * (q[o + 3] * x * y
                                + q[o + 4] * x * z
                                + q[o + 5] * y * z
                                + q[o + 6] * x
                                + q[o + 7] * y
                                + q[o + 8] * z)
                + q[o + 9];
    }

    /**
     * Sums u's quadrics, still quadric and area into v's, after collapse number {@code stamp} - 1.
     * A pose that either of them evaluates is added with the still quadric standing in for the
     * other's unused slot (the same doubles the pose's quadric holds); one that neither does stays
     * unused, and the two still quadrics' sum is what the pose's would be.
     */
    void merge(int u, int v, int stamp) {
        for (int p = 0; p < poses; p++) {
            boolean eu = evaluates(u, p), ev = evaluates(v, p);
            if (!eu && !ev) {
                continue;
            }
            int qu = (u * poses + p) * 10, qv = (v * poses + p) * 10;
            for (int k = 0; k < 10; k++) {
                quadric[qv + k] =
                        (ev ? quadric[qv + k] : still[v * 10 + k])
                                + (eu ? quadric[qu + k] : still[u * 10 + k]);
            }
        }
        for (int k = 0; k < 10; k++) {
            still[v * 10 + k] += still[u * 10 + k];
        }
        for (int w = 0; w < words; w++) {
            evaluated[v * words + w] |= evaluated[u * words + w];
        }
        selfCostValid[v] = false;
        if (poseSumValid != null) {
            poseSumValid[v] = false;
        }
        changed[v] = stamp;
        vertexArea[v] += vertexArea[u];
    }
}
