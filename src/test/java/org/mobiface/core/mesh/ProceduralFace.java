package org.mobiface.core.mesh;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.TreeMap;

/**
 * Test models with the features the default head has: a "face-like" height-field grid (x, y in [-1,
 * 1], facing +z) with a slit mouth line and two slit eyes as open borders, lips and eyelids as
 * separate parts with their own (duplicated) vertices at the part border, a UV seam, 26 sparse
 * targets named as DESIGN.md (viseme1..16, six emotions, blink, blinkLeft, blinkRight) and MPEG-4
 * feature points. Also a closed UV sphere with a seam. Built from grid indices, so the tests can
 * name rows exactly.
 */
final class ProceduralFace {
    /** Cells per side of the grid: 70 gives 9,800 triangles. */
    static final int N = 70;

    static final double H = 2.0 / N;
    static final int MOUTH_ROW = 24;
    static final int MOUTH_LEFT = 21; // corner columns (shared by both lip rows)
    static final int MOUTH_RIGHT = 49;
    static final int EYE_ROW = 50;
    static final int[] EYE_LEFT = {12, 44}; // corner columns of the left and right eye
    static final int[] EYE_RIGHT = {26, 58};
    // UV seam: the atlas wraps for the cells right of SEAM_COLUMN and above SEAM_FROM (an L)
    static final int SEAM_COLUMN = 62;
    static final int SEAM_FROM = 40;
    static final int[] LIPS_CELLS = {17, 18, 53, 31}; // ci0, cj0, ci1, cj1 (exclusive)
    static final double MOUTH_GAP = 0.006; // neutral half-opening of the mouth at its middle
    static final double EYE_GAP = 0.015;

    static final int SKIN = 0;
    static final int LIPS = 1;
    static final int EYELIDS = 2;

    final MorphMesh mesh;

    /** Vertex indices of the upper and lower lip rows, by column (-1 outside the slit). */
    final int[] upperLip = new int[N + 1];

    final int[] lowerLip = new int[N + 1];
    final int[][] upperLid = new int[2][N + 1];
    final int[][] lowerLid = new int[2][N + 1];

    /** For each vertex: grid column, row, part. */
    final int[] column;

    final int[] row;
    final int[] part;
    final boolean[] seamRight;

    private ProceduralFace(MorphMesh mesh, int[] column, int[] row, int[] part, boolean[] right) {
        this.mesh = mesh;
        this.column = column;
        this.row = row;
        this.part = part;
        this.seamRight = right;
    }

    static double lipShape(double x) {
        double xm = gx((MOUTH_LEFT + MOUTH_RIGHT) / 2);
        double hw = (MOUTH_RIGHT - MOUTH_LEFT) / 2 * H;
        double s = 1 - sq((x - xm) / hw);
        return Math.max(0, s);
    }

    static double eyeShape(int eye, double x) {
        double xm = gx((EYE_LEFT[eye] + EYE_RIGHT[eye]) / 2);
        double hw = (EYE_RIGHT[eye] - EYE_LEFT[eye]) / 2 * H;
        return Math.max(0, 1 - sq((x - xm) / hw));
    }

    static double gx(int i) {
        return -1 + i * H;
    }

    static double sq(double v) {
        return v * v;
    }

    static boolean inLips(int ci, int cj) {
        return ci >= LIPS_CELLS[0]
                && ci < LIPS_CELLS[2]
                && cj >= LIPS_CELLS[1]
                && cj < LIPS_CELLS[3];
    }

    static int eyeOfCell(int ci, int cj) {
        for (int e = 0; e < 2; e++) {
            if (ci >= EYE_LEFT[e] && ci < EYE_RIGHT[e] && cj >= EYE_ROW && cj < EYE_ROW + 3) {
                return e;
            }
        }
        return -1;
    }

    /** This face simplified to each count with the default options, by count. */
    java.util.Map<Integer, MorphAwareSimplifier.Result> levels(int... counts) {
        java.util.Map<Integer, MorphAwareSimplifier.Result> out = new java.util.TreeMap<>();
        for (int n : counts) {
            out.put(
                    n,
                    MorphAwareSimplifier.simplify(
                            mesh,
                            MorphAwareSimplifier.Options.builder().targetTriangles(n).build()));
        }
        return out;
    }

    /** The default test face: about 10k triangles, three parts, 26 targets. */
    static ProceduralFace build() {
        return build(MOUTH_GAP);
    }

