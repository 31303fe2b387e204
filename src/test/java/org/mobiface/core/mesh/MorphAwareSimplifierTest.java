package org.mobiface.core.mesh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.mesh.MorphAwareSimplifier.Options;
import org.mobiface.core.mesh.MorphAwareSimplifier.Result;

class MorphAwareSimplifierTest {
    /** The paper's levels (PAPER.md) and one above them. */
    static final int[] LEVELS = {922, 552, 304, 193, 137};

    static ProceduralFace face;
    static final Map<Integer, Result> results = new HashMap<>();

    @BeforeAll
    static void simplifyFace() {
        face = ProceduralFace.build();
        for (int level : LEVELS) {
            results.put(level, simplify(face.mesh, level, true));
        }
    }

    static Result simplify(MorphMesh m, int target, boolean aware) {
        return MorphAwareSimplifier.simplify(
                m, Options.builder().targetTriangles(target).morphAware(aware).build());
    }

    @Test
    void theFaceHasTheFeaturesTheTestsNeed() {
        Mesh base = face.mesh.base();
        assertEquals(9800, base.triangleCount());
        assertEquals(26, face.mesh.targets().size());
        assertEquals(3, base.parts().size());
    }

    @Test
    void reachesEachPaperLevelWithinOnePercent() {
        for (int level : LEVELS) {
            Result r = results.get(level);
            assertTrue(r.reachedTarget(), r.note());
            assertTrue(
                    Math.abs(r.triangleCount() - level) <= level * 0.01,
                    level + " -> " + r.triangleCount());
            assertEquals(26, r.mesh().targets().size());
            assertEquals(face.mesh.featurePoints().size(), r.mesh().featurePoints().size());
        }
    }

    @Test
    void noTriangleDegenerateOrTurnedOverInAnyPose() {
        for (int level : LEVELS) {
            ProceduralFace.assertNoTriangleTurnsOver(results.get(level).mesh(), "level " + level);
        }
    }

    @Test
    void featurePointsKeepTheirVertexAndPositionInEveryPose() {
        for (int level : LEVELS) {
            Result r = results.get(level);
            int[] map = r.vertexMap();
            for (FeaturePoint fp : face.mesh.featurePoints().values()) {
                FeaturePoint kept = r.mesh().featurePoints().get(fp.id());
                assertNotNull(kept, fp.id());
                assertEquals(map[fp.vertex()], kept.vertex());
                for (int t = -1; t < 26; t++) {
                    float[] before = ProceduralFace.pose(face.mesh, t);
                    float[] after = ProceduralFace.pose(r.mesh(), t);
                    for (int c = 0; c < 3; c++) {
                        assertEquals(before[fp.vertex() * 3 + c], after[kept.vertex() * 3 + c], 0f);
                    }
                }
            }
        }
    }

    @Test
    void keptVerticesKeepPositionUvAndDeltasExactly() {
        Result r = results.get(304);
        int[] map = r.vertexMap();
        float[] uv0 = face.mesh.base().texCoordsView();
        float[] uv1 = r.mesh().base().texCoordsView();
        for (int t = -1; t < 26; t++) {
            float[] before = ProceduralFace.pose(face.mesh, t);
            float[] after = ProceduralFace.pose(r.mesh(), t);
            for (int v = 0; v < map.length; v++) {
                if (map[v] < 0) {
                    continue;
                }
                for (int c = 0; c < 3; c++) {
                    assertEquals(before[v * 3 + c], after[map[v] * 3 + c], 0f);
                }
                assertEquals(uv0[2 * v], uv1[2 * map[v]], 0f);
            }
        }
    }

    @Test
    void slitMouthClosesExactlyAndOpensAtEveryLevel() {
        int closing = face.mesh.targetIndex("viseme3");
        int opening = face.mesh.targetIndex("viseme2");
        for (int level : LEVELS) {
            Result r = results.get(level);
            assertRowsMeet(r, face.upperLip, face.lowerLip, closing, "lips level " + level);
            float[] open = ProceduralFace.pose(r.mesh(), opening);
            FeaturePoint up = r.mesh().featurePoints().get("8.1");
            FeaturePoint down = r.mesh().featurePoints().get("8.2");
            double gap = open[up.vertex() * 3 + 1] - open[down.vertex() * 3 + 1];
            assertTrue(gap > 0.19, "mouth opens by " + gap);
        }
    }

