package org.mobiface.core.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.mesh.MorphAwareSimplifier.Options;
import org.mobiface.core.mesh.MorphAwareSimplifier.Result;

/**
 * {@link Options.Builder#optimalPlacement}: vertices that no target moves go to the quadric
 * optimum, everything else stays bit for bit, and the targets stay consistent (a placed vertex has
 * its new position in every pose).
 */
class MorphAwareSimplifierPlacementTest {
    static ProceduralFace face;
    static Result placed;

    @BeforeAll
    static void simplifyFace() {
        face = ProceduralFace.build();
        String[] parts = new String[face.mesh.base().parts().size()];
        for (int i = 0; i < parts.length; i++) {
            parts[i] = face.mesh.base().parts().get(i).name();
        }
        placed =
                MorphAwareSimplifier.simplify(
                        face.mesh,
                        Options.builder().targetTriangles(304).optimalPlacement(parts).build());
    }

    /** Whether some target of m moves input vertex v. */
    private static boolean movedByATarget(MorphMesh m, int v) {
        for (MorphTarget t : m.targets()) {
            int[] tv = t.verticesView();
            float[] d = t.positionDeltasView();
            for (int i = 0; i < tv.length; i++) {
                if (tv[i] == v && (d[3 * i] != 0 || d[3 * i + 1] != 0 || d[3 * i + 2] != 0)) {
                    return true;
                }
            }
        }
        return false;
    }

    @Test
    void reachesTheTarget() {
        assertTrue(placed.reachedTarget(), placed.note());
        assertTrue(Math.abs(placed.triangleCount() - 304) <= 3, placed.note());
    }

    @Test
    void onlyVerticesNoTargetMovesAreMovedAndTheyMoveInEveryPose() {
        int[] map = placed.vertexMap();
        float[] before = face.mesh.base().positionsView();
        float[] after = placed.mesh().base().positionsView();
        float[] uv0 = face.mesh.base().texCoordsView();
        float[] uv1 = placed.mesh().base().texCoordsView();
        int moved = 0;
        for (int v = 0; v < map.length; v++) {
            int k = map[v];
            if (k < 0) {
                continue;
            }
            boolean same = true;
            for (int c = 0; c < 3; c++) {
                same &= before[3 * v + c] == after[3 * k + c];
            }
            if (same) {
                continue;
            }
            moved++;
            assertTrue(!movedByATarget(face.mesh, v), "vertex " + v + " is moved by a target");
            for (FeaturePoint fp : face.mesh.featurePoints().values()) {
                assertTrue(fp.vertex() != v, "feature point " + fp.id() + " moved");
            }
            // the same new position in every pose: every target's delta there is zero
            for (int t = 0; t < placed.mesh().targets().size(); t++) {
                float[] p = ProceduralFace.pose(placed.mesh(), t);
                for (int c = 0; c < 3; c++) {
                    assertEquals(after[3 * k + c], p[3 * k + c], 0f, "vertex " + v + " pose " + t);
                }
            }
            for (int c = 0; c < 2; c++) {
                assertTrue(Float.isFinite(uv1[2 * k + c]));
            }
        }
        assertTrue(moved > 0, "no vertex placed");
        // everything a target moves is where it was, in every pose, with its texture coordinate
        for (int t = -1; t < face.mesh.targets().size(); t++) {
            float[] p0 = ProceduralFace.pose(face.mesh, t);
            float[] p1 = ProceduralFace.pose(placed.mesh(), t);
            for (int v = 0; v < map.length; v++) {
                if (map[v] < 0 || !movedByATarget(face.mesh, v)) {
                    continue;
                }
                for (int c = 0; c < 3; c++) {
                    assertEquals(p0[3 * v + c], p1[3 * map[v] + c], 0f);
                }
                assertEquals(uv0[2 * v], uv1[2 * map[v]], 0f);
                assertEquals(uv0[2 * v + 1], uv1[2 * map[v] + 1], 0f);
            }
        }
    }

    @Test
    void noTriangleDegenerateOrTurnedOverInAnyPose() {
        ProceduralFace.assertNoTriangleTurnsOver(placed.mesh(), "placed");
    }

    @Test
    void placementDoesNotRaiseTheWorstPoseError() {
        Result half =
                MorphAwareSimplifier.simplify(
                        face.mesh, Options.builder().targetTriangles(304).build());
        double a =
                PoseDistances.worstHausdorff(
                        PoseDistances.measure(face.mesh, half.mesh(), 4000, 7));
        double b =
                PoseDistances.worstHausdorff(
                        PoseDistances.measure(face.mesh, placed.mesh(), 4000, 7));
        System.out.printf("procedural face at 304: half-edge %.3f %%, placed %.3f %%%n", a, b);
        assertTrue(b <= a * 1.1, "placed " + b + " against half-edge " + a);
    }

    @Test
    void anUnknownPartIsRefused() {
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () ->
                                MorphAwareSimplifier.simplify(
                                        face.mesh,
                                        Options.builder()
                                                .targetTriangles(304)
                                                .optimalPlacement("nose")
                                                .build()));
        assertEquals("optimalPlacement", e.field());
    }
}