    /** The face with the given neutral half-opening of the mouth (0: lips meet in the neutral). */
    static ProceduralFace build(double mouthGap) {
        TreeMap<Long, Integer> index = new TreeMap<>();
        List<long[]> keys = new ArrayList<>(); // i, j, part, slitSide(0/1 upper/2 lower), right
        List<int[]> parts = new ArrayList<>();
        for (int k = 0; k < 3; k++) {
            parts.add(new int[0]);
        }
        int[][] partIdx = new int[3][N * N * 6];
        int[] partLen = new int[3];
        for (int cj = 0; cj < N; cj++) {
            for (int ci = 0; ci < N; ci++) {
                int p = inLips(ci, cj) ? LIPS : eyeOfCell(ci, cj) >= 0 ? EYELIDS : SKIN;
                int[] corner = new int[4];
                int[][] offs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
                for (int c = 0; c < 4; c++) {
                    int i = ci + offs[c][0], j = cj + offs[c][1];
                    int slit = 0;
                    if (j == MOUTH_ROW && i > MOUTH_LEFT && i < MOUTH_RIGHT) {
                        slit = cj == MOUTH_ROW ? 1 : 2;
                    }
                    for (int e = 0; e < 2; e++) {
                        if (j == EYE_ROW && i > EYE_LEFT[e] && i < EYE_RIGHT[e]) {
                            slit = cj == EYE_ROW ? 1 : 2;
                        }
                    }
                    boolean wrapped = ci >= SEAM_COLUMN && cj >= SEAM_FROM;
                    int right = wrapped && (i == SEAM_COLUMN || j == SEAM_FROM) ? 1 : 0;
                    long key = ((((long) i * (N + 1) + j) * 3 + p) * 3 + slit) * 2 + right;
                    Integer v = index.get(key);
                    if (v == null) {
                        v = keys.size();
                        index.put(key, v);
                        keys.add(new long[] {i, j, p, slit, right});
                    }
                    corner[c] = v;
                }
                int[] tris = {corner[0], corner[1], corner[2], corner[0], corner[2], corner[3]};
                for (int t : tris) {
                    partIdx[p][partLen[p]++] = t;
                }
            }
        }
        int n = keys.size();
        float[] pos = new float[n * 3];
        float[] uv = new float[n * 2];
        int[] col = new int[n], rw = new int[n], pt = new int[n];
        boolean[] right = new boolean[n];
        for (int v = 0; v < n; v++) {
            long[] k = keys.get(v);
            int i = (int) k[0], j = (int) k[1];
            double x = gx(i), y = gx(j);
            double z = dome(x, y);
            if (k[3] != 0) {
                double sign = k[3] == 1 ? 1 : -1;
                if (j == MOUTH_ROW) {
                    y += sign * mouthGap * lipShape(x);
                } else {
                    int e = i < N / 2 ? 0 : 1;
                    y += sign * EYE_GAP * eyeShape(e, x);
                }
            }
            pos[3 * v] = (float) x;
            pos[3 * v + 1] = (float) y;
            pos[3 * v + 2] = (float) z;
            double u = (x + 1) / 2;
            if ((j > SEAM_FROM && i > SEAM_COLUMN) || k[4] == 1) {
                u += 1.0; // the atlas wraps here: a UV seam
            }
            uv[2 * v] = (float) u;
            uv[2 * v + 1] = (float) ((y + 1) / 2);
            col[v] = i;
            rw[v] = j;
            pt[v] = (int) k[2];
            right[v] = k[4] == 1;
        }
        List<MeshPart> meshParts = new ArrayList<>();
        String[] names = {"skin", "lips", "eyelids"};
        List<Material> materials = new ArrayList<>();
        for (int p = 0; p < 3; p++) {
            meshParts.add(new MeshPart(names[p], names[p], Arrays.copyOf(partIdx[p], partLen[p])));
            materials.add(
                    new Material(
                            names[p], new float[] {1, 1, 1, 1}, new float[] {0, 0, 0}, 8, null));
        }
        float[] normals = new float[n * 3];
        for (int v = 0; v < n; v++) {
            normals[3 * v + 2] = 1; // replaced by the simplifier's recomputation anyway
        }
        Mesh base = new Mesh(pos, normals, uv, meshParts, materials, new ArrayList<>());

        List<MorphTarget> targets = new ArrayList<>();
        // viseme k: mouth opening (negative closes), lip protrusion
        double[] open = {
            0.9, 1.0, -1, 0.5, 0.35, 0.6, 0.45, 0.15, 0.3, 0.25, 0.3, 0.55, 0.4, 0.35, 0.4, 0.2
        };
        double[] protrude = {0, 0, 0, 0.6, 0.1, 0.5, 0, 0, 0, 0.1, 0, 0.8, 1.0, 0.3, 0, 0.9};
        for (int k = 0; k < 16; k++) {
            final double a = open[k], pr = protrude[k];
            targets.add(
                    target(
                            "viseme" + (k + 1),
                            keys,
                            pos,
                            (x, y, info, d) -> mouth(x, y, info, a, pr, mouthGap, d)));
        }
        targets.add(
                target(
                        "anger",
                        keys,
                        pos,
                        (x, y, info, d) -> bump(x, y, 0.6, -0.05, 0.1, 0.35, d)));
        targets.add(
                target("disgust", keys, pos, (x, y, info, d) -> bump(x, y, 0, 0.1, 0.08, 0.2, d)));
        targets.add(
                target(
                        "joy",
                        keys,
                        pos,
                        (x, y, info, d) -> {
                            double ym = gx(MOUTH_ROW);
                            for (double cx : new double[] {gx(MOUTH_LEFT), gx(MOUTH_RIGHT)}) {
                                d[1] += 0.05 * Math.exp(-(sq(x - cx) + sq(y - ym)) / 0.02);
                            }
                        }));
        targets.add(
                target(
                        "fear",
                        keys,
                        pos,
                        (x, y, info, d) -> {
                            mouth(x, y, info, 0.3, 0, mouthGap, d);
                            d[0] +=
                                    0.04
                                            * x
                                            * Math.exp(-sq(y - gx(MOUTH_ROW)) / 0.03)
                                            * (1 - x * x);
                        }));
        targets.add(
                target(
                        "surprise",
                        keys,
                        pos,
                        (x, y, info, d) -> {
                            mouth(x, y, info, 0.8, 0.2, mouthGap, d);
                            d[1] += 0.06 * Math.exp(-sq(y - 0.75) / 0.01);
                        }));
        targets.add(
                target(
                        "sadness",
                        keys,
                        pos,
                        (x, y, info, d) -> {
                            double ym = gx(MOUTH_ROW);
                            for (double cx : new double[] {gx(MOUTH_LEFT), gx(MOUTH_RIGHT)}) {
                                d[1] -= 0.04 * Math.exp(-(sq(x - cx) + sq(y - ym)) / 0.02);
                            }
                        }));
        targets.add(
                target(
                        "jawOpen",
                        keys,
                        pos,
                        (x, y, info, d) -> {
                            // the lower face drops and swings back, strongly
                            double ym = gx(MOUTH_ROW);
                            boolean below = y < ym || (y == ym && info[3] == 2);
                            if (below && Math.abs(x) < 0.8) {
                                double w = sq(1 - sq(x / 0.8)) * Math.min(1, (ym - y) / 0.1 + 0.5);
                                d[1] -= 0.12 * w * lipShape(x * 0.5);
                                d[2] -= 0.08 * w * (ym - y);
                            }
                        }));
        targets.add(
                target(
                        "blink",
                        keys,
                        pos,
                        (x, y, info, d) -> {
                            blink(x, y, info, 0, d);
                            blink(x, y, info, 1, d);
                        }));
        targets.add(target("blinkLeft", keys, pos, (x, y, info, d) -> blink(x, y, info, 0, d)));
        targets.add(target("blinkRight", keys, pos, (x, y, info, d) -> blink(x, y, info, 1, d)));

        List<FeaturePoint> fps = new ArrayList<>();
        int mid = (MOUTH_LEFT + MOUTH_RIGHT) / 2;
        fps.add(new FeaturePoint("8.1", find(keys, mid, MOUTH_ROW, LIPS, 1)));
        fps.add(new FeaturePoint("8.2", find(keys, mid, MOUTH_ROW, LIPS, 2)));
        fps.add(new FeaturePoint("8.3", find(keys, MOUTH_LEFT, MOUTH_ROW, LIPS, 0)));
        fps.add(new FeaturePoint("8.4", find(keys, MOUTH_RIGHT, MOUTH_ROW, LIPS, 0)));
        fps.add(new FeaturePoint("9.3", find(keys, mid, 38, SKIN, 0)));
        fps.add(new FeaturePoint("2.1", find(keys, mid, 8, SKIN, 0)));
        String[][] lidIds = {{"3.9", "3.13"}, {"3.10", "3.14"}};
        for (int e = 0; e < 2; e++) {
            int m = (EYE_LEFT[e] + EYE_RIGHT[e]) / 2;
            fps.add(new FeaturePoint(lidIds[e][0], find(keys, m, EYE_ROW, EYELIDS, 1)));
            fps.add(new FeaturePoint(lidIds[e][1], find(keys, m, EYE_ROW, SKIN, 2)));
        }
        ProceduralFace face =
                new ProceduralFace(new MorphMesh(base, targets, fps), col, rw, pt, right);
        Arrays.fill(face.upperLip, -1);
        Arrays.fill(face.lowerLip, -1);
        for (int e = 0; e < 2; e++) {
            Arrays.fill(face.upperLid[e], -1);
            Arrays.fill(face.lowerLid[e], -1);
        }
        for (int v = 0; v < n; v++) {
            long[] k = keys.get(v);
            int i = (int) k[0], j = (int) k[1];
            if (k[3] == 0) {
                continue;
            }
            if (j == MOUTH_ROW) {
                (k[3] == 1 ? face.upperLip : face.lowerLip)[i] = v;
            } else {
                int e = i < N / 2 ? 0 : 1;
                (k[3] == 1 ? face.upperLid[e] : face.lowerLid[e])[i] = v;
            }
        }
        return face;
    }

