package org.mobiface.core.mesh;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeSet;

/**
 * Swaps the diagonals of a level of detail's quads where the other diagonal follows the full
 * model's surface more closely in every pose: the edge swap of mesh optimization (H. Hoppe, T.
 * DeRose, T. Duchamp, J. McDonald, W. Stuetzle, "Mesh optimization", SIGGRAPH 1993), judged by the
 * worst pose rather than a sum. Vertices, texture coordinates, position deltas and each part's
 * triangle count stay; the normals are recomputed from the new triangles as {@link LevelFit}
 * recomputes them.
 *
 * <p>Half-edge collapse chooses which vertices stay; the two triangles left on a quad are whatever
 * the last collapse there left, and a diagonal across a ridge (the nose's wing in a pose that
 * wrinkles it) cuts under the surface where the other one would lie on it. For each interior edge
 * whose two triangles lie in one part and share its vertices (not a texture seam), the error of the
 * quad is the largest squared distance, over the poses, of points of its two triangles to the full
 * surface in that pose and of the full model's vertices nearest the quad in that pose to the level
 * (the quad's triangles and those around it); the swap is made where the other diagonal lowers it
 * by more than 2 %, worst quads first, in passes until none is left. A pose that moves none of the
 * quad's corners and none of those full vertices counts as the neutral.
 *
 * <p>A swap is refused where a new triangle would be degenerate or face away from the full model's
 * normals at its corners' origins in any pose (the simplifier's and the levels' test), where its
 * texture triangle would turn over, where the new edge already exists (also through a seam's
 * copies, so the surface stays manifold), or where it would move the texture: where the quad's
 * texture deviation would rise. That is the largest distance, in the poses the error is judged in,
 * between a full vertex of the part whose texture coordinates lie in the quad's texture footprint
 * and the level's point at those coordinates (the texture deviation of J. Cohen, M. Olano, D.
 * Manocha, "Appearance-preserving simplification", SIGGRAPH 1998). The diagonal decides how the
 * texture is spread over a quad that is not flat, so a swap that follows the surface more closely
 * can still bend a line painted across it (a brow on a coarse forehead). Deterministic; stateless
 * and thread-safe.
 */
public final class EdgeSwap {
    /** A swap must lower the quad's squared error below this fraction of what it was. */
    static final double GAIN = 0.98;

    /** Passes over the edges at most. */
    static final int PASSES = 8;

    /** Barycentric weights of a triangle's inner points, measured against the full surface. */
    private static final double[][] POINTS = {
        {1 / 3.0, 1 / 3.0, 1 / 3.0},
        {4 / 6.0, 1 / 6.0, 1 / 6.0},
        {1 / 6.0, 4 / 6.0, 1 / 6.0},
        {1 / 6.0, 1 / 6.0, 4 / 6.0}
    };

    /** Where along the diagonal it is measured too. */
    private static final double[] ALONG = {0.25, 0.5, 0.75};

    private EdgeSwap() {}

    /**
     * The level with its diagonals swapped toward {@code full}'s surface.
     *
     * @param allPoses judge the error in every pose (morph-aware), else in the neutral only
     *     (target-blind); the refusals look at every pose either way, as the simplifier's do
     * @param origin per level vertex, the full model's vertex it was (-1 or shorter where there is
     *     none), whose normals judge the new triangles' facing, else the level's own
     */
    public static MorphMesh swap(MorphMesh full, MorphMesh level, boolean allPoses, int[] origin) {
        Objects.requireNonNull(full, "full");
        Objects.requireNonNull(origin, "origin");
        if (level.base().triangleCount() == 0 || full.base().triangleCount() == 0) {
            return level;
        }
        return new Run(full, level, allPoses, origin).swapAll();
    }

