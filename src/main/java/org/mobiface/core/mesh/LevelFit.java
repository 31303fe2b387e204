package org.mobiface.core.mesh;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Random;

/**
 * Moves the vertices of a level of detail toward the surface of the full model it was made from, in
 * every pose at once, keeping its triangles, texture coordinates and position deltas: the distance
 * energy of mesh optimization (H. Hoppe, T. DeRose, T. Duchamp, J. McDonald, W. Stuetzle, "Mesh
 * optimization", SIGGRAPH 1993) with its spring term, taken to the poses and to both sides.
 *
 * <p>Half-edge collapse keeps every vertex where the full model had one, so a coarse convex region
 * is a set of chords inside the surface. With the level's connectivity fixed, each iteration
 * projects samples of each full part onto the level's part of the same name, and samples of the
 * level's part onto the full one, in the neutral and in every pose (in the neutral alone for a
 * target-blind level; a vertex's position in pose p is its base position plus its unchanged delta,
 * so the unknowns are the base positions), and solves the linear least-squares problem for the base
 * positions: Σ over the samples of the squared distance between the sample and its projection, plus
 * a spring on every edge.
 *
 * <p>What stays: the vertices the caller fixes (the simplifier's locks), every feature point, every
 * vertex that meets a vertex at another position in some pose (closures and contacts: moving one
 * side would open them), and the vertices of parts the full model does not have. Vertices at one
 * position (a texture seam, a border two parts share) move together. A move that would make a
 * triangle degenerate, or turn it away from the full model's normals at its corners in a pose where
 * it agreed with them before, is refused: its corners keep their previous positions and the
 * iteration is solved again.
 *
 * <p>A triangle's facing is judged against the full model's normals at its corners' origins (as the
 * simplifier judges it), and the level's normals are then recomputed from the fitted triangles in
 * every pose as the simplifier computes them, with the targets' normal deltas. Deterministic;
 * stateless and thread-safe.
 */
public final class LevelFit {
    /** Rounds of projection and solve. */
    static final int ITERATIONS = 4;

    /**
     * Random samples per level triangle, pose and side (the corners come on top on the level's).
     */
    static final int SAMPLES_PER_TRIANGLE = 8;

    /** Spring weight, relative to the samples per triangle (Hoppe et al.'s κ). */
    static final double SPRING = 0.001;

    /** Two vertices closer than this (× the diagonal) in some pose are a contact. */
    static final double CONTACT = 1e-4;

    private static final int GUARD_ROUNDS = 8;

    private LevelFit() {}