    private static int find(List<long[]> keys, int i, int j, int part, int slit) {
        for (int v = 0; v < keys.size(); v++) {
            long[] k = keys.get(v);
            if (k[0] == i && k[1] == j && k[2] == part && k[3] == slit) {
                return v;
            }
        }
        throw new IllegalStateException("no vertex " + i + "," + j);
    }

    static double dome(double x, double y) {
        return 0.3 * (1 - 0.5 * x * x - 0.3 * y * y)
                + 0.05 * Math.exp(-(sq(x) + sq(y - 0.05)) / 0.02);
    }

    interface DeltaField {
        /** Adds the delta at grid point (x, y) of the vertex described by info into d. */
        void add(double x, double y, long[] info, double[] d);
    }

    private static MorphTarget target(String name, List<long[]> keys, float[] pos, DeltaField f) {
        int n = keys.size();
        int[] verts = new int[n];
        float[] pd = new float[n * 3];
        int m = 0;
        double[] d = new double[3];
        for (int v = 0; v < n; v++) {
            long[] k = keys.get(v);
            Arrays.fill(d, 0);
            f.add(gx((int) k[0]), gx((int) k[1]), k, d);
            if (Math.abs(d[0]) > 1e-6 || Math.abs(d[1]) > 1e-6 || Math.abs(d[2]) > 1e-6) {
                verts[m] = v;
                for (int c = 0; c < 3; c++) {
                    pd[m * 3 + c] = (float) d[c];
                }
                m++;
            }
        }
        return new MorphTarget(
                name, Arrays.copyOf(verts, m), Arrays.copyOf(pd, m * 3), new float[m * 3]);
    }