    private static final class Run {
        final MorphMesh level;
        final Mesh b;
        final List<LevelFit.Pose> poses;
        final int errorPoses;
        final float[][] levelAt; // per pose, the level's positions
        final float[][] fullAt; // per pose, the full model's positions
        final boolean[][] levelMoves; // per pose and level vertex
        final boolean[][] fullMoves; // per pose and full vertex
        final MeshDistance.TriangleGrid[] grids; // per pose over the full model, made when needed
        final int[] fullTris;
        final double minCross2;
        final float[] uv;
        final float[] fullUv;
        final UvGrid[] fullUvs; // per level part, the full part's vertices by texture coordinates
        final int[] group; // level vertices at one base position
        final int[] tri; // every level triangle, parts in order
        final int[] partOf;
        // per error pose and level triangle, the full vertices nearest it in that pose
        final List<List<List<Integer>>> covered = new ArrayList<>();
        final Map<Long, Integer> groupEdges = new HashMap<>();
        final int[] version; // per level triangle, its swaps so far
        final List<List<Integer>> around = new ArrayList<>(); // per group, its triangles
        final Map<Long, long[]> refused = new HashMap<>(); // quad -> its triangles' versions

        Run(MorphMesh full, MorphMesh level, boolean allPoses, int[] origin) {
            this.level = level;
            this.b = level.base();
            this.poses = LevelFit.poses(full, level, origin);
            this.errorPoses = allPoses ? poses.size() : 1;
            int nv = b.vertexCount();
            float[] base = b.positionsView();
            levelAt = new float[poses.size()][];
            fullAt = new float[poses.size()][];
            levelMoves = new boolean[poses.size()][nv];
            fullMoves = new boolean[poses.size()][];
            float[] fullBase = full.base().positionsView();
            for (int k = 0; k < poses.size(); k++) {
                LevelFit.Pose p = poses.get(k);
                levelAt[k] = new float[3 * nv];
                for (int i = 0; i < 3 * nv; i++) {
                    levelAt[k][i] = base[i] + p.delta[i];
                    levelMoves[k][i / 3] |= p.delta[i] != 0;
                }
                fullAt[k] = p.full;
                fullMoves[k] = new boolean[fullBase.length / 3];
                for (int i = 0; i < fullBase.length; i++) {
                    fullMoves[k][i / 3] |= p.full[i] != fullBase[i];
                }
            }
            grids = new MeshDistance.TriangleGrid[poses.size()];
            fullTris = PoseDistances.triangles(full.base());
            double diag = Math.max(full.base().boundsDiagonal(), 1e-30);
            minCross2 = LevelFit.minCross2(diag);
            uv = b.texCoordsView(); // 2 per vertex, as Mesh requires
            fullUv = full.base().texCoordsView();
            fullUvs = new UvGrid[b.parts().size()];
            for (int p = 0; p < fullUvs.length; p++) {
                MeshPart fp = full.base().part(b.parts().get(p).name());
                fullUvs[p] = fp == null ? null : new UvGrid(fullUv, fp);
            }
            group = LevelFit.sameBits(nv, base);
            tri = PoseDistances.triangles(b);
            partOf = new int[tri.length / 3];
            version = new int[partOf.length];
            int at = 0;
            for (int p = 0; p < b.parts().size(); p++) {
                for (int i = 0; i < b.parts().get(p).triangleCount(); i++) {
                    partOf[at++] = p;
                }
            }
            for (int v = 0; v < nv; v++) {
                while (around.size() <= group[v]) {
                    around.add(new ArrayList<>());
                }
            }
            for (int i = 0; i < partOf.length; i++) {
                for (int e = 0; e < 3; e++) {
                    if (!around.get(group[tri[3 * i + e]]).contains(i)) {
                        around.get(group[tri[3 * i + e]]).add(i);
                    }
                    groupEdges.merge(
                            groupKey(tri[3 * i + e], tri[3 * i + (e + 1) % 3]), 1, Integer::sum);
                }
            }
            boolean[] used = new boolean[fullBase.length / 3];
            for (int v : fullTris) {
                used[v] = true;
            }
            double[] bary = new double[3];
            for (int k = 0; k < errorPoses; k++) {
                List<List<Integer>> near = new ArrayList<>();
                for (int i = 0; i < partOf.length; i++) {
                    near.add(new ArrayList<>());
                }
                MeshDistance.TriangleGrid levelGrid =
                        new MeshDistance.TriangleGrid(levelAt[k], tri);
                float[] f = fullAt[k];
                for (int v = 0; v < used.length; v++) {
                    if (used[v]) {
                        near.get(levelGrid.closest(f[3 * v], f[3 * v + 1], f[3 * v + 2], bary))
                                .add(v);
                    }
                }
                covered.add(near);
            }
        }