    /**
     * The level with its vertices fitted to {@code full}.
     *
     * @param fixed per level vertex, true where it must stay (may be shorter: the rest are free)
     * @param origin per level vertex, the full model's vertex it was (-1 or shorter where there is
     *     none): a triangle's facing is judged against the full model's normals at its corners'
     *     origins in each pose, as the simplifier judges it, else against the level's own normals
     * @param allPoses true: the samples are projected in the neutral and every pose; false: in the
     *     neutral only (a target-blind level, fitted blind to the targets as it was ranked). The
     *     refusals (degenerate or turned triangles) and the contacts that stay are judged in every
     *     pose either way, as the simplifier's checks are.
     */
    public static MorphMesh fit(
            MorphMesh full, MorphMesh level, boolean[] fixed, int[] origin, boolean allPoses) {
        Objects.requireNonNull(full, "full");
        Objects.requireNonNull(fixed, "fixed");
        Objects.requireNonNull(origin, "origin");
        Mesh b = level.base();
        int nv = b.vertexCount();
        double diag = Math.max(full.base().boundsDiagonal(), 1e-30);
        List<Pose> poses = poses(full, level, origin);
        float[] pos = b.positions();
        int[] group = sameBits(nv, pos);
        int groups = 0;
        for (int g : group) {
            groups = Math.max(groups, g + 1);
        }
        boolean[] stays = new boolean[groups];
        boolean[] used = new boolean[nv];
        List<Part> parts = new ArrayList<>();
        for (MeshPart lp : b.parts()) {
            MeshPart fp = full.base().part(lp.name());
            for (int i = 0; i < lp.indexCount(); i++) {
                used[lp.index(i)] = true;
                if (fp == null) {
                    stays[group[lp.index(i)]] = true;
                }
            }
            if (fp != null) {
                parts.add(new Part(lp, fp, allPoses ? poses : poses.subList(0, 1)));
            }
        }
        for (int v = 0; v < nv; v++) {
            if (used[v] && ((v < fixed.length && fixed[v]) || !Float.isFinite(pos[3 * v]))) {
                stays[group[v]] = true;
            }
        }
        for (FeaturePoint f : level.featurePoints().values()) {
            stays[group[f.vertex()]] = true;
        }
        markContacts(pos, poses, group, used, CONTACT * diag, stays);
        boolean[] moving = new boolean[groups];
        int n = 0;
        for (int g = 0; g < groups; g++) {
            moving[g] = !stays[g];
            n += moving[g] ? 1 : 0;
        }
        if (n == 0 || parts.isEmpty()) {
            return level;
        }
        Random random = new Random(1);
        for (Part p : parts) {
            p.sample(random);
        }
        for (int it = 0; it < ITERATIONS; it++) {
            float[] before = pos.clone();
            for (Part p : parts) {
                p.project(before);
            }
            boolean accepted = false;
            for (int round = 0; round < GUARD_ROUNDS && !accepted; round++) {
                System.arraycopy(before, 0, pos, 0, pos.length);
                int[] index = new int[groups];
                int count = 0;
                for (int g = 0; g < groups; g++) {
                    index[g] = moving[g] ? count++ : -1;
                }
                if (count == 0) {
                    accepted = true;
                    break;
                }
                NormalEquations eq = new NormalEquations(count, group, index, b.parts());
                for (Part p : parts) {
                    p.accumulate(pos, eq);
                }
                double[][] x = eq.solve(initial(pos, group, index, count));
                for (int v = 0; v < nv; v++) {
                    int i = index[group[v]];
                    if (i >= 0) {
                        for (int k = 0; k < 3; k++) {
                            pos[3 * v + k] = (float) x[k][i];
                        }
                    }
                }
                accepted = !refuseBadMoves(b, poses, before, pos, group, moving, diag);
            }
            if (!accepted) {
                System.arraycopy(before, 0, pos, 0, pos.length);
                break;
            }
        }
        return withNormals(level, pos, level.base().parts());
    }

    /**
     * The level at the fitted base positions, its normals recomputed as the simplifier computes a
     * level's (area-weighted per pose from its triangles, one normal for the vertices that shared
     * one before: the wedges of a position the simplifier smoothed together) and each target's
     * normal deltas against the new neutral normals, listing the vertices it moves or whose normal
     * it changes by more than 1e-6. Position deltas are kept; the triangles are {@code parts} (the
     * level's own, or the same parts with swapped diagonals: {@link EdgeSwap}).
     */
    static MorphMesh withNormals(MorphMesh level, float[] pos, List<MeshPart> parts) {
        Mesh b = level.base();
        int nv = b.vertexCount();
        float[] oldPos = b.positionsView();
        float[] oldNormals = b.normalsView();
        int[] smooth = sameBits(nv, oldPos, oldNormals);
        float[] zero = new float[3 * nv];
        float[] neutral = normals(parts, pos, zero, smooth, oldNormals);
        List<MorphTarget> targets = new ArrayList<>();
        for (MorphTarget t : level.targets()) {
            float[] delta = new float[3 * nv];
            boolean[] listed = new boolean[nv];
            int[] tv = t.verticesView();
            float[] pd = t.positionDeltasView();
            for (int i = 0; i < tv.length; i++) {
                listed[tv[i]] = true;
                System.arraycopy(pd, 3 * i, delta, 3 * tv[i], 3);
            }
            float[] posed = normals(parts, pos, delta, smooth, oldNormals);
            List<Integer> verts = new ArrayList<>();
            for (int v = 0; v < nv; v++) {
                boolean moved = false;
                for (int k = 0; k < 3; k++) {
                    moved |= Math.abs(posed[3 * v + k] - neutral[3 * v + k]) > 1e-6f;
                }
                if (listed[v] || moved) {
                    verts.add(v);
                }
            }
            int[] vs = new int[verts.size()];
            float[] d = new float[3 * vs.length];
            float[] nd = new float[3 * vs.length];
            for (int i = 0; i < vs.length; i++) {
                vs[i] = verts.get(i);
                for (int k = 0; k < 3; k++) {
                    d[3 * i + k] = delta[3 * vs[i] + k];
                    nd[3 * i + k] = posed[3 * vs[i] + k] - neutral[3 * vs[i] + k];
                }
            }
            targets.add(new MorphTarget(t.name(), vs, d, nd));
        }
        Mesh fitted =
                new Mesh(
                        pos,
                        neutral,
                        b.texCoords(),
                        parts,
                        new ArrayList<>(b.materials().values()),
                        new ArrayList<>(b.textures().values()));
        return new MorphMesh(fitted, targets, new ArrayList<>(level.featurePoints().values()));
    }