    @Test
    void lipsThatMeetInTheNeutralStayPairedAndStillOpen() {
        ProceduralFace closed = ProceduralFace.build(0);
        int opening = closed.mesh.targetIndex("viseme1");
        for (int level : new int[] {552, 193}) {
            Result r = simplify(closed.mesh, level, true);
            assertTrue(r.reachedTarget(), r.note());
            assertRowsMeet(r, closed.upperLip, closed.lowerLip, -1, "neutral level " + level);
            float[] open = ProceduralFace.pose(r.mesh(), opening);
            FeaturePoint up = r.mesh().featurePoints().get("8.1");
            FeaturePoint down = r.mesh().featurePoints().get("8.2");
            assertTrue(open[up.vertex() * 3 + 1] - open[down.vertex() * 3 + 1] > 0.17);
        }
    }

    @Test
    // Its own limit: a hang fails this test within a minute instead of waiting for the fork's.
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void aPoseThatSqueezesAPatchToOnePointDoesNotHang() {
        int w = 20;
        float[] pos = new float[(w + 1) * (w + 1) * 3];
        List<Integer> t = new ArrayList<>();
        for (int j = 0; j <= w; j++) {
            for (int i = 0; i <= w; i++) {
                int v = j * (w + 1) + i;
                pos[3 * v] = i;
                pos[3 * v + 1] = j;
                pos[3 * v + 2] = (float) Math.sin(i * 0.3) * 2;
                if (i < w && j < w) {
                    add(t, v, v + 1, v + w + 2);
                    add(t, v, v + w + 2, v + w + 1);
                }
            }
        }
        List<Integer> moved = new ArrayList<>();
        List<Float> deltas = new ArrayList<>();
        for (int v = 0; v < pos.length / 3; v++) {
            if (pos[3 * v] >= 5
                    && pos[3 * v] <= 12
                    && pos[3 * v + 1] >= 5
                    && pos[3 * v + 1] <= 12) {
                moved.add(v);
                deltas.add(8 - pos[3 * v]);
                deltas.add(8 - pos[3 * v + 1]);
                deltas.add(1 - pos[3 * v + 2]);
            }
        }
        float[] d = new float[deltas.size()];
        for (int i = 0; i < d.length; i++) {
            d[i] = deltas.get(i);
        }
        List<MorphTarget> targets = new ArrayList<>();
        targets.add(
                new MorphTarget(
                        "squeeze",
                        moved.stream().mapToInt(Integer::intValue).toArray(),
                        d,
                        new float[d.length]));
        int[] tris = t.stream().mapToInt(Integer::intValue).toArray();
        MorphMesh m = new MorphMesh(mesh(pos, tris), targets, fps());
        Result r = simplify(m, 200, true);
        assertTrue(r.triangleCount() >= 198, r.note());
        assertTrue(r.lockedVertexCount() >= moved.size(), "the squeezed patch is locked");
    }

    @Test
    void eyelidsStillCloseAtEveryLevel() {
        int blink = face.mesh.targetIndex("blink");
        int left = face.mesh.targetIndex("blinkLeft");
        int right = face.mesh.targetIndex("blinkRight");
        for (int level : LEVELS) {
            Result r = results.get(level);
            for (int e = 0; e < 2; e++) {
                assertRowsMeet(r, face.upperLid[e], face.lowerLid[e], blink, "eye " + e);
                assertRowsMeet(
                        r, face.upperLid[e], face.lowerLid[e], e == 0 ? left : right, "eye " + e);
            }
            // blinkLeft leaves the right eye open
            float[] p = ProceduralFace.pose(r.mesh(), left);
            FeaturePoint up = r.mesh().featurePoints().get("3.10");
            FeaturePoint down = r.mesh().featurePoints().get("3.14");
            assertTrue(p[up.vertex() * 3 + 1] - p[down.vertex() * 3 + 1] > 0.02);
        }
    }

