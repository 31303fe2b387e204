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
                mesh, kinds, quadrics, positions, normals, diag, queue, half, 2, null, null);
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

    /**
     * The sparse quadrics are the dense ones: on the default head with 70 targets (71 poses, two
     * words of pose bits), every pose a vertex evaluates holds the quadric that summing every plane
     * in every pose gives, every other pose's is the still quadric, bit for bit, and collapseCost
     * of every directed edge is the sum over all poses of the dense quadrics' terms in pose order,
     * also where one end evaluates a pose and the other does not.
     */
    @Test
    void sparseQuadricsAndCostsAreTheDenseOnes() {
        MorphMesh head = DefaultHead.generate();
        List<MorphTarget> targets = new ArrayList<>(head.targets());
        for (int i = 0; targets.size() < 70; i++) {
            MorphTarget t = head.targets().get(i);
            float[] d = t.positionDeltasView().clone();
            for (int k = 0; k < d.length; k++) {
                d[k] *= 1.25f;
            }
            targets.add(
                    new MorphTarget(
                            t.name() + "More",
                            t.verticesView().clone(),
                            d,
                            t.normalDeltasView().clone()));
        }
        Mesh base = head.base();
        double diag = Math.max(base.boundsDiagonal(), 1e-30);
        int poses = 1 + targets.size();
        PosePositions positions = MorphAwareSimplifier.loadPoses(base, targets);
        Connectivity mesh =
                MorphAwareSimplifier.buildAdjacency(positions, base, new String[0], diag);
        MorphAwareSimplifier.weldTexturePoles(mesh, base);
        double[] weights = new double[base.parts().size()];
        Arrays.fill(weights, 1);
        PoseQuadrics quadrics =
                MorphAwareSimplifier.computePoseQuadrics(positions, poses, mesh, weights, true);
        double[] dense = denseQuadrics(positions, poses, mesh, weights);

        int still = 0;
        for (int r = 0; r < mesh.vertexCount; r++) {
            if (mesh.rep[r] != r) {
                continue;
            }
            for (int p = 0; p < poses; p++) {
                boolean own = quadrics.evaluates(r, p);
                still += own ? 0 : 1;
                for (int k = 0; k < 10; k++) {
                    double expected = dense[(r * poses + p) * 10 + k];
                    double actual =
                            own
                                    ? quadrics.quadric[(r * poses + p) * 10 + k]
                                    : quadrics.still[r * 10 + k];
                    assertEquals(expected, actual, "vertex " + r + " pose " + p + " k " + k);
                }
            }
        }
        int edges = 0, mixed = 0;
        VertexRing ring = new VertexRing();
        for (int u : mesh.livePositionVertices()) {
            mesh.ring(u, ring);
            for (int k = 0; k < ring.size; k++) {
                int v = ring.vertex[k];
                double expected = 0;
                for (int p = 0; p < poses; p++) {
                    double e = 0;
                    e += denseAt(dense, (u * poses + p) * 10, positions, p, v);
                    e += denseAt(dense, (v * poses + p) * 10, positions, p, v);
                    expected += Math.max(e, 0);
                    if (quadrics.evaluates(v, p) && !quadrics.evaluates(u, p)) {
                        mixed++;
                    }
                }
                assertEquals(expected, quadrics.collapseCost(u, v, positions), u + " -> " + v);
                edges++;
            }
        }
        assertTrue(still > 0 && mixed > 0 && edges > 50_000, still + " " + mixed + " " + edges);
    }

    /** Every plane in every pose, as the dense loops summed them before the poses went sparse. */
    private static double[] denseQuadrics(
            PosePositions x, int poses, Connectivity mesh, double[] partWeight) {
        int[] tri = mesh.tri, rep = mesh.rep, triPart = mesh.triPart;
        double[] q = new double[mesh.vertexCount * poses * 10];
        double[] area = new double[mesh.vertexCount];
        double[] n = new double[3];
        for (int t = 0; t < mesh.triAlive.length; t++) {
            for (int p = 0; p < poses; p++) {
                int a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
                double len = x.normal(p, a, b, c, n);
                if (len == 0) {
                    continue;
                }
                double d = -(n[0] * x.x(p, a) + n[1] * x.y(p, a) + n[2] * x.z(p, a));
                for (int k = 0; k < 3; k++) {
                    plane(
                            q,
                            poses,
                            p,
                            rep[tri[3 * t + k]],
                            n[0],
                            n[1],
                            n[2],
                            d,
                            len / 2 * partWeight[triPart[t]]);
                }
                if (p == 0) {
                    for (int k = 0; k < 3; k++) {
                        area[rep[tri[3 * t + k]]] += len / 2 / 3;
                    }
                }
            }
        }
        VertexRing ring = new VertexRing();
        for (int u = 0; u < mesh.vertexCount; u++) {
            if (!mesh.isLivePosition(u)) {
                continue;
            }
            mesh.ring(u, ring);
            for (int k = 0; ring.features != 0 && k < mesh.vertexTriCount[u]; k++) {
                int t = mesh.vertexTris[u][k];
                int c = mesh.cornerOf(t, u);
                int a = tri[3 * t + c];
                int b = tri[3 * t + (c + 1) % 3];
                int w = rep[b];
                int e = ring.indexOf(w);
                if (e < 0 || !ring.feature[e]) {
                    continue;
                }
                for (int p = 0; p < poses; p++) {
                    if (x.normal(p, tri[3 * t], tri[3 * t + 1], tri[3 * t + 2], n) == 0) {
                        continue;
                    }
                    double ex = x.x(p, b) - x.x(p, a), ey = x.y(p, b) - x.y(p, a);
                    double ez = x.z(p, b) - x.z(p, a);
                    double mx = ey * n[2] - ez * n[1];
                    double my = ez * n[0] - ex * n[2];
                    double mz = ex * n[1] - ey * n[0];
                    double ml = Math.sqrt(mx * mx + my * my + mz * mz);
                    if (ml == 0) {
                        continue;
                    }
                    mx /= ml;
                    my /= ml;
                    mz /= ml;
                    double d = -(mx * x.x(p, a) + my * x.y(p, a) + mz * x.z(p, a));
                    double weight =
                            MorphAwareSimplifier.BORDER_WEIGHT
                                    * (ex * ex + ey * ey + ez * ez)
                                    * partWeight[triPart[t]];
                    plane(q, poses, p, u, mx, my, mz, d, weight);
                    plane(q, poses, p, w, mx, my, mz, d, weight);
                }
            }
        }
        for (int u = 0; u < mesh.vertexCount; u++) {
            if (rep[u] != u) {
                continue;
            }
            double w = MorphAwareSimplifier.REGULARIZATION * area[u];
            double px = x.x(0, u), py = x.y(0, u), pz = x.z(0, u);
            int o = u * poses * 10;
            q[o] += w;
            q[o + 1] += w;
            q[o + 2] += w;
            q[o + 6] -= w * px;
            q[o + 7] -= w * py;
            q[o + 8] -= w * pz;
            q[o + 9] += w * (px * px + py * py + pz * pz);
        }
        return q;
    }

    private static void plane(
            double[] q, int poses, int p, int r, double a, double b, double c, double d, double w) {
        int o = (r * poses + p) * 10;
        q[o] += w * a * a;
        q[o + 1] += w * b * b;
        q[o + 2] += w * c * c;
        q[o + 3] += w * a * b;
        q[o + 4] += w * a * c;
        q[o + 5] += w * b * c;
        q[o + 6] += w * a * d;
        q[o + 7] += w * b * d;
        q[o + 8] += w * c * d;
        q[o + 9] += w * d * d;
    }

    /**
     * The quadric at {@code q[o]} at vertex v's position in pose p, as collapseCost evaluates it.
     */
    private static double denseAt(double[] q, int o, PosePositions positions, int p, int v) {
        double x = positions.x(p, v), y = positions.y(p, v), z = positions.z(p, v);
        return q[o] * x * x
                + q[o + 1] * y * y
                + q[o + 2] * z * z
                + 2
                        * (q[o + 3] * x * y
                                + q[o + 4] * x * z
                                + q[o + 5] * y * z
                                + q[o + 6] * x
                                + q[o + 7] * y
                                + q[o + 8] * z)
                + q[o + 9];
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