        MorphMesh swapAll() {
            int swaps = 0;
            for (int pass = 0; pass < PASSES; pass++) {
                int made = pass();
                swaps += made;
                if (made == 0) {
                    break;
                }
            }
            if (swaps == 0) {
                return level;
            }
            List<MeshPart> parts = new ArrayList<>();
            int at = 0;
            for (MeshPart part : b.parts()) {
                int[] idx = Arrays.copyOfRange(tri, 3 * at, 3 * (at + part.triangleCount()));
                at += part.triangleCount();
                parts.add(new MeshPart(part.name(), part.material(), idx));
            }
            return LevelFit.withNormals(level, b.positions(), parts);
        }

        /** One pass over the interior edges, worst quads first; the swaps it made. */
        int pass() {
            Map<Long, int[]> edges = new HashMap<>(); // edge -> {triangle, triangle or -1, count}
            for (int t = 0; t < partOf.length; t++) {
                for (int e = 0; e < 3; e++) {
                    long key = key(tri[3 * t + e], tri[3 * t + (e + 1) % 3]);
                    int[] on = edges.computeIfAbsent(key, x -> new int[] {-1, -1, 0});
                    if (on[2] < 2) {
                        on[on[2]] = t;
                    }
                    on[2]++;
                }
            }
            List<int[]> quads = new ArrayList<>();
            for (Map.Entry<Long, int[]> e : edges.entrySet()) {
                int[] on = e.getValue();
                int[] q = on[2] == 2 ? quad(on[0], on[1]) : null;
                if (q != null
                        && groupEdges.get(groupKey(q[0], q[1])) == 2
                        && !Arrays.equals(refused.get(quadKey(q)), versions(q))) {
                    quads.add(q);
                }
            }
            double[] error = new double[quads.size()];
            Integer[] order = new Integer[quads.size()];
            for (int i = 0; i < quads.size(); i++) {
                int[] q = quads.get(i);
                error[i] = quadError(q, false, Double.MAX_VALUE);
                order[i] = i;
            }
            Arrays.sort(
                    order,
                    (x, y) -> {
                        int c = Double.compare(error[y], error[x]);
                        return c != 0
                                ? c
                                : Long.compare(quadKey(quads.get(x)), quadKey(quads.get(y)));
                    });
            boolean[] touched = new boolean[partOf.length];
            int made = 0;
            for (int i : order) {
                int[] q = quads.get(i);
                int a = q[0], bb = q[1], c = q[2], d = q[3], t1 = q[4], t2 = q[5];
                if (touched[t1] || touched[t2] || group[c] == group[d]) {
                    continue;
                }
                if (groupEdges.getOrDefault(groupKey(c, d), 0) > 0) {
                    continue;
                }
                double bound = GAIN * error[i];
                if (!(quadError(q, true, bound) < bound)
                        || !valid(a, bb, c, d)
                        || movesTexture(q)) {
                    refused.put(quadKey(q), versions(q)); // stays so while t1 and t2 do
                    continue;
                }
                set(t1, a, d, c);
                set(t2, d, bb, c);
                around.get(group[bb]).remove(Integer.valueOf(t1));
                around.get(group[d]).add(t1);
                around.get(group[a]).remove(Integer.valueOf(t2));
                around.get(group[c]).add(t2);
                groupEdges.merge(groupKey(a, bb), -1, Integer::sum);
                groupEdges.merge(groupKey(c, d), 1, Integer::sum);
                recover(t1, t2);
                touched[t1] = true;
                touched[t2] = true;
                made++;
            }
            return made;
        }