    /** In pose t the kept vertices of both rows are the same columns and coincide. */
    private static void assertRowsMeet(Result r, int[] upper, int[] lower, int t, String what) {
        int[] map = r.vertexMap();
        float[] p = ProceduralFace.pose(r.mesh(), t);
        int pairs = 0;
        for (int i = 0; i < upper.length; i++) {
            if (upper[i] < 0) {
                continue;
            }
            int u = map[upper[i]], l = map[lower[i]];
            assertEquals(u < 0, l < 0, what + ": column " + i + " kept on one row only");
            if (u >= 0) {
                pairs++;
                for (int c = 0; c < 3; c++) {
                    assertEquals(p[u * 3 + c], p[l * 3 + c], 1e-6, what + " column " + i);
                }
            }
        }
        assertTrue(pairs >= 1, what);
    }

    @Test
    void partBordersAndSeamsAreKept() {
        for (int level : LEVELS) {
            Result r = results.get(level);
            Mesh m = r.mesh().base();
            float[] p = m.positionsView();
            float[] uv = m.texCoordsView();
            int[] newToOld = new int[m.vertexCount()];
            int[] map = r.vertexMap();
            for (int v = 0; v < map.length; v++) {
                if (map[v] >= 0) {
                    newToOld[map[v]] = v;
                }
            }
            for (int pi = 0; pi < m.parts().size(); pi++) {
                MeshPart part = m.parts().get(pi);
                for (int k = 0; k < part.indexCount(); k += 3) {
                    double cx = 0, cy = 0;
                    double uMin = 9, uMax = -9;
                    for (int c = 0; c < 3; c++) {
                        int v = part.index(k + c);
                        assertEquals(pi, face.part[newToOld[v]], "vertex of another part");
                        cx += p[3 * v] / 3;
                        cy += p[3 * v + 1] / 3;
                        uMin = Math.min(uMin, uv[2 * v]);
                        uMax = Math.max(uMax, uv[2 * v]);
                    }
                    // the lips region is a rectangle with straight borders: it stays exact
                    boolean inLipsRect =
                            cx > ProceduralFace.gx(ProceduralFace.LIPS_CELLS[0])
                                    && cx < ProceduralFace.gx(ProceduralFace.LIPS_CELLS[2])
                                    && cy > ProceduralFace.gx(ProceduralFace.LIPS_CELLS[1])
                                    && cy < ProceduralFace.gx(ProceduralFace.LIPS_CELLS[3]);
                    assertEquals(pi == ProceduralFace.LIPS, inLipsRect, "level " + level);
                    assertTrue(uMax - uMin < 0.6, "a triangle spans the UV seam");
                }
            }
            assertNoCracks(m);
        }
    }

    /**
     * Every open edge of the reduced mesh is an edge of the input's open borders (mouth, eyes,
     * outline): part borders and seams are closed, with the same positions on both sides.
     */
    private static void assertNoCracks(Mesh m) {
        float[] p = m.positionsView();
        Map<String, Integer> edges = new HashMap<>();
        int[] tris = ProceduralFace.triangles(m);
        for (int k = 0; k < tris.length; k += 3) {
            for (int c = 0; c < 3; c++) {
                String a = key(p, tris[k + c]), b = key(p, tris[k + (c + 1) % 3]);
                String e = a.compareTo(b) < 0 ? a + "|" + b : b + "|" + a;
                edges.merge(e, 1, Integer::sum);
            }
        }
        double top = 1 - 1e-6;
        for (Map.Entry<String, Integer> e : edges.entrySet()) {
            assertTrue(e.getValue() <= 2, "non-manifold " + e.getKey());
            if (e.getValue() == 1) {
                String[] ends = e.getKey().split("\\|");
                double[] a = parse(ends[0]), b = parse(ends[1]);
                boolean outline =
                        (Math.abs(a[0]) > top && Math.abs(b[0]) > top && a[0] == b[0])
                                || (Math.abs(a[1]) > top && Math.abs(b[1]) > top && a[1] == b[1]);
                boolean slit = isSlit(a) && isSlit(b);
                assertTrue(outline || slit, "crack at " + e.getKey());
            }
        }
    }

    private static boolean isSlit(double[] v) {
        double y = v[1];
        double ym = ProceduralFace.gx(ProceduralFace.MOUTH_ROW);
        double ye = ProceduralFace.gx(ProceduralFace.EYE_ROW);
        return Math.abs(y - ym) <= ProceduralFace.MOUTH_GAP + 1e-6
                || Math.abs(y - ye) <= ProceduralFace.EYE_GAP + 1e-6;
    }

