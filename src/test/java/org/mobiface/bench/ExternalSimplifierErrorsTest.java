package org.mobiface.bench;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.PoseDistances;
import org.mobiface.core.mesh.TestMorphMeshes;

class ExternalSimplifierErrorsTest {
    /** A small sphere with a duplicated seam column (as the head's UV seams) and three targets. */
    private static MorphMesh sphere() {
        return TestMorphMeshes.sphere(7, 1f, 6, 8, 3, 0.9);
    }

    @Test
    void theExportReadBackAndCarriedIsTheMasterInEveryPose(@TempDir Path dir) throws IOException {
        MorphMesh master = sphere();
        ExternalSimplifierErrors.writeAtomically(
                dir.resolve(ExternalSimplifierErrors.MASTER),
                ExternalSimplifierErrors.neutralObj(master, true));
        Mesh back = ExternalSimplifierErrors.read(dir, ExternalSimplifierErrors.MASTER);
        assertTrue(
                back.vertexCount() < master.base().vertexCount(),
                "the seam's coincident vertices are welded");
        MorphMesh level = ExternalSimplifierErrors.carry(master, back);

        // Every pose of the carried mesh puts each vertex exactly where the master puts the
        // vertices at its neutral position.
        float[] mp = master.base().positionsView();
        float[] bp = back.positionsView();
        for (int t = 0; t < master.targets().size(); t++) {
            MorphTarget mt = master.targets().get(t);
            float[] full = PoseDistances.posed(master.base(), mt);
            float[] carried = PoseDistances.posed(back, level.target(mt.name()));
            for (int i = 0; i < back.vertexCount(); i++) {
                for (int v = 0; v < master.base().vertexCount(); v++) {
                    if (mp[3 * v] == bp[3 * i]
                            && mp[3 * v + 1] == bp[3 * i + 1]
                            && mp[3 * v + 2] == bp[3 * i + 2]) {
                        assertArrayEquals(
                                new float[] {full[3 * v], full[3 * v + 1], full[3 * v + 2]},
                                new float[] {
                                    carried[3 * i], carried[3 * i + 1], carried[3 * i + 2]
                                },
                                mt.name() + " at vertex " + i);
                    }
                }
            }
        }
        List<PoseDistances.Pose> poses = PoseDistances.measure(master, level, 2000, 1);
        assertEquals(1 + master.targets().size(), poses.size());
        assertEquals(0, PoseDistances.worstHausdorff(poses), 1e-4);
    }

    @Test
    void theUnweldedExportKeepsEveryVertexAndTriangle(@TempDir Path dir) throws IOException {
        MorphMesh master = sphere();
        Files.write(dir.resolve("split.obj"), ExternalSimplifierErrors.neutralObj(master, false));
        Mesh back = ExternalSimplifierErrors.read(dir, "split.obj");
        assertEquals(master.base().vertexCount(), back.vertexCount());
        assertArrayEquals(master.base().positionsView(), back.positionsView());
        assertEquals(master.base().triangleCount(), back.triangleCount());
    }

    @Test
    void aMovedVertexTakesTheDeltasOfTheNearestMasterVertex(@TempDir Path dir) throws IOException {
        MorphMesh master = sphere();
        MorphTarget t = master.targets().get(0);
        int moved = t.verticesView()[t.size() / 2];
        float[] p = master.base().positionsView();
        // One triangle: a vertex 1 % of the radius off the moved vertex, and two far from it.
        String obj =
                String.format(
                        java.util.Locale.ROOT,
                        "v %s %s %s%nv 0 0 5%nv 0 5 0%nf 1 2 3%n",
                        p[3 * moved] + 0.01f,
                        p[3 * moved + 1],
                        p[3 * moved + 2]);
        Files.writeString(dir.resolve("tri.obj"), obj);
        MorphMesh level =
                ExternalSimplifierErrors.carry(
                        master, ExternalSimplifierErrors.read(dir, "tri.obj"));
        MorphTarget carried = level.target(t.name());
        int k = java.util.Arrays.binarySearch(carried.verticesView(), 0);
        assertTrue(k >= 0, "the vertex near a moved one moves");
        assertArrayEquals(
                java.util.Arrays.copyOfRange(
                        t.positionDeltasView(), 3 * (t.size() / 2), 3 * (t.size() / 2) + 3),
                java.util.Arrays.copyOfRange(carried.positionDeltasView(), 3 * k, 3 * k + 3));
    }

    @Test
    void aMalformedOrMissingObjIsOneLineNamingTheFile(@TempDir Path dir) throws IOException {
        Files.write(
                dir.resolve("meshlab-qec-922.obj"),
                "v 0 0\nf 1 2 3\n".getBytes(StandardCharsets.UTF_8));
        InvalidInputException bad =
                assertThrows(
                        InvalidInputException.class,
                        () -> ExternalSimplifierErrors.read(dir, "meshlab-qec-922.obj"));
        assertTrue(bad.getMessage().startsWith("meshlab-qec-922.obj:1"), bad.getMessage());
        assertFalse(bad.getMessage().contains("\n"), bad.getMessage());

        InvalidInputException missing =
                assertThrows(
                        InvalidInputException.class,
                        () -> ExternalSimplifierErrors.read(dir, "fast-simplification-922.obj"));
        assertTrue(
                missing.getMessage().contains("fast-simplification-922.obj"), missing.getMessage());
        assertFalse(missing.getMessage().contains("\n"), missing.getMessage());
    }
}