    /** Area-weighted normals of pos + delta, summed over each smoothing group; else fallback. */
    private static float[] normals(
            List<MeshPart> parts, float[] pos, float[] delta, int[] smooth, float[] fallback) {
        int nv = pos.length / 3;
        double[] acc = new double[3 * nv];
        for (MeshPart part : parts) {
            for (int i = 0; i < part.indexCount(); i += 3) {
                int[] c = {part.index(i), part.index(i + 1), part.index(i + 2)};
                double[] n = cross(pos, delta, c);
                for (int v : c) {
                    for (int k = 0; k < 3; k++) {
                        acc[3 * smooth[v] + k] += n[k];
                    }
                }
            }
        }
        float[] out = new float[3 * nv];
        for (int v = 0; v < nv; v++) {
            int g = smooth[v];
            double x = acc[3 * g], y = acc[3 * g + 1], z = acc[3 * g + 2];
            double l = Math.sqrt(x * x + y * y + z * z);
            for (int k = 0; k < 3; k++) {
                out[3 * v + k] = l > 0 ? (float) (acc[3 * g + k] / l) : fallback[3 * v + k];
            }
        }
        return out;
    }

    /** The neutral and every level target the full model also has, as dense delta arrays. */
    static List<Pose> poses(MorphMesh full, MorphMesh level, int[] origin) {
        List<Pose> out = new ArrayList<>();
        int nv = level.base().vertexCount();
        float[] levelNormals = level.base().normalsView();
        float[] fullNormals = full.base().normalsView();
        float[] n0 = new float[3 * nv];
        for (int v = 0; v < nv; v++) {
            int o = v < origin.length ? origin[v] : -1;
            for (int k = 0; k < 3; k++) {
                n0[3 * v + k] = o >= 0 ? fullNormals[3 * o + k] : levelNormals[3 * v + k];
            }
        }
        out.add(new Pose(full.base().positions(), new float[3 * nv], n0));
        for (MorphTarget t : level.targets()) {
            MorphTarget ft = full.target(t.name());
            if (ft == null) {
                continue;
            }
            float[] d = new float[3 * nv];
            float[] nd = n0.clone();
            int[] v = t.verticesView();
            float[] pd = t.positionDeltasView();
            float[] ndv = t.normalDeltasView();
            for (int i = 0; i < v.length; i++) {
                for (int k = 0; k < 3; k++) {
                    d[3 * v[i] + k] = pd[3 * i + k];
                }
            }
            // the normals in this pose: the full model's at the origins, else the level's
            float[] fullDelta = new float[fullNormals.length];
            int[] fv = ft.verticesView();
            float[] fnd = ft.normalDeltasView();
            for (int i = 0; i < fv.length; i++) {
                for (int k = 0; k < 3; k++) {
                    fullDelta[3 * fv[i] + k] = fnd[3 * i + k];
                }
            }
            for (int u = 0; u < nv; u++) {
                int o = u < origin.length ? origin[u] : -1;
                for (int k = 0; o >= 0 && k < 3; k++) {
                    nd[3 * u + k] += fullDelta[3 * o + k];
                }
            }
            for (int i = 0; i < v.length; i++) {
                int o = v[i] < origin.length ? origin[v[i]] : -1;
                for (int k = 0; o < 0 && k < 3; k++) {
                    nd[3 * v[i] + k] += ndv[3 * i + k];
                }
            }
            out.add(new Pose(PoseDistances.posed(full.base(), ft), d, nd));
        }
        return out;
    }