    private static String key(float[] p, int v) {
        return p[3 * v] + "," + p[3 * v + 1] + "," + p[3 * v + 2];
    }

    private static double[] parse(String s) {
        String[] f = s.split(",");
        return new double[] {Double.parseDouble(f[0]), Double.parseDouble(f[1])};
    }

    @Test
    void normalsAreUnitInEveryPose() {
        MorphMesh m = results.get(552).mesh();
        float[] n0 = m.base().normalsView();
        for (MorphTarget t : m.targets()) {
            float[] n = n0.clone();
            int[] v = t.verticesView();
            float[] d = t.normalDeltasView();
            for (int i = 0; i < v.length; i++) {
                for (int c = 0; c < 3; c++) {
                    n[v[i] * 3 + c] += d[i * 3 + c];
                }
            }
            for (int i = 0; i < n.length; i += 3) {
                double len = Math.sqrt(n[i] * n[i] + n[i + 1] * n[i + 1] + n[i + 2] * n[i + 2]);
                assertEquals(1, len, 1e-4, t.name());
                assertTrue(n[i + 2] > 0.2, "faces the viewer");
            }
        }
    }

    @Test
    void morphAwareHasLowerWorstPoseErrorThanTargetBlind() {
        for (int level : new int[] {922, 304}) {
            Result aware = results.get(level);
            Result blind = simplify(face.mesh, level, false);
            assertEquals(aware.triangleCount(), blind.triangleCount(), 2);
            double ea = worstPoseHausdorff(face.mesh, aware.mesh());
            double eb = worstPoseHausdorff(face.mesh, blind.mesh());
            System.out.printf(
                    "%d triangles: worst-pose Hausdorff morph-aware %.5f, target-blind %.5f,"
                            + " ratio blind/aware %.2f%n",
                    level, ea, eb, eb / ea);
            assertTrue(ea < eb, ea + " vs " + eb);
        }
    }

    static double worstPoseHausdorff(MorphMesh original, MorphMesh reduced) {
        int[] ta = ProceduralFace.triangles(original.base());
        int[] tb = ProceduralFace.triangles(reduced.base());
        double worst = 0;
        for (int t = -1; t < original.targets().size(); t++) {
            MeshDistance.Distance d =
                    MeshDistance.between(
                            ProceduralFace.pose(original, t),
                            ta,
                            ProceduralFace.pose(reduced, t),
                            tb,
                            20000,
                            7);
            worst = Math.max(worst, d.hausdorff());
        }
        return worst;
    }

    @Test
    void deterministic() {
        Result a = simplify(face.mesh, 193, true);
        Result b = results.get(193);
        assertArrayEquals(a.vertexMap(), b.vertexMap());
        assertArrayEquals(a.mesh().base().positionsView(), b.mesh().base().positionsView());
        assertArrayEquals(a.mesh().base().normalsView(), b.mesh().base().normalsView());
        for (int p = 0; p < 3; p++) {
            assertArrayEquals(
                    a.mesh().base().parts().get(p).indices(),
                    b.mesh().base().parts().get(p).indices());
        }
        for (int t = 0; t < 26; t++) {
            MorphTarget x = a.mesh().targets().get(t), y = b.mesh().targets().get(t);
            assertArrayEquals(x.verticesView(), y.verticesView());
            assertArrayEquals(x.positionDeltasView(), y.positionDeltasView());
            assertArrayEquals(x.normalDeltasView(), y.normalDeltasView());
        }
    }

    @Test
    void closedSphereWithSeamReducesToSeveralCounts() {
        MorphMesh sphere = ProceduralFace.sphere(64, 40);
        for (int level : new int[] {2000, 500, 120, 40}) {
            Result r = simplify(sphere, level, true);
            assertTrue(r.reachedTarget(), r.note());
            assertTrue(Math.abs(r.triangleCount() - level) <= level * 0.01, r.note());
            // closed and outward-facing in both poses: every triangle's normal points away
            int[] tris = ProceduralFace.triangles(r.mesh().base());
            for (int t = -1; t < 1; t++) {
                float[] p = ProceduralFace.pose(r.mesh(), t);
                for (int k = 0; k < tris.length; k += 3) {
                    int a = tris[k], b = tris[k + 1], c = tris[k + 2];
                    double[] n = VertexNormals.cross(p, a, b, c);
                    double cx = (p[3 * a] + p[3 * b] + p[3 * c]) / 3;
                    double cy = (p[3 * a + 1] + p[3 * b + 1] + p[3 * c + 1]) / 3;
                    double cz = (p[3 * a + 2] + p[3 * b + 2] + p[3 * c + 2]) / 3;
                    assertTrue(n[0] * cx + n[1] * cy + n[2] * cz > 0, "level " + level);
                }
            }
        }
    }

