package org.mobiface.core.mesh;

import java.util.Arrays;

/**
 * The master's surface points each kept vertex stands for, and how far a collapse would leave them
 * from the surface it makes: the part of a collapse's error the quadrics do not see ({@link
 * MorphAwareSimplifier.Options.Builder#interiorError}). A vertex's quadric measures the distance of
 * the kept vertex to the planes it merged, not of the new triangles' interiors to the master, so
 * over a curved region a cheap vertex can still make a chord far inside the surface.
 *
 * <p>Every position vertex of the master starts as a point of its own, a collapse of u into v hands
 * u's points to v ({@link #merge}), and {@link #cost} is the largest squared distance of u's and
 * v's points to the fan the collapse leaves around the kept vertex, in the neutral and in every
 * pose that moves one of the points or of the fan's corners (memory-based simplification, after
 * Lindstrom and Turk, taken to the poses the way the quadrics are). Points another vertex stands
 * for are not looked at: they are when that vertex collapses. Not thread-safe: one per
 * simplification.
 */
final class CollapseMemory {
    /** A fan corner at the kept vertex. */
    private static final int KEPT = -1;

    private final double[] master; // neutral positions by vertex index, as at the start
    private final int[] head; // by vertex: the first point it stands for, -1 for none
    private final int[] next; // by point: the next point of the same vertex, -1 at the end
    private final int[] tail; // by vertex: its last point
    private final long[] movedBy; // by vertex, words longs: the poses that move any of its points
    private final int words;
    private final long[] poses; // cost's scratch: the poses to look at
    private final long[] fanMoves; // cost's scratch: the poses that move a corner of the fan
    private int[] fan = new int[3 * 32];
    private double[] corners = new double[9 * 32];

    /** Every live position vertex of {@code mesh} stands for itself. */
    CollapseMemory(Connectivity mesh, PosePositions positions) {
        int n = mesh.vertexCount;
        words = positions.words;
        master = new double[3 * n];
        head = new int[n];
        next = new int[n];
        tail = new int[n];
        movedBy = Arrays.copyOf(positions.moved, n * words);
        poses = new long[words];
        fanMoves = new long[words];
        for (int i = 0; i < n; i++) {
            int o = i * positions.count * 3;
            master[3 * i] = positions.xyz[o];
            master[3 * i + 1] = positions.xyz[o + 1];
            master[3 * i + 2] = positions.xyz[o + 2];
            boolean own = mesh.isLivePosition(i);
            head[i] = own ? i : -1;
            tail[i] = own ? i : -1;
            next[i] = -1;
        }
    }

    /** u collapsed into v: v stands for u's points too. */
    void merge(int u, int v) {
        if (head[u] < 0) {
            return;
        }
        if (head[v] < 0) {
            head[v] = head[u];
        } else {
            next[tail[v]] = head[u];
        }
        tail[v] = tail[u];
        head[u] = -1;
        tail[u] = -1;
        for (int w = 0; w < words; w++) {
            movedBy[v * words + w] |= movedBy[u * words + w];
        }
    }