        /**
         * Triangles t1 (a, b, c) and t2 (b, a, d) of one part sharing edge ab as {a, b, c, d, t1,
         * t2}, or null where they do not form such a quad.
         */
        int[] quad(int t1, int t2) {
            if (partOf[t1] != partOf[t2]) {
                return null;
            }
            for (int e = 0; e < 3; e++) {
                int a = tri[3 * t1 + e], bb = tri[3 * t1 + (e + 1) % 3];
                for (int f = 0; f < 3; f++) {
                    if (tri[3 * t2 + f] == bb && tri[3 * t2 + (f + 1) % 3] == a) {
                        int c = tri[3 * t1 + (e + 2) % 3], d = tri[3 * t2 + (f + 2) % 3];
                        return c == d ? null : new int[] {a, bb, c, d, t1, t2};
                    }
                }
            }
            return null;
        }

        long[] versions(int[] q) {
            return new long[] {q[4], q[5], version[q[4]], version[q[5]]};
        }

        /**
         * The quad's error with its diagonal as it is ({@code swapped} false: triangles (a, b, c)
         * and (b, a, d)) or swapped ((a, d, c) and (d, b, c)): the largest squared distance over
         * the poses of the triangles' inner points and the diagonal's points to the full surface
         * (the four outer edges are the same either way) and of the full vertices nearest the quad
         * to the level (its two triangles and those around it); once it reaches {@code bound}, some
         * value at or above it.
         */
        double quadError(int[] q, boolean swapped, double bound) {
            int a = q[0], bb = q[1], c = q[2], dd = q[3];
            int u0 = a, u1 = swapped ? dd : bb, u2 = c;
            int w0 = swapped ? dd : bb, w1 = swapped ? bb : a, w2 = swapped ? c : dd;
            int e0 = swapped ? dd : a, e1 = swapped ? c : bb;
            int[] ring = ring(q);
            double worst = 0;
            for (int k = 0; k < errorPoses; k++) {
                List<Integer> near1 = covered.get(k).get(q[4]), near2 = covered.get(k).get(q[5]);
                if (k > 0 && !moves(k, q, near1) && !moves(k, q, near2)) {
                    continue;
                }
                float[] p = levelAt[k];
                MeshDistance.TriangleGrid g = grid(k);
                worst = Math.max(worst, pointsError(g, p, u0, u1, u2));
                worst = Math.max(worst, pointsError(g, p, w0, w1, w2));
                for (double t : ALONG) {
                    double x = (1 - t) * p[3 * e0] + t * p[3 * e1];
                    double y = (1 - t) * p[3 * e0 + 1] + t * p[3 * e1 + 1];
                    double z = (1 - t) * p[3 * e0 + 2] + t * p[3 * e1 + 2];
                    worst = Math.max(worst, g.distanceSquared(x, y, z));
                }
                float[] f = fullAt[k];
                for (List<Integer> near : Arrays.asList(near1, near2)) {
                    for (int v : near) {
                        double x = f[3 * v], y = f[3 * v + 1], z = f[3 * v + 2];
                        double d =
                                Math.min(
                                        distance2(p, u0, u1, u2, x, y, z),
                                        distance2(p, w0, w1, w2, x, y, z));
                        // the triangles around the quad stay: a vertex they are nearer counts so
                        for (int i = 0; i < ring.length && d > worst; i++) {
                            int t = ring[i];
                            d =
                                    Math.min(
                                            d,
                                            distance2(
                                                    p,
                                                    tri[3 * t],
                                                    tri[3 * t + 1],
                                                    tri[3 * t + 2],
                                                    x,
                                                    y,
                                                    z));
                        }
                        worst = Math.max(worst, d);
                    }
                }
                if (worst >= bound) {
                    break;
                }
            }
            return worst;
        }

        /** The triangles that share a corner's position with quad q, but not its own two. */
        int[] ring(int[] q) {
            int[] out = new int[32];
            int n = 0;
            for (int i = 0; i < 4; i++) {
                for (int t : around.get(group[q[i]])) {
                    boolean seen = t == q[4] || t == q[5];
                    for (int j = 0; j < n && !seen; j++) {
                        seen = out[j] == t;
                    }
                    if (!seen) {
                        if (n == out.length) {
                            out = Arrays.copyOf(out, 2 * n);
                        }
                        out[n++] = t;
                    }
                }
            }
            return Arrays.copyOf(out, n);
        }

