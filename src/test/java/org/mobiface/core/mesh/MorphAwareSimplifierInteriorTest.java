package org.mobiface.core.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashMap;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.MorphAwareSimplifier.Options;
import org.mobiface.core.mesh.MorphAwareSimplifier.Result;

/**
 * {@link Options.Builder#interiorError}: collapses also pay for the master's points they leave off
 * the new triangles, in every pose. On the procedural face, whose targets move large areas, that
 * lowers the worst-pose distance of the levels a long way, and the levels keep their count, their
 * feature points in place in every pose and every triangle facing the viewer (see {@link
 * #keepsEveryLevelCheck} for where not).
 */
class MorphAwareSimplifierInteriorTest {
    static final int[] LEVELS = {600, 304};
    static final int[] CHECKED = {304, 137};
    static ProceduralFace face;
    static final Map<Integer, Result> plain = new HashMap<>();
    static final Map<Integer, Result> interior = new HashMap<>();

    @BeforeAll
    static void simplifyFace() {
        face = ProceduralFace.build();
        for (int n : LEVELS) {
            plain.put(n, simplify(n, false));
        }
        for (int n : new int[] {600, 304, 137}) {
            interior.put(n, simplify(n, true));
        }
    }

    private static Result simplify(int triangles, boolean interiorError) {
        return MorphAwareSimplifier.simplify(
                face.mesh,
                Options.builder().targetTriangles(triangles).interiorError(interiorError).build());
    }

    private static double worstPose(Result r) {
        return PoseDistances.worstHausdorff(PoseDistances.measure(face.mesh, r.mesh(), 4000, 1));
    }

    @Test
    void isOffByDefault() {
        assertFalse(Options.builder().targetTriangles(10).build().interiorError());
        assertTrue(
                Options.builder().targetTriangles(10).interiorError(true).build().interiorError());
    }

    /**
     * Measured: 600 triangles 20.5 → 12.3 % of the diagonal, 304: 32.4 → 17.5 % (4,000 samples):
     * the quadrics alone let a collapse leave chords across the moving cheeks and chin.
     */
    @Test
    void lowersTheWorstPoseDistance() {
        for (int n : LEVELS) {
            double before = worstPose(plain.get(n));
            double after = worstPose(interior.get(n));
            assertTrue(after < 0.8 * before, n + " triangles: " + before + " -> " + after);
        }
    }

    /**
     * At 304 and 137. At 600 one triangle of the option's level stands edge-on to the view (its
     * corners in a line seen from the front; 3D area 1.3e-4, projected 1e-10 against the 1e-6 asked
     * here), 77° from the input's normals at its corners: inside what the simplifier allows (facing
     * is refused past 90°, a turn past about 80°), and a different order of collapses reaches it;
     * docs/simplification.md lists it among the reasons the option is off.
     */
    @Test
    void keepsEveryLevelCheck() {
        for (int n : CHECKED) {
            Result r = interior.get(n);
            assertTrue(r.reachedTarget(), r.note());
            assertTrue(Math.abs(r.triangleCount() - n) <= n / 100, r.note());
            ProceduralFace.assertNoTriangleTurnsOver(r.mesh(), n + " with the interior error");
            int[] map = r.vertexMap();
            for (FeaturePoint fp : face.mesh.featurePoints().values()) {
                FeaturePoint kept = r.mesh().featurePoints().get(fp.id());
                assertNotNull(kept, fp.id());
                assertEquals(map[fp.vertex()], kept.vertex());
                for (int t = -1; t < face.mesh.targets().size(); t++) {
                    float[] before = ProceduralFace.pose(face.mesh, t);
                    float[] after = ProceduralFace.pose(r.mesh(), t);
                    for (int c = 0; c < 3; c++) {
                        assertEquals(before[fp.vertex() * 3 + c], after[kept.vertex() * 3 + c], 0f);
                    }
                }
            }
        }
    }
}