    @Test
    void unreachableTargetStopsAtTheSmallestReachableCountAndSaysSo() {
        MorphMesh sphere = ProceduralFace.sphere(16, 10);
        Result r = simplify(sphere, 1, true);
        assertFalse(r.reachedTarget());
        assertTrue(r.triangleCount() >= 4 && r.triangleCount() < 40, r.note());
        assertTrue(r.note().startsWith("best effort"), r.note());

        // every vertex locked: nothing can go
        int n = sphere.base().vertexCount();
        int[] all = new int[n];
        for (int i = 0; i < n; i++) {
            all[i] = i;
        }
        Result locked =
                MorphAwareSimplifier.simplify(
                        sphere, Options.builder().targetTriangles(50).lockedVertices(all).build());
        assertFalse(locked.reachedTarget());
        assertEquals(sphere.base().triangleCount(), locked.triangleCount());
    }

    @Test
    void lockedVerticesSurvive() {
        int[] locks = {100, 2000, 4000};
        Result r =
                MorphAwareSimplifier.simplify(
                        face.mesh,
                        Options.builder().targetTriangles(300).lockedVertices(locks).build());
        for (int v : locks) {
            assertTrue(r.vertexMap()[v] >= 0);
        }
    }

    @Test
    void targetAboveTheCountReturnsTheInput() {
        Result r = simplify(face.mesh, 20000, true);
        assertEquals(face.mesh, r.mesh());
        assertTrue(r.reachedTarget());
    }

    @Test
    void nonPositiveTargetIsRefusedWithOneLine() {
        for (int bad : new int[] {0, -5}) {
            InvalidInputException e =
                    assertThrows(InvalidInputException.class, () -> simplify(face.mesh, bad, true));
            assertEquals("targetTriangles", e.field());
            assertFalse(e.getMessage().contains("\n"));
        }
        assertThrows(
                InvalidInputException.class,
                () -> MorphAwareSimplifier.simplify(face.mesh, Options.builder().build()));
    }