    /**
     * Vertices whose three floats in every array are the same bits share a group; groups numbered
     * from 0 in order of first appearance.
     */
    static int[] sameBits(int nv, float[]... arrays) {
        int[] group = new int[nv];
        Map<List<Integer>, Integer> seen = new HashMap<>();
        for (int v = 0; v < nv; v++) {
            List<Integer> key = new ArrayList<>();
            for (float[] a : arrays) {
                for (int k = 0; k < 3; k++) {
                    key.add(Float.floatToIntBits(a[3 * v + k]));
                }
            }
            group[v] = seen.computeIfAbsent(key, x -> seen.size());
        }
        return group;
    }

    /**
     * Marks the groups of vertices that come within {@code tolerance} of a vertex of another group
     * in some pose (a spatial hash of cells the tolerance in size, per pose).
     */
    private static void markContacts(
            float[] pos,
            List<Pose> poses,
            int[] group,
            boolean[] used,
            double tolerance,
            boolean[] stays) {
        int nv = group.length;
        double t2 = tolerance * tolerance;
        for (Pose p : poses) {
            Map<Long, List<Integer>> cells = new HashMap<>();
            double[] at = new double[3 * nv];
            for (int v = 0; v < nv; v++) {
                for (int k = 0; k < 3; k++) {
                    at[3 * v + k] = pos[3 * v + k] + p.delta[3 * v + k];
                }
                if (used[v]) {
                    cells.computeIfAbsent(cell(at, v, tolerance, 0, 0, 0), c -> new ArrayList<>())
                            .add(v);
                }
            }
            for (int v = 0; v < nv; v++) {
                if (!used[v]) {
                    continue;
                }
                for (int dx = -1; dx <= 1; dx++) {
                    for (int dy = -1; dy <= 1; dy++) {
                        for (int dz = -1; dz <= 1; dz++) {
                            List<Integer> c = cells.get(cell(at, v, tolerance, dx, dy, dz));
                            for (int i = 0; c != null && i < c.size(); i++) {
                                int u = c.get(i);
                                if (group[u] != group[v] && distance2(at, u, v) < t2) {
                                    stays[group[u]] = true;
                                    stays[group[v]] = true;
                                }
                            }
                        }
                    }
                }
            }
        }
    }

    private static long cell(double[] at, int v, double size, int dx, int dy, int dz) {
        long x = (long) Math.floor(at[3 * v] / size) + dx;
        long y = (long) Math.floor(at[3 * v + 1] / size) + dy;
        long z = (long) Math.floor(at[3 * v + 2] / size) + dz;
        return (x * 73856093L) ^ (y * 19349663L) ^ (z * 83492791L);
    }

    private static double distance2(double[] at, int u, int v) {
        double dx = at[3 * u] - at[3 * v], dy = at[3 * u + 1] - at[3 * v + 1];
        double dz = at[3 * u + 2] - at[3 * v + 2];
        return dx * dx + dy * dy + dz * dz;
    }

    private static double[][] initial(float[] pos, int[] group, int[] index, int count) {
        double[][] x = new double[3][count];
        for (int v = 0; v < group.length; v++) {
            int i = index[group[v]];
            if (i >= 0) {
                for (int k = 0; k < 3; k++) {
                    x[k][i] = pos[3 * v + k];
                }
            }
        }
        return x;
    }

