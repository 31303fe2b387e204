package org.mobiface.core.head;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphAwareSimplifier;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.PoseDistances;
import org.mobiface.core.mesh.VertexNormals;
import org.mobiface.core.mpeg4.Fapu;
import org.mobiface.core.mpeg4.MouthMetrics;

/**
 * The quality bar of the default head's levels of detail (the simplification issue), for each way
 * of making them ({@link HeadLevelsTest}: as shipped, diagonals swapped; {@link
 * HeadLevelsCollapseTest}: the collapses alone; {@link HeadLevelsFitTest}: fitted; {@link
 * HeadLevelsFitSwapTest}: fitted, then swapped): every level keeps the closures and contacts
 * animation needs, and no triangle degenerates or turns over in any pose. The levels are made once
 * per class.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
abstract class LevelChecks {
    MorphMesh master;
    final List<MorphAwareSimplifier.Result> levels = new ArrayList<>();

    /** The meshes checked: the results with the eyes tucked in (same vertex numbering). */
    final List<MorphMesh> meshes = new ArrayList<>();

    /** The level of {@code master} at {@code n} triangles that the checks judge. */
    abstract MorphAwareSimplifier.Result make(MorphMesh master, int n, boolean morphAware);

    /** Worst-pose Hausdorff of a mesh against the master (% of the diagonal, 4,000 samples). */
    double worstPose(MorphMesh m) {
        return worstPose(m, 4000);
    }

    double worstPose(MorphMesh m, int samples) {
        return worstPose(m, samples, 3);
    }

    /** {@link #reported} of the meshes measured so far (meshes do not change). */
    private final Map<MorphMesh, Double> reportedOf = new java.util.IdentityHashMap<>();

    /**
     * Per paper level, {@link #reported} of the collapses alone: the same in every subclass (the
     * default head is generated the same way each time), so measured once per test JVM.
     */
    private static double[] collapsedReported;

    /**
     * Worst-pose Hausdorff as {@code simplify --report} measures it (20,000 samples, seed 1);
     * measured once per mesh.
     */
    double reported(MorphMesh m) {
        return reportedOf.computeIfAbsent(m, x -> worstPose(x, 20000, 1));
    }

    double worstPose(MorphMesh m, int samples, long seed) {
        return PoseDistances.worstHausdorff(PoseDistances.measure(master, m, samples, seed));
    }

    /**
     * Per level, the worst pose of the collapses alone ({@link HeadLevels#simplify}, what {@code
     * simplify} makes by default) and of this class's level, as the report measures them ({@link
     * #reported}); both are printed.
     */
    double[][] reportedAgainstCollapsed() {
        double[] collapsed = collapsedReported();
        double[][] out = new double[HeadLevels.PAPER_LEVELS.length][];
        for (int i = 0; i < out.length; i++) {
            int n = HeadLevels.PAPER_LEVELS[i];
            out[i] = new double[] {collapsed[i], reported(meshes.get(i))};
            System.out.printf(
                    java.util.Locale.ROOT,
                    "%s: %d triangles, worst-pose Hausdorff %.3f %% collapsed, %.3f %% here%n",
                    getClass().getSimpleName(),
                    n,
                    out[i][0],
                    out[i][1]);
        }
        return out;
    }

    private double[] collapsedReported() {
        synchronized (LevelChecks.class) {
            if (collapsedReported == null) {
                double[] c = new double[HeadLevels.PAPER_LEVELS.length];
                for (int i = 0; i < c.length; i++) {
                    c[i] =
                            reported(
                                    HeadLevels.tuckEyes(
                                            HeadLevels.simplify(
                                                            master,
                                                            HeadLevels.PAPER_LEVELS[i],
                                                            true)
                                                    .mesh()));
                }
                collapsedReported = c;
            }
            return collapsedReported;
        }
    }

    /**
     * At every level, this class's level is closer to the master than the collapses alone ({@code
     * strictly}) or no farther, as the report measures ({@link #reportedAgainstCollapsed}, whose
     * figures it returns).
     */
    double[][] assertCloserThanCollapsed(boolean strictly) {
        double[][] d = reportedAgainstCollapsed();
        for (int i = 0; i < d.length; i++) {
            assertTrue(
                    strictly ? d[i][1] < d[i][0] : d[i][1] <= d[i][0],
                    HeadLevels.PAPER_LEVELS[i] + ": " + d[i][0] + " % collapsed, " + d[i][1]);
        }
        return d;
    }

    /**
     * At every level, the morph-aware level's worst pose (by {@code measure}) is below that of the
     * target-blind level made the same way; every level's figures are printed.
     */
    void assertMorphAwareAhead(java.util.function.ToDoubleFunction<MorphMesh> measure) {
        for (int i = 0; i < HeadLevels.PAPER_LEVELS.length; i++) {
            int n = HeadLevels.PAPER_LEVELS[i];
            double a = measure.applyAsDouble(meshes.get(i));
            double b = measure.applyAsDouble(HeadLevels.tuckEyes(make(master, n, false).mesh()));
            System.out.printf(
                    java.util.Locale.ROOT,
                    "%s: %d triangles, worst-pose Hausdorff morph-aware %.3f %%, target-blind %.3f"
                            + " %% of the diagonal, blind/aware %.2f%n",
                    getClass().getSimpleName(),
                    n,
                    a,
                    b,
                    b / a);
            assertTrue(a < b, n + ": morph-aware " + a + " % vs target-blind " + b + " %");
        }
    }

    @BeforeAll
    void simplifyOnce() {
        master = DefaultHead.generate();
        for (int n : HeadLevels.PAPER_LEVELS) {
            MorphAwareSimplifier.Result r = make(master, n, true);
            levels.add(r);
            meshes.add(HeadLevels.tuckEyes(r.mesh()));
        }
    }

    @Test
    void everyLevelHitsItsCount() {
        for (int i = 0; i < levels.size(); i++) {
            int n = HeadLevels.PAPER_LEVELS[i];
            MorphAwareSimplifier.Result r = levels.get(i);
            assertTrue(r.reachedTarget(), n + ": " + r.note());
            assertTrue(Math.abs(r.triangleCount() - n) <= n / 100, n + ": " + r.triangleCount());
            assertEquals(master.targets().size(), meshes.get(i).targets().size());
        }
    }

    @Test
    void lipsCloseForMbpAtEveryLevel() {
        for (int li = 0; li < levels.size(); li++) {
            MorphAwareSimplifier.Result r = levels.get(li);
            assertEquals(0, MouthMetrics.measure(meshes.get(li), "viseme3").open(), 0.02, r.note());
            assertEquals(0, MouthMetrics.measure(meshes.get(li), "neutral").open(), 0.02, r.note());
            assertTrue(MouthMetrics.measure(meshes.get(li), "viseme2").open() > 0.5, r.note());
        }
    }

    @Test
    void blinkClosesBothEyesAtEveryLevel() {
        double irisd = Fapu.of(master).irisd0();
        for (int li = 0; li < levels.size(); li++) {
            MorphAwareSimplifier.Result r = levels.get(li);
            MorphMesh m = meshes.get(li);
            float[] p = PoseDistances.posed(m.base(), m.target("blink"));
            assertTrue(gap(m, p, "3.1", "3.3") < 0.05 * irisd, r.note());
            assertTrue(gap(m, p, "3.2", "3.4") < 0.05 * irisd, r.note());
            float[] open = m.base().positions();
            assertTrue(gap(m, open, "3.1", "3.3") > 0.5 * irisd, "the eyes are open in neutral");
        }
    }

    @Test
    void mouthPatternHoldsAt304AndAbove() {
        for (int i = 0; i < levels.size(); i++) {
            if (HeadLevels.PAPER_LEVELS[i] < 304) {
                continue;
            }
            Map<String, MouthMetrics.Shape> s = MouthMetrics.measureAll(meshes.get(i));
            String at = HeadLevels.PAPER_LEVELS[i] + " triangles: ";
            double widest = 0;
            String most = "";
            for (Map.Entry<String, MouthMetrics.Shape> e : s.entrySet()) {
                if (e.getValue().open() > widest) {
                    widest = e.getValue().open();
                    most = e.getKey();
                }
            }
            assertEquals("viseme2", most, at + "the largest opening");
            double w0 = s.get("neutral").width();
            assertTrue(s.get("viseme13").width() <= 0.8 * w0, at + "viseme13 rounds");
            assertTrue(s.get("viseme16").width() <= 0.8 * w0, at + "viseme16 rounds");
            assertTrue(s.get("viseme7").width() >= 1.05 * w0, at + "viseme7 spreads");
            assertTrue(s.get("viseme9").width() >= 1.05 * w0, at + "viseme9 spreads");
        }
    }

    @Test
    void featurePointsSurviveWhereTheyWere() {
        for (int li = 0; li < levels.size(); li++) {
            MorphAwareSimplifier.Result r = levels.get(li);
            MorphMesh m = meshes.get(li);
            assertEquals(master.featurePoints().keySet(), m.featurePoints().keySet());
            for (FeaturePoint fp : master.featurePoints().values()) {
                int v = m.featurePoints().get(fp.id()).vertex();
                for (int c = 0; c < 3; c++) {
                    assertEquals(
                            master.base().positionsView()[3 * fp.vertex() + c],
                            m.base().positionsView()[3 * v + c],
                            0,
                            fp.id());
                }
            }
        }
    }

    /**
     * In every pose, every triangle has area and faces the way the full model's surface does there:
     * its normal agrees with the full model's vertex normals (in that pose) at its corners. A
     * triangle the simplifier left exactly as it was is not judged: the master itself has a few
     * near the upper lids that face away from their vertex normals in fear and surprise (the lid
     * pushed over the eyeball folds them); those are the head's, not the simplifier's.
     */
    @Test
    void noTriangleDegenerateOrFlippedInAnyPose() {
        java.util.Set<String> input = new java.util.HashSet<>();
        for (MeshPart part : master.base().parts()) {
            for (int t = 0; t < part.triangleCount(); t++) {
                input.add(key(part.index(3 * t), part.index(3 * t + 1), part.index(3 * t + 2)));
            }
        }
        for (int li = 0; li < levels.size(); li++) {
            MorphAwareSimplifier.Result r = levels.get(li);
            MorphMesh m = meshes.get(li);
            int[] oldOfNew = inverse(r.vertexMap(), m.base().vertexCount());
            double diag = master.base().boundsDiagonal();
            for (int pose = 0; pose <= m.targets().size(); pose++) {
                MorphTarget lt = pose == 0 ? null : m.targets().get(pose - 1);
                MorphTarget mt = pose == 0 ? null : master.target(lt.name());
                float[] p = PoseDistances.posed(m.base(), lt);
                float[] fullNormals = posedNormals(master.base(), mt);
                for (MeshPart part : m.base().parts()) {
                    for (int t = 0; t < part.triangleCount(); t++) {
                        int a = part.index(3 * t), b = part.index(3 * t + 1);
                        int c = part.index(3 * t + 2);
                        double[] n = VertexNormals.cross(p, a, b, c);
                        double len = Math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
                        String where = r.triangleCount() + " triangles, pose " + pose;
                        assertTrue(len > 2e-10 * diag * diag, where + ": degenerate");
                        double agree = 0;
                        for (int v : new int[] {a, b, c}) {
                            int o = oldOfNew[v];
                            for (int k = 0; k < 3; k++) {
                                agree += n[k] * fullNormals[3 * o + k];
                            }
                        }
                        boolean unchanged =
                                input.contains(key(oldOfNew[a], oldOfNew[b], oldOfNew[c]));
                        assertTrue(
                                agree > 0 || unchanged,
                                where + ": part " + part.name() + " flipped");
                    }
                }
            }
        }
    }

    /**
     * Eyeballs and teeth stay inside the head in every pose: a ray from each of their vertices
     * crosses the skin an odd number of times (the master passes the same test), also in viseme8
     * (f/v), whose lower lip under the upper incisors pierced at 304 and 193 triangles before
     * {@link HeadLevels#lipOverTeeth} kept it.
     */
    @Test
    void eyesAndTeethStayInsideTheHead() {
        for (int li = 0; li < levels.size(); li++) {
            MorphMesh m = meshes.get(li);
            Mesh b = m.base();
            MeshPart skin = b.part("skin");
            for (int pose = 0; pose <= m.targets().size(); pose++) {
                String name = pose == 0 ? "base" : m.targets().get(pose - 1).name();
                float[] p = PoseDistances.posed(b, pose == 0 ? null : m.targets().get(pose - 1));
                for (String inner : new String[] {"eyes", "teeth"}) {
                    MeshPart q = b.part(inner);
                    if (q == null) {
                        continue;
                    }
                    java.util.Set<Integer> outside = new java.util.TreeSet<>();
                    for (int i = 0; i < q.indexCount(); i++) {
                        if (!InsideTest.inside(p, skin, q.index(i))) {
                            outside.add(q.index(i));
                        }
                    }
                    assertTrue(
                            outside.isEmpty(),
                            levels.get(li).triangleCount()
                                    + " triangles, pose "
                                    + name
                                    + ": "
                                    + inner
                                    + " vertices "
                                    + outside
                                    + " are outside the skin");
                }
            }
        }
    }

    private static double gap(MorphMesh m, float[] p, String a, String b) {
        int i = m.featurePoints().get(a).vertex(), j = m.featurePoints().get(b).vertex();
        double dx = p[3 * i] - p[3 * j], dy = p[3 * i + 1] - p[3 * j + 1];
        double dz = p[3 * i + 2] - p[3 * j + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    private static String key(int a, int b, int c) {
        int[] k = {a, b, c};
        java.util.Arrays.sort(k);
        return k[0] + "," + k[1] + "," + k[2];
    }

    private static int[] inverse(int[] oldToNew, int n) {
        int[] out = new int[n];
        for (int o = 0; o < oldToNew.length; o++) {
            if (oldToNew[o] >= 0) {
                out[oldToNew[o]] = o;
            }
        }
        return out;
    }

    private static float[] posedNormals(Mesh base, MorphTarget t) {
        float[] n = base.normals();
        if (t != null) {
            int[] v = t.verticesView();
            float[] d = t.normalDeltasView();
            for (int i = 0; i < v.length; i++) {
                for (int c = 0; c < 3; c++) {
                    n[3 * v[i] + c] += d[3 * i + c];
                }
            }
        }
        return n;
    }
}