        /** Whether pose k moves a corner of quad q or a full vertex of {@code near}. */
        boolean moves(int k, int[] q, List<Integer> near) {
            for (int i = 0; i < 4; i++) {
                if (levelMoves[k][q[i]]) {
                    return true;
                }
            }
            for (int v : near) {
                if (fullMoves[k][v]) {
                    return true;
                }
            }
            return false;
        }

        MeshDistance.TriangleGrid grid(int k) {
            if (grids[k] == null) {
                grids[k] = new MeshDistance.TriangleGrid(fullAt[k], fullTris);
            }
            return grids[k];
        }

        static double pointsError(MeshDistance.TriangleGrid g, float[] p, int a, int b, int c) {
            double worst = 0;
            for (double[] w : POINTS) {
                double x = w[0] * p[3 * a] + w[1] * p[3 * b] + w[2] * p[3 * c];
                double y = w[0] * p[3 * a + 1] + w[1] * p[3 * b + 1] + w[2] * p[3 * c + 1];
                double z = w[0] * p[3 * a + 2] + w[1] * p[3 * b + 2] + w[2] * p[3 * c + 2];
                worst = Math.max(worst, g.distanceSquared(x, y, z));
            }
            return worst;
        }

        static double distance2(float[] p, int a, int b, int c, double x, double y, double z) {
            return MeshDistance.closestPoint(p, a, b, c, x, y, z, null);
        }

        /**
         * Whether triangles (a, d, c) and (d, b, c) may replace (a, b, c) and (b, a, d): neither
         * degenerate nor facing away from its corners' normals in any pose, their texture triangles
         * turned as the old one (where it has any texture area).
         */
        boolean valid(int a, int bb, int c, int d) {
            for (int k = 0; k < poses.size(); k++) {
                float[] p = levelAt[k];
                float[] n = poses.get(k).normals;
                if (!faces(p, n, a, d, c) || !faces(p, n, d, bb, c)) {
                    return false;
                }
            }
            // a texture triangle of no area (a model without texture coordinates) says nothing
            double before = uvArea(a, bb, c);
            return before == 0
                    || (Math.signum(uvArea(a, d, c)) == Math.signum(before)
                            && Math.signum(uvArea(d, bb, c)) == Math.signum(before));
        }

        /**
         * Whether swapping quad q raises its texture deviation: the largest squared distance, over
         * the error poses, between each full vertex of the part in the quad's texture footprint
         * (and within the quad's size of it, so a mirrored half of the texture does not count) and
         * the level's point at its texture coordinates, with the diagonal as it is and swapped.
         */
        boolean movesTexture(int[] q) {
            UvGrid g = fullUvs[partOf[q[4]]];
            if (g == null) {
                return false;
            }
            int a = q[0], bb = q[1], c = q[2], d = q[3];
            int[][] before = {{a, bb, c}, {bb, a, d}};
            int[][] after = {{a, d, c}, {d, bb, c}};
            float[] p0 = levelAt[0];
            double size = 0; // the quad's largest squared corner distance, in the neutral
            for (int i = 0; i < 4; i++) {
                for (int j = i + 1; j < 4; j++) {
                    double dd = 0;
                    for (int e = 0; e < 3; e++) {
                        double t = p0[3 * q[i] + e] - p0[3 * q[j] + e];
                        dd += t * t;
                    }
                    size = Math.max(size, dd);
                }
            }
            boolean[] cornersMove = new boolean[errorPoses];
            for (int k = 1; k < errorPoses; k++) {
                cornersMove[k] = moves(k, q, Collections.emptyList());
            }
            float[] f0 = fullAt[0];
            double worstBefore = 0, worstAfter = 0;
            double[] w = new double[3];
            for (int v : g.near(uv, q)) {
                int[] in = inside(before, v, w);
                if (in == null || w[0] < 0 || w[1] < 0 || w[2] < 0) {
                    continue; // outside the quad's texture footprint
                }
                double x0 = f0[3 * v], y0 = f0[3 * v + 1], z0 = f0[3 * v + 2];
                double far =
                        Math.min(
                                distance2(p0, a, bb, c, x0, y0, z0),
                                distance2(p0, bb, a, d, x0, y0, z0));
                if (far > size) {
                    continue;
                }
                double[] wb = w.clone();
                int[] out = inside(after, v, w);
                if (out == null) {
                    return true; // the new triangles would have no texture where the old one had
                }
                for (int k = 0; k < errorPoses; k++) {
                    if (k > 0 && !fullMoves[k][v] && !cornersMove[k]) {
                        continue;
                    }
                    worstBefore = Math.max(worstBefore, deviation(k, in, wb, v));
                    worstAfter = Math.max(worstAfter, deviation(k, out, w, v));
                }
            }
            return worstAfter > worstBefore;
        }