    /**
     * Checks every triangle with a moved corner in every pose; where one has become degenerate or
     * turned away from its corners' normals (and was not before), fixes its moved corners for the
     * rest of the fit and returns true (the caller solves again from {@code before}).
     */
    private static boolean refuseBadMoves(
            Mesh b,
            List<Pose> poses,
            float[] before,
            float[] after,
            int[] group,
            boolean[] moving,
            double diag) {
        boolean refused = false;
        double minCross2 = minCross2(diag);
        for (MeshPart part : b.parts()) {
            for (int t = 0; t < part.triangleCount(); t++) {
                int[] c = {part.index(3 * t), part.index(3 * t + 1), part.index(3 * t + 2)};
                boolean moved = false;
                for (int v : c) {
                    moved |= moving[group[v]];
                }
                if (!moved) {
                    continue;
                }
                for (Pose p : poses) {
                    double[] nb = cross(before, p.delta, c);
                    double[] na = cross(after, p.delta, c);
                    double agreeBefore = 0, agreeAfter = 0;
                    for (int v : c) {
                        for (int k = 0; k < 3; k++) {
                            double nk = p.normals[3 * v + k];
                            agreeBefore += nb[k] * nk;
                            agreeAfter += na[k] * nk;
                        }
                    }
                    double area2 = na[0] * na[0] + na[1] * na[1] + na[2] * na[2];
                    if (area2 <= minCross2 || (agreeBefore > 0 && agreeAfter <= 0)) {
                        for (int v : c) {
                            refused |= moving[group[v]];
                            moving[group[v]] = false;
                        }
                        break;
                    }
                }
            }
        }
        return refused;
    }

    /**
     * The squared length below which a triangle's cross product counts as degenerate for the fit
     * and the swap: twice the simplifier's ({@link MorphAwareSimplifier#DEGENERATE_AREA} × 2 ×
     * diag², the levels' test), squared: 16e-20 diag⁴.
     */
    static double minCross2(double diag) {
        return 16e-20 * diag * diag * diag * diag;
    }

