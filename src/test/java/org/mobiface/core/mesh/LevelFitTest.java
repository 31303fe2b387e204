package org.mobiface.core.mesh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.MorphAwareSimplifier.Options;
import org.mobiface.core.mesh.MorphAwareSimplifier.Result;

/**
 * {@link LevelFit} through {@link Result#fit} and {@link Options.Builder#fitPositions}, on the
 * procedural face: the fitted level is closer to the face in every measure the report gives, and
 * everything but the free vertices' positions (and the normals, recomputed from them) is as the
 * simplifier left it: triangles, texture coordinates, position deltas, feature points in every
 * pose, the lips' and lids' closures, every triangle facing the viewer; the normals are unit and
 * face the way the triangles around them do.
 */
class LevelFitTest {
    static final int[] LEVELS = {600, 304};
    static ProceduralFace face;
    static Map<Integer, Result> plain;
    static final Map<Integer, Result> fitted = new HashMap<>();

    @BeforeAll
    static void simplifyAndFit() {
        face = ProceduralFace.build();
        plain = face.levels(LEVELS);
        plain.forEach((n, r) -> fitted.put(n, r.fit(face.mesh, true)));
    }

    private static List<PoseDistances.Pose> measure(Result r) {
        return PoseDistances.measure(face.mesh, r.mesh(), 4000, 1);
    }

    /**
     * The fit minimises squared distances, so the RMS falls and the largest distance need not:
     * measured (4,000 samples, % of the diagonal), base RMS 0.0266 → 0.0154 at 600 triangles and
     * 0.0557 → 0.0306 at 304; the worst pose's Hausdorff 0.582 → 0.570 and 0.922 → 0.941.
     */
    @Test
    void bringsTheLevelCloserToTheFace() {
        for (int n : LEVELS) {
            List<PoseDistances.Pose> before = measure(plain.get(n));
            List<PoseDistances.Pose> after = measure(fitted.get(n));
            double worstBefore = PoseDistances.worstHausdorff(before);
            double worstAfter = PoseDistances.worstHausdorff(after);
            System.out.printf(
                    java.util.Locale.ROOT,
                    "LevelFitTest: %d triangles, worst pose %.3f -> %.3f %%, base RMS %.4f -> %.4f"
                            + " %%, worst pose RMS %.4f -> %.4f %%%n",
                    n,
                    worstBefore,
                    worstAfter,
                    before.get(0).rmsPercent(),
                    after.get(0).rmsPercent(),
                    worstRms(before),
                    worstRms(after));
            assertTrue(
                    after.get(0).rmsPercent() < 0.7 * before.get(0).rmsPercent(),
                    n + ": base RMS " + before.get(0).rmsPercent() + " -> " + after.get(0));
            assertTrue(worstRms(after) < worstRms(before), n + ": worst pose RMS");
            assertTrue(
                    worstAfter < 1.05 * worstBefore, n + ": " + worstBefore + " -> " + worstAfter);
        }
    }

    private static double worstRms(List<PoseDistances.Pose> poses) {
        double w = 0;
        for (PoseDistances.Pose p : poses) {
            w = Math.max(w, p.rmsPercent());
        }
        return w;
    }

    @Test
    void movesPositionsOnly() {
        for (int n : LEVELS) {
            Mesh b = plain.get(n).mesh().base();
            Mesh f = fitted.get(n).mesh().base();
            assertFalse(Arrays.equals(b.positionsView(), f.positionsView()), n + ": nothing moved");
            assertArrayEquals(b.texCoordsView(), f.texCoordsView());
            assertEquals(b.parts().size(), f.parts().size());
            assertArrayEquals(PoseDistances.triangles(b), PoseDistances.triangles(f), n + "");
            List<MorphTarget> targets = fitted.get(n).mesh().targets();
            for (int t = 0; t < targets.size(); t++) {
                MorphTarget before = plain.get(n).mesh().targets().get(t);
                MorphTarget after = targets.get(t);
                assertEquals(before.name(), after.name());
                float[] d0 = ProceduralFace.pose(plain.get(n).mesh(), t);
                float[] d1 = ProceduralFace.pose(fitted.get(n).mesh(), t);
                float[] p0 = b.positionsView(), p1 = f.positionsView();
                for (int i = 0; i < d0.length; i++) {
                    assertEquals(d0[i] - p0[i], d1[i] - p1[i], 1e-6f, n + ": " + after.name());
                }
            }
            assertEquals(plain.get(n).triangleCount(), fitted.get(n).triangleCount());
            assertArrayEquals(plain.get(n).vertexMap(), fitted.get(n).vertexMap());
        }
    }