    /**
     * Mouth opening by a (1 = wide open, -1 = exactly closed) with a falloff above and below; the
     * slit rows move by a * MOUTH_GAP * shape when closing so they meet on the mouth line.
     */
    static void mouth(
            double x, double y, long[] info, double a, double protrusion, double gap, double[] d) {
        double ym = gx(MOUTH_ROW);
        double s = lipShape(x);
        if (s == 0) {
            return;
        }
        double amp = a < 0 ? -a * gap : a * 0.1;
        double dirSign = a < 0 ? -1 : 1;
        double side;
        double dist;
        if (info[3] != 0 && info[1] == MOUTH_ROW) {
            side = info[3] == 1 ? 1 : -1;
            dist = 0;
        } else {
            side = Math.signum(y - ym);
            dist = Math.abs(y - ym);
        }
        double f = sq(Math.max(0, 1 - dist / 0.35));
        d[1] += dirSign * side * amp * s * f;
        d[2] += protrusion * 0.04 * s * sq(Math.max(0, 1 - dist / 0.2));
    }

    /** Upper lid moves down onto the lower lid row (exactly), with a falloff above. */
    static void blink(double x, double y, long[] info, int eye, double[] d) {
        if (x < gx(EYE_LEFT[eye]) || x > gx(EYE_RIGHT[eye])) {
            return;
        }
        double ye = gx(EYE_ROW);
        if (y < ye || (y == ye && info[3] != 1)) {
            return;
        }
        double s = eyeShape(eye, x);
        double f = sq(Math.max(0, 1 - (y - ye) / 0.12));
        d[1] -= 2 * EYE_GAP * s * f;
    }