        /**
         * Of two triangles, the one whose texture triangle holds full vertex v's coordinates most
         * inside (its smallest weight the largest), its weights in w.
         */
        int[] inside(int[][] pair, int v, double[] w) {
            int[] best = null;
            double bestMin = Double.NEGATIVE_INFINITY;
            double[] t = new double[3];
            for (int[] tr : pair) {
                if (!UvGrid.weights(uv, tr, fullUv[2 * v], fullUv[2 * v + 1], t)) {
                    continue;
                }
                double m = Math.min(t[0], Math.min(t[1], t[2]));
                if (m > bestMin) {
                    bestMin = m;
                    best = tr;
                    System.arraycopy(t, 0, w, 0, 3);
                }
            }
            return best;
        }

        /** Squared distance in pose k of full vertex v to the level's point at weights w of tr. */
        double deviation(int k, int[] tr, double[] w, int v) {
            float[] p = levelAt[k];
            float[] f = fullAt[k];
            double out = 0;
            for (int e = 0; e < 3; e++) {
                double at =
                        w[0] * p[3 * tr[0] + e] + w[1] * p[3 * tr[1] + e] + w[2] * p[3 * tr[2] + e];
                double dd = at - f[3 * v + e];
                out += dd * dd;
            }
            return out;
        }

        boolean faces(float[] p, float[] normals, int a, int bb, int c) {
            double[] n = VertexNormals.cross(p, a, bb, c);
            if (n[0] * n[0] + n[1] * n[1] + n[2] * n[2] <= minCross2) {
                return false;
            }
            double agree = 0;
            for (int v : new int[] {a, bb, c}) {
                agree +=
                        n[0] * normals[3 * v]
                                + n[1] * normals[3 * v + 1]
                                + n[2] * normals[3 * v + 2];
            }
            return agree > 0;
        }

        double uvArea(int a, int bb, int c) {
            return (uv[2 * bb] - uv[2 * a]) * (uv[2 * c + 1] - uv[2 * a + 1])
                    - (uv[2 * c] - uv[2 * a]) * (uv[2 * bb + 1] - uv[2 * a + 1]);
        }

        void set(int t, int a, int bb, int c) {
            version[t]++;
            tri[3 * t] = a;
            tri[3 * t + 1] = bb;
            tri[3 * t + 2] = c;
        }

        /**
         * Shares the full vertices nearest two swapped triangles in each pose by which of them is
         * nearer now.
         */
        void recover(int t1, int t2) {
            for (int k = 0; k < errorPoses; k++) {
                List<Integer> near1 = covered.get(k).get(t1), near2 = covered.get(k).get(t2);
                List<Integer> all = new ArrayList<>(near1);
                all.addAll(near2);
                near1.clear();
                near2.clear();
                float[] p = levelAt[k];
                float[] f = fullAt[k];
                for (int v : all) {
                    double x = f[3 * v], y = f[3 * v + 1], z = f[3 * v + 2];
                    double d1 =
                            distance2(p, tri[3 * t1], tri[3 * t1 + 1], tri[3 * t1 + 2], x, y, z);
                    double d2 =
                            distance2(p, tri[3 * t2], tri[3 * t2 + 1], tri[3 * t2 + 2], x, y, z);
                    (d1 <= d2 ? near1 : near2).add(v);
                }
            }
        }

        long groupKey(int u, int v) {
            return key(group[u], group[v]);
        }

        static long quadKey(int[] q) {
            return key(q[0], q[1]);
        }

        static long key(int u, int v) {
            int lo = Math.min(u, v), hi = Math.max(u, v);
            return ((long) lo << 32) | (hi & 0xffffffffL);
        }
    }