    @Test
    void degenerateTriangleIsRefused() {
        float[] pos = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0};
        int[] tris = {0, 1, 2, 0, 1, 3}; // the second has three collinear corners
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () -> simplify(new MorphMesh(mesh(pos, tris), none(), fps()), 1, true));
        assertTrue(e.getMessage().contains("degenerate"), e.getMessage());
        assertTrue(e.getMessage().contains("triangle 1"), e.getMessage());
        int[] repeated = {0, 1, 2, 0, 0, 3};
        assertThrows(
                InvalidInputException.class,
                () -> simplify(new MorphMesh(mesh(pos, repeated), none(), fps()), 1, true));
    }

    @Test
    void degenerateTrianglesCanBeDroppedOnRequest() {
        MorphMesh sphere = ProceduralFace.sphere(16, 10);
        Mesh b = sphere.base();
        int[] tris = b.parts().get(0).indices();
        int[] withPole = java.util.Arrays.copyOf(tris, tris.length + 6);
        // two zero-area triangles (repeated indices, as pole quads of a UV sphere give)
        withPole[tris.length] = 0;
        withPole[tris.length + 1] = 0;
        withPole[tris.length + 2] = 1;
        withPole[tris.length + 3] = 2;
        withPole[tris.length + 4] = 3;
        withPole[tris.length + 5] = 3;
        List<MeshPart> parts = new ArrayList<>();
        parts.add(new MeshPart("ball", "m", withPole));
        Mesh m =
                new Mesh(
                        b.positions(),
                        b.normals(),
                        b.texCoords(),
                        parts,
                        new ArrayList<>(b.materials().values()),
                        new ArrayList<>());
        MorphMesh bad = new MorphMesh(m, sphere.targets(), fps());
        assertThrows(InvalidInputException.class, () -> simplify(bad, 100, true));
        Result r =
                MorphAwareSimplifier.simplify(
                        bad,
                        Options.builder()
                                .targetTriangles(100)
                                .dropDegenerateTriangles(true)
                                .build());
        assertTrue(r.reachedTarget(), r.note());
        assertTrue(r.note().contains("2 degenerate input triangles dropped"), r.note());
    }

    @Test
    void nonFiniteInputIsRefused() {
        float[] pos = {0, 0, 0, 1, 0, 0, 0, Float.NaN, 0};
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () ->
                                simplify(
                                        new MorphMesh(
                                                mesh(pos, new int[] {0, 1, 2}), none(), fps()),
                                        1,
                                        true));
        assertTrue(e.getMessage().contains("non-finite"));
    }

    @Test
    void outOfRangeIndicesAndDisagreeingTargetsAreStoppedByTheModelTypes() {
        float[] pos = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        assertThrows(IllegalArgumentException.class, () -> mesh(pos, new int[] {0, 1, 7}));
        assertThrows(
                IllegalArgumentException.class,
                () -> new MorphTarget("t", new int[] {0, 1}, new float[3], new float[6]));
        List<MorphTarget> far = new ArrayList<>();
        far.add(new MorphTarget("t", new int[] {9}, new float[3], new float[3]));
        assertThrows(
                IllegalArgumentException.class,
                () -> new MorphMesh(mesh(pos, new int[] {0, 1, 2}), far, fps()));
        // and the simplifier refuses a lock outside the mesh
        assertThrows(
                InvalidInputException.class,
                () ->
                        MorphAwareSimplifier.simplify(
                                face.mesh,
                                Options.builder()
                                        .targetTriangles(100)
                                        .lockedVertices(new int[] {1 << 20})
                                        .build()));
    }

    @Test
    void nonManifoldEdgeIsLockedAsBestEffort() {
        // a grid with a fin: three triangles share the interior edge (5,3)-(6,3)
        int w = 12;
        List<Float> p = new ArrayList<>();
        for (int j = 0; j <= w; j++) {
            for (int i = 0; i <= w; i++) {
                p.add((float) i);
                p.add((float) j);
                p.add(0f);
            }
        }
        int fin = p.size() / 3;
        p.add(5.5f);
        p.add(3f);
        p.add(3f);
        List<Integer> t = new ArrayList<>();
        for (int j = 0; j < w; j++) {
            for (int i = 0; i < w; i++) {
                int a = j * (w + 1) + i, b = a + 1, c = a + w + 2, d = a + w + 1;
                add(t, a, b, c);
                add(t, a, c, d);
            }
        }
        add(t, 44, 45, fin); // third triangle on edge 44-45
        float[] pos = new float[p.size()];
        for (int i = 0; i < pos.length; i++) {
            pos[i] = p.get(i);
        }
        int[] tris = t.stream().mapToInt(Integer::intValue).toArray();
        MorphMesh m = new MorphMesh(mesh(pos, tris), none(), fps());
        Result r = simplify(m, 60, true);
        assertEquals(1, r.nonManifoldEdgeCount());
        assertTrue(r.vertexMap()[44] >= 0 && r.vertexMap()[45] >= 0);
        assertTrue(r.reachedTarget(), r.note());
    }

    private static void add(List<Integer> t, int a, int b, int c) {
        t.add(a);
        t.add(b);
        t.add(c);
    }

    static Mesh mesh(float[] pos, int[] tris) {
        List<MeshPart> parts = new ArrayList<>();
        parts.add(new MeshPart("p", "m", tris));
        List<Material> mats = new ArrayList<>();
        mats.add(new Material("m", new float[] {1, 1, 1, 1}, new float[] {0, 0, 0}, 8, null));
        float[] n = new float[pos.length];
        return new Mesh(pos, n, new float[pos.length / 3 * 2], parts, mats, new ArrayList<>());
    }

    static List<MorphTarget> none() {
        return new ArrayList<>();
    }

    static List<FeaturePoint> fps() {
        return new ArrayList<>();
    }
}