    /** Feature points, and any two vertices that meet in some pose (lips, lids), stay put. */
    @Test
    void keepsFeaturePointsAndClosures() {
        for (int n : LEVELS) {
            MorphMesh before = plain.get(n).mesh();
            MorphMesh after = fitted.get(n).mesh();
            for (FeaturePoint fp : before.featurePoints().values()) {
                assertEquals(fp.vertex(), after.featurePoints().get(fp.id()).vertex());
                for (int c = 0; c < 3; c++) {
                    assertEquals(
                            before.base().positionsView()[3 * fp.vertex() + c],
                            after.base().positionsView()[3 * fp.vertex() + c],
                            0f,
                            n + ": feature point " + fp.id());
                }
            }
            int nv = before.base().vertexCount();
            int meeting = 0;
            for (int t = -1; t < before.targets().size(); t++) {
                float[] p = ProceduralFace.pose(before, t);
                float[] q = ProceduralFace.pose(after, t);
                for (int u = 0; u < nv; u++) {
                    for (int v = u + 1; v < nv; v++) {
                        if (distance(p, u, v) < 1e-6 && distance(p, u, v) != 0) {
                            meeting++;
                            assertEquals(
                                    distance(p, u, v),
                                    distance(q, u, v),
                                    0,
                                    n + ": vertices " + u + ", " + v + " in pose " + t);
                        }
                    }
                }
            }
            assertTrue(meeting > 0, n + ": the face's lips and lids meet in some pose");
        }
    }

    /** Each recomputed normal is unit length and agrees with its own triangles' normals. */
    @Test
    void normalsAreRecomputedFromTheFittedTriangles() {
        for (int n : LEVELS) {
            Mesh f = fitted.get(n).mesh().base();
            float[] p = f.positionsView(), nrm = f.normalsView();
            int[] tris = PoseDistances.triangles(f);
            for (int k = 0; k < tris.length; k += 3) {
                int a = tris[k], b = tris[k + 1], c = tris[k + 2];
                double[] e1 = new double[3], e2 = new double[3];
                for (int d = 0; d < 3; d++) {
                    e1[d] = p[3 * b + d] - p[3 * a + d];
                    e2[d] = p[3 * c + d] - p[3 * a + d];
                }
                double[] fn = {
                    e1[1] * e2[2] - e1[2] * e2[1],
                    e1[2] * e2[0] - e1[0] * e2[2],
                    e1[0] * e2[1] - e1[1] * e2[0]
                };
                for (int v : new int[] {a, b, c}) {
                    double dot = 0, len = 0;
                    for (int d = 0; d < 3; d++) {
                        dot += fn[d] * nrm[3 * v + d];
                        len += nrm[3 * v + d] * nrm[3 * v + d];
                    }
                    assertEquals(1, Math.sqrt(len), 1e-5, n + ": vertex " + v);
                    assertTrue(dot > 0, n + ": vertex " + v + " of triangle " + k / 3);
                }
            }
        }
    }

    @Test
    void noTriangleTurnsOver() {
        for (int n : LEVELS) {
            ProceduralFace.assertNoTriangleTurnsOver(fitted.get(n).mesh(), n + " fitted");
        }
    }

    @Test
    void fixedVerticesStayAndTheResultIsDeterministic() {
        Result r = plain.get(304);
        int nv = r.mesh().base().vertexCount();
        int[] all = new int[nv];
        for (int v = 0; v < nv; v++) {
            all[v] = v;
        }
        assertArrayEquals(
                r.mesh().base().positionsView(),
                r.fit(face.mesh, true, all).mesh().base().positionsView());
        assertArrayEquals(
                fitted.get(304).mesh().base().positionsView(),
                r.fit(face.mesh, true).mesh().base().positionsView());
    }

    @Test
    void theOptionFitsAsTheResultDoes() {
        assertFalse(Options.builder().targetTriangles(10).build().fitPositions());
        Result r =
                MorphAwareSimplifier.simplify(
                        face.mesh,
                        Options.builder().targetTriangles(304).fitPositions(true).build());
        assertArrayEquals(
                fitted.get(304).mesh().base().positionsView(), r.mesh().base().positionsView());
    }

    /**
     * Fitted blind to the targets, as a target-blind level is ({@code morphAware} false), the
     * samples are projected in the neutral alone: the neutral comes closer than with every pose,
     * the worst pose's RMS does not, and no triangle turns over in any pose (the refusals still
     * judge every pose); the option fits a target-blind level so.
     */
    @Test
    void aTargetBlindFitFitsTheNeutral() {
        for (int n : LEVELS) {
            Result blind = plain.get(n).fit(face.mesh, false);
            List<PoseDistances.Pose> b = measure(blind);
            List<PoseDistances.Pose> a = measure(fitted.get(n));
            assertTrue(
                    b.get(0).rmsPercent() < a.get(0).rmsPercent(),
                    n + ": base RMS " + b.get(0).rmsPercent() + " vs " + a.get(0).rmsPercent());
            assertTrue(worstRms(a) < worstRms(b), n + ": worst pose RMS");
            ProceduralFace.assertNoTriangleTurnsOver(blind.mesh(), n + " fitted blind");
        }
        Result blind =
                MorphAwareSimplifier.simplify(
                        face.mesh,
                        Options.builder()
                                .targetTriangles(304)
                                .morphAware(false)
                                .fitPositions(true)
                                .build());
        Result collapsed =
                MorphAwareSimplifier.simplify(
                        face.mesh,
                        Options.builder().targetTriangles(304).morphAware(false).build());
        assertArrayEquals(
                collapsed.fit(face.mesh, false).mesh().base().positionsView(),
                blind.mesh().base().positionsView());
    }

    private static double distance(float[] p, int u, int v) {
        double dx = p[3 * u] - p[3 * v], dy = p[3 * u + 1] - p[3 * v + 1];
        double dz = p[3 * u + 2] - p[3 * v + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }
}