    /** The vertices of a part by texture coordinates: a uniform grid over their box. */
    static final class UvGrid {
        private final double minU, minV, cell;
        private final int nu, nv;
        private final int[][] cells;

        UvGrid(float[] uv, MeshPart part) {
            TreeSet<Integer> vs = new TreeSet<>();
            for (int i = 0; i < part.indexCount(); i++) {
                vs.add(part.index(i));
            }
            double u0 = Double.MAX_VALUE, v0 = Double.MAX_VALUE, u1 = -Double.MAX_VALUE;
            double v1 = -Double.MAX_VALUE;
            for (int v : vs) {
                u0 = Math.min(u0, uv[2 * v]);
                u1 = Math.max(u1, uv[2 * v]);
                v0 = Math.min(v0, uv[2 * v + 1]);
                v1 = Math.max(v1, uv[2 * v + 1]);
            }
            if (vs.isEmpty()) {
                u0 = v0 = u1 = v1 = 0;
            }
            double extent = Math.max(Math.max(u1 - u0, v1 - v0), 1e-12);
            int side = (int) Math.max(1, Math.min(1024, Math.ceil(Math.sqrt(vs.size()))));
            cell = extent / side;
            minU = u0;
            minV = v0;
            nu = (int) Math.min(side, Math.floor((u1 - u0) / cell)) + 1;
            nv = (int) Math.min(side, Math.floor((v1 - v0) / cell)) + 1;
            int[] count = new int[nu * nv];
            for (int v : vs) {
                count[index(uv[2 * v], uv[2 * v + 1])]++;
            }
            cells = new int[nu * nv][];
            for (int i = 0; i < cells.length; i++) {
                cells[i] = new int[count[i]];
                count[i] = 0;
            }
            for (int v : vs) {
                int i = index(uv[2 * v], uv[2 * v + 1]);
                cells[i][count[i]++] = v;
            }
        }

        private int column(double u) {
            return (int) Math.max(0, Math.min(nu - 1, Math.floor((u - minU) / cell)));
        }

        private int row(double v) {
            return (int) Math.max(0, Math.min(nv - 1, Math.floor((v - minV) / cell)));
        }

        private int index(double u, double v) {
            return row(v) * nu + column(u);
        }

        /**
         * The vertices in the box of the texture coordinates {@code levelUv} gives corners q[0..3].
         */
        List<Integer> near(float[] levelUv, int[] q) {
            double u0 = Double.MAX_VALUE, v0 = Double.MAX_VALUE, u1 = -Double.MAX_VALUE;
            double v1 = -Double.MAX_VALUE;
            for (int i = 0; i < 4; i++) {
                u0 = Math.min(u0, levelUv[2 * q[i]]);
                u1 = Math.max(u1, levelUv[2 * q[i]]);
                v0 = Math.min(v0, levelUv[2 * q[i] + 1]);
                v1 = Math.max(v1, levelUv[2 * q[i] + 1]);
            }
            List<Integer> out = new ArrayList<>();
            for (int r = row(v0); r <= row(v1); r++) {
                for (int c = column(u0); c <= column(u1); c++) {
                    for (int v : cells[r * nu + c]) {
                        out.add(v);
                    }
                }
            }
            return out;
        }

        /**
         * The barycentric weights of (u, v) in texture triangle tr of {@code uv}, into w; false
         * where the triangle has no texture area.
         */
        static boolean weights(float[] uv, int[] tr, double u, double v, double[] w) {
            double ax = uv[2 * tr[0]], ay = uv[2 * tr[0] + 1];
            double bx = uv[2 * tr[1]] - ax, by = uv[2 * tr[1] + 1] - ay;
            double cx = uv[2 * tr[2]] - ax, cy = uv[2 * tr[2] + 1] - ay;
            double det = bx * cy - cx * by;
            if (det == 0) {
                return false;
            }
            double px = u - ax, py = v - ay;
            w[1] = (px * cy - cx * py) / det;
            w[2] = (bx * py - px * by) / det;
            w[0] = 1 - w[1] - w[2];
            return true;
        }
    }
}