    static void bump(double x, double y, double cx, double cy, double sigma, double h, double[] d) {
        d[2] += h * Math.exp(-(sq(x - cx) + sq(y - cy)) / (2 * sigma * sigma));
    }

    /** Pose positions (neutral = -1) of a morph mesh, as a blender computes them in float. */
    static float[] pose(MorphMesh m, int target) {
        float[] p = m.base().positions();
        if (target < 0) {
            return p;
        }
        MorphTarget t = m.targets().get(target);
        int[] v = t.verticesView();
        float[] d = t.positionDeltasView();
        for (int i = 0; i < v.length; i++) {
            for (int c = 0; c < 3; c++) {
                p[v[i] * 3 + c] += d[i * 3 + c];
            }
        }
        return p;
    }

    /** All triangles of all parts. */
    static int[] triangles(Mesh m) {
        int n = 0;
        for (MeshPart p : m.parts()) {
            n += p.indexCount();
        }
        int[] out = new int[n];
        int k = 0;
        for (MeshPart p : m.parts()) {
            for (int i = 0; i < p.indexCount(); i++) {
                out[k++] = p.index(i);
            }
        }
        return out;
    }

    /**
     * A closed unit {@link UvSphere} (poles on +Z and -Z, one vertex each) with a UV seam along one
     * meridian, and one target that pushes a cap outward strongly.
     */
    static MorphMesh sphere(int segments, int rings) {
        UvSphere.Grid g =
                UvSphere.of(rings, segments)
                        .firstPole(UvSphere.Axis.PLUS_Z)
                        .poles(UvSphere.Poles.SHARED)
                        .build();
        int n = g.vertexCount();
        float[] pos = g.positions;
        int[] tris = g.triangles;
        Material mat = new Material("m", new float[] {1, 1, 1, 1}, new float[] {0, 0, 0}, 8, null);
        List<MeshPart> parts = new ArrayList<>();
        parts.add(new MeshPart("ball", "m", tris));
        List<Material> mats = new ArrayList<>();
        mats.add(mat);
        Mesh base = new Mesh(pos, g.normals, g.texCoords, parts, mats, new ArrayList<>());
        int[] tv = new int[n];
        float[] pd = new float[n * 3];
        int m = 0;
        for (int i = 0; i < n; i++) {
            double x = pos[3 * i], y = pos[3 * i + 1], z = pos[3 * i + 2];
            double w = Math.exp(-(sq(x - 1) + sq(y) + sq(z)) / 0.1);
            if (w > 1e-6) {
                tv[m] = i;
                pd[3 * m] = (float) (0.6 * w * x);
                pd[3 * m + 1] = (float) (0.6 * w * y);
                pd[3 * m + 2] = (float) (0.6 * w * z);
                m++;
            }
        }
        List<MorphTarget> targets = new ArrayList<>();
        targets.add(
                new MorphTarget(
                        "bulge", Arrays.copyOf(tv, m), Arrays.copyOf(pd, 3 * m), new float[3 * m]));
        return new MorphMesh(base, targets, new ArrayList<>());
    }

    /**
     * The face is a height field seen from +z: every triangle of a level must stay
     * counter-clockwise with a non-degenerate area in every pose (neutral and each target at weight
     * 1).
     */
    static void assertNoTriangleTurnsOver(MorphMesh m, String what) {
        int[] tris = triangles(m.base());
        for (int t = -1; t < m.targets().size(); t++) {
            float[] p = pose(m, t);
            for (int k = 0; k < tris.length; k += 3) {
                int a = tris[k], b = tris[k + 1], c = tris[k + 2];
                double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1];
                double vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1];
                double projected = (ux * vy - uy * vx) / 2;
                org.junit.jupiter.api.Assertions.assertTrue(
                        projected > 1e-6,
                        what + " pose " + t + " triangle " + k / 3 + " area " + projected);
            }
        }
    }
}