    private static double[] cross(float[] pos, float[] delta, int[] c) {
        double[] q = new double[9];
        for (int i = 0; i < 3; i++) {
            for (int k = 0; k < 3; k++) {
                q[3 * i + k] = pos[3 * c[i] + k] + delta[3 * c[i] + k];
            }
        }
        double ux = q[3] - q[0], uy = q[4] - q[1], uz = q[5] - q[2];
        double vx = q[6] - q[0], vy = q[7] - q[1], vz = q[8] - q[2];
        return new double[] {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
    }

    /**
     * One pose: the full model's positions in it, the level's deltas (dense) and the normals a
     * level triangle's facing is judged by.
     */
    static final class Pose {
        final float[] full;
        final float[] delta;
        final float[] normals;

        Pose(float[] full, float[] delta, float[] normals) {
            this.full = full;
            this.delta = delta;
            this.normals = normals;
        }
    }

    /** A level part with the full part of its name: samples of both, per pose. */
    private static final class Part {
        private final MeshPart level;
        private final int[] tris; // the level part's triangles
        private final int[] fullTriangles;
        private final List<Pose> poses;
        private final List<MeshDistance.TriangleGrid> fullGrids = new ArrayList<>();
        private double[][] fullSamples; // per pose: x, y, z per sample
        private double[] levelBary; // per sample on the level: three weights
        private int[] levelTriangle;
        private int[][] onLevel; // per pose and full sample: the level triangle it projects to
        private double[][] onLevelWeights; // ... and the weights of its corners
        private double[][] onFull; // per pose and level sample: its closest point on the full part

        Part(MeshPart level, MeshPart full, List<Pose> poses) {
            this.level = level;
            this.poses = poses;
            this.tris = indices(level);
            this.fullTriangles = indices(full);
            for (Pose p : poses) {
                fullGrids.add(new MeshDistance.TriangleGrid(p.full, fullTriangles));
            }
        }

        /** Fixed samples: area-weighted on the full part (per pose), barycentric on the level. */
        void sample(Random random) {
            int nt = level.triangleCount();
            int count = SAMPLES_PER_TRIANGLE * nt;
            fullSamples = new double[poses.size()][];
            int ft = fullTriangles.length / 3;
            for (int pi = 0; pi < poses.size(); pi++) {
                float[] p = poses.get(pi).full;
                double[] cumulative = new double[ft];
                double total = 0;
                for (int t = 0; t < ft; t++) {
                    total +=
                            MeshDistance.area(
                                    p,
                                    fullTriangles[3 * t],
                                    fullTriangles[3 * t + 1],
                                    fullTriangles[3 * t + 2]);
                    cumulative[t] = total;
                }
                double[] s = new double[3 * count];
                for (int i = 0; i < count; i++) {
                    int t = Arrays.binarySearch(cumulative, random.nextDouble() * total);
                    t = Math.min(t < 0 ? -t - 1 : t, ft - 1);
                    double[] w = uniform(random);
                    for (int k = 0; k < 3; k++) {
                        s[3 * i + k] =
                                w[0] * p[3 * fullTriangles[3 * t] + k]
                                        + w[1] * p[3 * fullTriangles[3 * t + 1] + k]
                                        + w[2] * p[3 * fullTriangles[3 * t + 2] + k];
                    }
                }
                fullSamples[pi] = s;
            }
            int per = SAMPLES_PER_TRIANGLE + 3;
            levelBary = new double[3 * per * nt];
            levelTriangle = new int[per * nt];
            for (int t = 0, i = 0; t < nt; t++) {
                for (int j = 0; j < per; j++, i++) {
                    double[] w =
                            j < 3
                                    ? new double[] {j == 0 ? 1 : 0, j == 1 ? 1 : 0, j == 2 ? 1 : 0}
                                    : uniform(random);
                    System.arraycopy(w, 0, levelBary, 3 * i, 3);
                    levelTriangle[i] = t;
                }
            }
        }

        /**
         * Projects the samples for the level's positions {@code pos}, in every pose: each of the
         * full part's samples to its closest point on the level (a triangle and its weights), each
         * of the level's to its closest point on the full part.
         */
        void project(float[] pos) {
            double[] bary = new double[3];
            int poseCount = poses.size();
            onLevel = new int[poseCount][];
            onLevelWeights = new double[poseCount][];
            onFull = new double[poseCount][];
            for (int pi = 0; pi < poseCount; pi++) {
                Pose p = poses.get(pi);
                float[] at = pos.clone();
                for (int i = 0; i < at.length; i++) {
                    at[i] += p.delta[i];
                }
                MeshDistance.TriangleGrid grid = new MeshDistance.TriangleGrid(at, tris);
                double[] s = fullSamples[pi];
                int[] t = new int[s.length / 3];
                double[] w = new double[s.length];
                for (int i = 0; i < t.length; i++) {
                    t[i] = grid.closest(s[3 * i], s[3 * i + 1], s[3 * i + 2], bary);
                    System.arraycopy(bary, 0, w, 3 * i, 3);
                }
                onLevel[pi] = t;
                onLevelWeights[pi] = w;
                MeshDistance.TriangleGrid full = fullGrids.get(pi);
                double[] q = new double[3 * levelTriangle.length];
                for (int i = 0; i < levelTriangle.length; i++) {
                    int lt = levelTriangle[i];
                    double x = 0, y = 0, z = 0;
                    for (int k = 0; k < 3; k++) {
                        int v = tris[3 * lt + k];
                        double wk = levelBary[3 * i + k];
                        x += wk * at[3 * v];
                        y += wk * at[3 * v + 1];
                        z += wk * at[3 * v + 2];
                    }
                    int ft = full.closest(x, y, z, bary);
                    for (int k = 0; k < 3; k++) {
                        int v = fullTriangles[3 * ft + k];
                        for (int d = 0; d < 3; d++) {
                            q[3 * i + d] += bary[k] * p.full[3 * v + d];
                        }
                    }
                }
                onFull[pi] = q;
            }
        }

        /**
         * Adds this part's samples, as {@link #project} last placed them, in every pose, and its
         * springs to the equations.
         */
        void accumulate(float[] pos, NormalEquations eq) {
            int nt = level.triangleCount();
            int samples = 0;
            for (int pi = 0; pi < poses.size(); pi++) {
                Pose p = poses.get(pi);
                add(onLevel[pi], onLevelWeights[pi], fullSamples[pi], p, pos, eq);
                add(levelTriangle, levelBary, onFull[pi], p, pos, eq);
                samples += onLevel[pi].length + levelTriangle.length;
            }
            double spring = SPRING * samples / Math.max(nt, 1);
            for (int t = 0; t < nt; t++) {
                for (int e = 0; e < 3; e++) {
                    eq.spring(tris[3 * t + e], tris[3 * t + (e + 1) % 3], spring, pos);
                }
            }
        }

        /** Sample i: corners of level triangle triangle[i], weights w[3i..], target q[3i..]. */
        private void add(
                int[] triangle, double[] w, double[] q, Pose p, float[] pos, NormalEquations eq) {
            int[] c = new int[3];
            double[] wi = new double[3];
            for (int i = 0; i < triangle.length; i++) {
                for (int k = 0; k < 3; k++) {
                    c[k] = tris[3 * triangle[i] + k];
                    wi[k] = w[3 * i + k];
                }
                eq.add(c, wi, q[3 * i], q[3 * i + 1], q[3 * i + 2], pos, p.delta);
            }
        }

        private static int[] indices(MeshPart part) {
            int[] out = new int[part.indexCount()];
            for (int i = 0; i < out.length; i++) {
                out[i] = part.index(i);
            }
            return out;
        }

        private static double[] uniform(Random random) {
            double r1 = Math.sqrt(random.nextDouble());
            double r2 = random.nextDouble();
            return new double[] {1 - r1, r1 * (1 - r2), r1 * r2};
        }
    }

    /**
     * The least-squares problem's normal equations A x = r, one unknown per moving group and one
     * matrix for the three coordinates: A is sparse (groups that share a triangle), stored per row
     * as sorted columns; solved by conjugate gradients with a Jacobi preconditioner.
     */
    static final class NormalEquations {
        private final int[] group;
        private final int[] index;
        private final int[][] columns;
        private final double[][] values;
        private final double[][] rhs;

        NormalEquations(int n, int[] group, int[] index, List<MeshPart> parts) {
            this.group = group;
            this.index = index;
            List<java.util.TreeSet<Integer>> rows = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                java.util.TreeSet<Integer> row = new java.util.TreeSet<>();
                row.add(i);
                rows.add(row);
            }
            for (MeshPart part : parts) {
                for (int i = 0; i < part.indexCount(); i += 3) {
                    for (int a = 0; a < 3; a++) {
                        int ia = index[group[part.index(i + a)]];
                        for (int c = 0; c < 3 && ia >= 0; c++) {
                            int ic = index[group[part.index(i + c)]];
                            if (ic >= 0) {
                                rows.get(ia).add(ic);
                            }
                        }
                    }
                }
            }
            columns = new int[n][];
            values = new double[n][];
            for (int i = 0; i < n; i++) {
                columns[i] = rows.get(i).stream().mapToInt(Integer::intValue).toArray();
                values[i] = new double[columns[i].length];
            }
            rhs = new double[3][n];
        }

        /** One sample: Σ_k w_k (x_k + δ_k) should be q; fixed corners go to the right-hand side. */
        void add(int[] c, double[] w, double qx, double qy, double qz, float[] pos, float[] delta) {
            double[] r = {qx, qy, qz};
            for (int k = 0; k < 3; k++) {
                boolean fixed = index[group[c[k]]] < 0;
                for (int d = 0; d < 3; d++) {
                    r[d] -= w[k] * (delta[3 * c[k] + d] + (fixed ? pos[3 * c[k] + d] : 0));
                }
            }
            for (int k = 0; k < 3; k++) {
                int i = index[group[c[k]]];
                if (i < 0) {
                    continue;
                }
                for (int l = 0; l < 3; l++) {
                    int j = index[group[c[l]]];
                    if (j >= 0) {
                        values[i][slot(i, j)] += w[k] * w[l];
                    }
                }
                for (int d = 0; d < 3; d++) {
                    rhs[d][i] += w[k] * r[d];
                }
            }
        }

        /** A spring of the given weight between vertices u and v (half of it: edges come twice). */
        void spring(int u, int v, double weight, float[] pos) {
            int i = index[group[u]], j = index[group[v]];
            if (i != j) {
                halfSpring(i, j, v, weight / 2, pos);
                halfSpring(j, i, u, weight / 2, pos);
            }
        }

        /** Unknown i's side of a spring to unknown j (or, for j < 0, to vertex other's place). */
        private void halfSpring(int i, int j, int other, double h, float[] pos) {
            if (i < 0) {
                return;
            }
            values[i][slot(i, i)] += h;
            if (j >= 0) {
                values[i][slot(i, j)] -= h;
            } else {
                for (int d = 0; d < 3; d++) {
                    rhs[d][i] += h * pos[3 * other + d];
                }
            }
        }

        private int slot(int i, int j) {
            return Arrays.binarySearch(columns[i], j);
        }

        /** Solves for each coordinate, starting from x0. */
        double[][] solve(double[][] x0) {
            int n = rhs[0].length;
            double[] diagonal = new double[n];
            for (int i = 0; i < n; i++) {
                diagonal[i] = values[i][slot(i, i)];
                if (!(diagonal[i] > 0)) {
                    // a group no sample reaches and no spring holds: keep it where it is
                    diagonal[i] = 1;
                    values[i][slot(i, i)] = 1;
                    for (int d = 0; d < 3; d++) {
                        rhs[d][i] = x0[d][i];
                    }
                }
            }
            double[][] x = new double[3][];
            for (int d = 0; d < 3; d++) {
                x[d] = conjugateGradients(rhs[d], x0[d].clone(), diagonal);
            }
            return x;
        }

        private double[] conjugateGradients(double[] b, double[] x, double[] diagonal) {
            int n = b.length;
            double[] r = new double[n];
            double[] ax = multiply(x);
            double bNorm = 0;
            for (int i = 0; i < n; i++) {
                r[i] = b[i] - ax[i];
                bNorm += b[i] * b[i];
            }
            double[] z = new double[n];
            for (int i = 0; i < n; i++) {
                z[i] = r[i] / diagonal[i];
            }
            double[] p = z.clone();
            double rz = dot(r, z);
            for (int it = 0; it < 4 * n + 20 && dot(r, r) > 1e-24 * bNorm; it++) {
                double[] ap = multiply(p);
                double alpha = rz / dot(p, ap);
                for (int i = 0; i < n; i++) {
                    x[i] += alpha * p[i];
                    r[i] -= alpha * ap[i];
                    z[i] = r[i] / diagonal[i];
                }
                double next = dot(r, z);
                double beta = next / rz;
                rz = next;
                for (int i = 0; i < n; i++) {
                    p[i] = z[i] + beta * p[i];
                }
            }
            return x;
        }

        private double[] multiply(double[] x) {
            double[] out = new double[x.length];
            for (int i = 0; i < x.length; i++) {
                double s = 0;
                for (int k = 0; k < columns[i].length; k++) {
                    s += values[i][k] * x[columns[i][k]];
                }
                out[i] = s;
            }
            return out;
        }

        private static double dot(double[] a, double[] b) {
            double s = 0;
            for (int i = 0; i < a.length; i++) {
                s += a[i] * b[i];
            }
            return s;
        }
    }
}