    /**
     * The largest squared distance of u's and v's points to the triangles around the kept vertex
     * after collapsing u into v: u's triangles that do not hold v and v's that do not hold u, with
     * both at the kept vertex ({@code at}, the same in every pose, or where v is when null). Over
     * the neutral and, when {@code everyPose}, each pose that moves a point or a corner; 0 when no
     * triangle is left.
     *
     * <p>A point's position in a pose is the master's: from {@code positions} where the pose moves
     * it (a vertex a target moves is never placed, so those stay the master's), else the neutral
     * copied at construction. In a pose that moves no corner of the fan only the points it moves
     * can be farther than in the neutral, so only they are looked at.
     */
    double cost(
            Connectivity mesh,
            PosePositions positions,
            int u,
            int v,
            double[] at,
            boolean everyPose) {
        int triangles = 0;
        for (int side = 0; side < 2; side++) {
            int a = side == 0 ? u : v, b = side == 0 ? v : u;
            for (int k = 0; k < mesh.vertexTriCount[a]; k++) {
                int t = mesh.vertexTris[a][k];
                if (mesh.cornerOf(t, b) >= 0) {
                    continue; // on the collapsing edge: gone
                }
                if (3 * triangles + 3 > fan.length) {
                    fan = Arrays.copyOf(fan, 2 * fan.length);
                    corners = Arrays.copyOf(corners, 3 * fan.length);
                }
                for (int c = 0; c < 3; c++) {
                    int w = mesh.tri[3 * t + c];
                    int r = mesh.rep[w];
                    fan[3 * triangles + c] = r == u || r == v ? KEPT : w;
                }
                triangles++;
            }
        }
        if (triangles == 0) {
            return 0;
        }
        Arrays.fill(poses, 0);
        Arrays.fill(fanMoves, 0);
        if (everyPose) {
            for (int w = 0; w < words; w++) {
                long m = at == null ? positions.moved[v * words + w] : 0;
                for (int k = 0; k < 3 * triangles; k++) {
                    if (fan[k] != KEPT) {
                        m |= positions.moved[fan[k] * words + w];
                    }
                }
                fanMoves[w] = m;
                poses[w] = m | movedBy[u * words + w] | movedBy[v * words + w];
            }
        }
        poses[0] |= 1; // the neutral
        fanMoves[0] |= 1; // every point counts there
        double worst = 0;
        for (int w = 0; w < words; w++) {
            for (long m = poses[w]; m != 0; m &= m - 1) {
                int bit = Long.numberOfTrailingZeros(m);
                int pose = (w << 6) + bit;
                boolean all = (fanMoves[w] & (1L << bit)) != 0;
                worst = worstInPose(positions, u, v, at, triangles, pose, all, worst);
            }
        }
        return worst;
    }

    /** {@link #cost}'s largest squared distance in one pose, at least {@code worst}. */
    private double worstInPose(
            PosePositions positions,
            int u,
            int v,
            double[] at,
            int triangles,
            int pose,
            boolean allPoints,
            double worst) {
        double[] pos = positions.xyz;
        int stride = positions.count * 3;
        double[] q = corners;
        for (int k = 0; k < 3 * triangles; k++) {
            int o = (fan[k] == KEPT ? v : fan[k]) * stride + pose * 3;
            if (fan[k] == KEPT && at != null) {
                q[3 * k] = at[0];
                q[3 * k + 1] = at[1];
                q[3 * k + 2] = at[2];
            } else {
                q[3 * k] = pos[o];
                q[3 * k + 1] = pos[o + 1];
                q[3 * k + 2] = pos[o + 2];
            }
        }
        for (int side = 0; side < 2; side++) {
            for (int p = head[side == 0 ? u : v]; p >= 0; p = next[p]) {
                double px, py, pz;
                if (positions.moves(p, pose)) {
                    int o = p * stride + pose * 3;
                    px = pos[o];
                    py = pos[o + 1];
                    pz = pos[o + 2];
                } else if (allPoints) {
                    px = master[3 * p];
                    py = master[3 * p + 1];
                    pz = master[3 * p + 2];
                } else {
                    continue; // where the neutral has it, from where the neutral has the fan
                }
                double best = Double.MAX_VALUE;
                // a point nearer than the worst so far cannot raise it: stop looking
                for (int f = 0; f < triangles && best > worst; f++) {
                    int o = 9 * f;
                    best =
                            Math.min(
                                    best,
                                    MeshDistance.closestPoint(
                                            q[o], q[o + 1], q[o + 2], q[o + 3], q[o + 4], q[o + 5],
                                            q[o + 6], q[o + 7], q[o + 8], px, py, pz, null));
                }
                worst = Math.max(worst, best);
            }
        }
        return worst;
    }
}
