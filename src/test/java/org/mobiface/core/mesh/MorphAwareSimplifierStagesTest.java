package org.mobiface.core.mesh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mobiface.core.head.DefaultHead;

/**
 * The simplifier's stages on the default head, called one by one as {@code simplify} calls them:
 * the checks among them change nothing.
 */
class MorphAwareSimplifierStagesTest {

    /**
     * Half-way through the collapses (the mesh, the locks and the quadrics already changed by
     * thousands of them), canCollapse is asked about every directed edge of the mesh, accepted and
     * refused ones alike; every array of the simplification's state is the same after as before.
     * The queue is not among canCollapse's parameters, so it cannot reach it.
     */
    @Test
    void canCollapseChangesNoState() {
        MorphMesh head = DefaultHead.generate();
        Mesh base = head.base();
        double diag = Math.max(base.boundsDiagonal(), 1e-30);
        int poses = 1 + head.targets().size();
        PosePositions positions = MorphAwareSimplifier.loadPoses(base, head.targets());
        Connectivity mesh =
                MorphAwareSimplifier.buildAdjacency(positions, base, new String[0], diag);
        MorphAwareSimplifier.weldTexturePoles(mesh, base);
        MorphAwareSimplifier.InputNormals normals =
                MorphAwareSimplifier.sumInputNormals(positions, mesh, base, head.targets());
        int[] contactLocks = new int[base.vertexCount()];
        int[] live = mesh.livePositionVertices();
        int[] partner =
                MorphAwareSimplifier.findContacts(positions, live, 1e-4 * diag, contactLocks);
        MorphAwareSimplifier.VertexKinds kinds =
                MorphAwareSimplifier.classifyVertices(
                        mesh, new int[0], head.featurePoints().values(), contactLocks, partner);
        double[] weights = new double[base.parts().size()];
        Arrays.fill(weights, 1);
        PoseQuadrics quadrics =
                MorphAwareSimplifier.computePoseQuadrics(positions, poses, mesh, weights, true);
        CollapseQueue queue =
                MorphAwareSimplifier.rankEdgeCollapses(mesh, kinds, quadrics, positions);
        int half = mesh.liveTriangles / 2;
        MorphAwareSimplifier.collapseEdges(
                mesh, kinds, quadrics, positions, normals, diag, queue, half, 2);
        assertTrue(Math.abs(mesh.liveTriangles - half) <= 2, mesh.liveTriangles + " triangles");

        List<Object> before = state(mesh, kinds, positions, normals, quadrics);
        MorphAwareSimplifier.Scratch scratch = new MorphAwareSimplifier.Scratch();
        WedgeMap wedges = new WedgeMap();
        VertexRing ring = new VertexRing();
        int asked = 0, allowed = 0;
        for (int u : mesh.livePositionVertices()) {
            mesh.ring(u, ring);
            for (int v : Arrays.copyOf(ring.vertex, ring.size)) {
                asked++;
                if (MorphAwareSimplifier.canCollapse(
                        u, v, mesh, kinds.lock, positions, normals, diag, scratch, wedges)) {
                    allowed++;
                }
            }
        }
        List<Object> after = state(mesh, kinds, positions, normals, quadrics);

        assertTrue(allowed > 0 && allowed < asked, allowed + " of " + asked + " allowed");
        assertEquals(before.size(), after.size());
        for (int i = 0; i < before.size(); i++) {
            assertArrayEquals(
                    (Object[]) before.get(i), (Object[]) after.get(i), "state array " + i);
        }
    }

    /** Copies of every array the stages share, each boxed as one Object[] to compare. */
    private static List<Object> state(
            Connectivity mesh,
            MorphAwareSimplifier.VertexKinds kinds,
            PosePositions positions,
            MorphAwareSimplifier.InputNormals normals,
            PoseQuadrics quadrics) {
        int[][] lists = new int[mesh.vertexCount][];
        for (int r = 0; r < lists.length; r++) {
            lists[r] =
                    mesh.vertexTris[r] == null
                            ? null
                            : Arrays.copyOf(mesh.vertexTris[r], mesh.vertexTriCount[r]);
        }
        List<Object> s = new ArrayList<>();
        s.add(new Object[] {mesh.tri.clone(), mesh.triPart.clone(), mesh.triAlive.clone()});
        s.add(new Object[] {mesh.rep.clone(), mesh.wedgeNext.clone(), mesh.removed.clone()});
        s.add(new Object[] {lists, mesh.vertexTriCount.clone(), mesh.liveTriangles});
        s.add(new Object[] {kinds.lock.clone(), kinds.partner.clone()});
        s.add(new Object[] {positions.xyz.clone(), normals.summed.clone(), normals.stored.clone()});
        s.add(new Object[] {positions.moved.clone(), normals.moved.clone()});
        s.add(
                new Object[] {
                    quadrics.quadric.clone(), quadrics.vertexArea.clone(), quadrics.changed.clone()
                });
        s.add(new Object[] {quadrics.still.clone(), quadrics.evaluated.clone()});
        return s;
    }
}
