package org.mobiface.core.mesh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class FloatBlenderTest {
    private static final MorphMesh MESH = TestMorphMeshes.sphere(1, 1f, 24, 32, 12, 0.6);

    @Test
    void matchesEquation3ComputedDenselyOverAbsoluteTargets() {
        matchesTheReference(new Random(7), false);
    }

    /** Weights in [-1, 1]: a negative weight pushes the face the other way (the identity holds). */
    @Test
    void negativeWeightsMatchEquation3Too() {
        matchesTheReference(new Random(17), true);
    }

    private static void matchesTheReference(Random rnd, boolean signed) {
        float[][] posTargets = TestMorphMeshes.absoluteTargets(MESH, true);
        float[][] nrmTargets = TestMorphMeshes.absoluteTargets(MESH, false);
        float[] m0 = MESH.base().positionsView();
        float[] n0 = MESH.base().normalsView();
        FloatBlender blender = new FloatBlender(MESH);
        float[] pos = new float[m0.length];
        float[] nrm = new float[n0.length];
        double tol = 1e-5 * MESH.base().boundsDiagonal();
        for (int trial = 0; trial < 50; trial++) {
            float[] w =
                    signed
                            ? signedWeights(rnd, MESH.targets().size())
                            : randomWeights(rnd, MESH.targets().size());
            blender.blend(w, pos, nrm);
            for (int i = 0; i < m0.length; i++) {
                // R = M0 + Σ w_i (M_i − M0), naive and dense, in double.
                double r = m0[i];
                double s = n0[i];
                for (int t = 0; t < w.length; t++) {
                    r += w[t] * ((double) posTargets[t][i] - m0[i]);
                    s += w[t] * ((double) nrmTargets[t][i] - n0[i]);
                }
                assertEquals(r, pos[i], tol, "position float " + i);
                assertEquals(s, nrm[i], 1e-5, "normal float " + i);
            }
        }
    }

    @Test
    void sparseTargetsBlendExactlyLikeDenseOnes() {
        MorphMesh dense = TestMorphMeshes.densified(MESH);
        FloatBlender sparseBlender = new FloatBlender(MESH);
        FloatBlender denseBlender = new FloatBlender(dense);
        int len = MESH.base().vertexCount() * 3;
        float[] p1 = new float[len];
        float[] n1 = new float[len];
        float[] p2 = new float[len];
        float[] n2 = new float[len];
        Random rnd = new Random(8);
        for (int trial = 0; trial < 20; trial++) {
            float[] w = randomWeights(rnd, MESH.targets().size());
            sparseBlender.blend(w, p1, n1);
            denseBlender.blend(w, p2, n2);
            // Dense adds w·0 where sparse adds nothing: equal values (delta 0 treats −0 == +0).
            assertArrayEquals(p2, p1, 0f);
            assertArrayEquals(n2, n1, 0f);
        }
    }

    /**
     * The blender walks each target's runs of consecutive vertices (SparseTargets); the result is
     * bit for bit the vertex-by-vertex sum in target order, with and without normals.
     */
    @Test
    void runsBlendBitForBitLikeTheVertexByVertexSum() {
        FloatBlender blender = new FloatBlender(MESH);
        int len = MESH.base().vertexCount() * 3;
        float[] pos = new float[len];
        float[] nrm = new float[len];
        float[] posOnly = new float[len];
        Random rnd = new Random(12);
        for (int trial = 0; trial < 30; trial++) {
            float[] w = signedWeights(rnd, MESH.targets().size());
            blender.blend(w, pos, nrm);
            blender.blend(w, posOnly, null);
            float[] p = vertexByVertex(MESH, w, true);
            float[] n = vertexByVertex(MESH, w, false);
            assertArrayEquals(p, pos); // no delta: bit for bit (floatToIntBits)
            assertArrayEquals(n, nrm);
            assertArrayEquals(p, posOnly);
        }
    }

    /** The reference: base plus each applied target's w·delta, vertex by vertex, target order. */
    static float[] vertexByVertex(MorphMesh mesh, float[] w, boolean positions) {
        float[] out = (positions ? mesh.base().positionsView() : mesh.base().normalsView()).clone();
        for (int t = 0; t < mesh.targets().size(); t++) {
            if (!(Math.abs(w[t]) >= 1f / 65536f)) {
                continue;
            }
            MorphTarget mt = mesh.targets().get(t);
            int[] v = mt.verticesView();
            float[] d = positions ? mt.positionDeltasView() : mt.normalDeltasView();
            for (int j = 0; j < v.length; j++) {
                for (int c = 0; c < 3; c++) {
                    out[3 * v[j] + c] += w[t] * d[3 * j + c];
                }
            }
        }
        return out;
    }

    /**
     * The handset levels' targets move short runs a few vertices apart, and the blender bridges
     * those gaps (adding w·0 there); on the default head's 922-triangle level and its master the
     * blend is still bit for bit the vertex-by-vertex sum.
     */
    @Test
    void bridgedGapsGiveTheVertexByVertexSumOnTheDefaultHeadsLevels() throws Exception {
        for (String model : new String[] {"default-head-922", "default-head"}) {
            MorphMesh mesh = org.mobiface.bench.BenchModels.load(model);
            FloatBlender blender = new FloatBlender(mesh);
            int len = mesh.base().vertexCount() * 3;
            float[] pos = new float[len];
            float[] nrm = new float[len];
            Random rnd = new Random(31);
            for (int trial = 0; trial < 10; trial++) {
                float[] w = signedWeights(rnd, mesh.targets().size());
                blender.blend(w, pos, nrm);
                assertArrayEquals(vertexByVertex(mesh, w, true), pos, model);
                assertArrayEquals(vertexByVertex(mesh, w, false), nrm, model);
            }
        }
    }

    /**
     * What bridging a gap could change and must not: a -0.0 the gap starts with (−0.0 + 0.0 is
     * +0.0), and a vertex in the gap under a weight that is not finite (∞·0 is NaN).
     */
    @Test
    void aBridgedGapKeepsNegativeZeroAndIgnoresNonFiniteWeights() {
        // Six vertices; the target moves 0, 1, 3 and 5: gaps at 2 (x is -0.0, kept apart) and at 4
        // (bridged).
        float[] pos = {0, 0, 0, 1, 0, 0, -0f, 1, 0, 2, 1, 0, 3, 0, 0, 4, 1, 0};
        float[] nrm = new float[18];
        for (int v = 0; v < 6; v++) {
            nrm[3 * v + 2] = 1;
        }
        java.util.List<MeshPart> parts = new java.util.ArrayList<>();
        parts.add(new MeshPart("skin", "m", new int[] {0, 1, 2, 3, 4, 5}));
        java.util.List<Material> materials = new java.util.ArrayList<>();
        materials.add(new Material("m", new float[] {1, 1, 1, 1}, new float[3], 1f, null));
        Mesh base =
                new Mesh(pos, nrm, new float[12], parts, materials, new java.util.ArrayList<>());
        int[] moved = {0, 1, 3, 5};
        float[] d = new float[12];
        java.util.Arrays.fill(d, 0.25f);
        java.util.List<MorphTarget> targets = new java.util.ArrayList<>();
        targets.add(new MorphTarget("t", moved, d, d.clone()));
        MorphMesh mesh = new MorphMesh(base, targets, new java.util.ArrayList<>());
        FloatBlender blender = new FloatBlender(mesh);
        float[] p = new float[18];
        float[] n = new float[18];
        for (float w :
                new float[] {
                    0.5f, -0.5f, Float.POSITIVE_INFINITY, Float.NEGATIVE_INFINITY, Float.NaN
                }) {
            blender.blend(new float[] {w}, p, n);
            for (int c = 0; c < 3; c++) {
                assertEquals(
                        Float.floatToRawIntBits(pos[6 + c]),
                        Float.floatToRawIntBits(p[6 + c]),
                        "vertex 2 under " + w);
                assertEquals(
                        Float.floatToRawIntBits(pos[12 + c]),
                        Float.floatToRawIntBits(p[12 + c]),
                        "vertex 4 under " + w);
                assertEquals(
                        Float.floatToRawIntBits(nrm[12 + c]),
                        Float.floatToRawIntBits(n[12 + c]),
                        "normal 4 under " + w);
            }
        }
    }

    @Test
    void zeroWeightsGiveTheBaseExactly() {
        FloatBlender blender = new FloatBlender(MESH);
        int len = MESH.base().vertexCount() * 3;
        float[] pos = new float[len];
        float[] nrm = new float[len];
        blender.blend(new float[MESH.targets().size()], pos, nrm);
        assertArrayEquals(MESH.base().positionsView(), pos);
        assertArrayEquals(MESH.base().normalsView(), nrm);
    }

    @Test
    void weightsBelowEpsilonAreSkipped() {
        FloatBlender blender = new FloatBlender(MESH);
        float[] w = new float[MESH.targets().size()];
        java.util.Arrays.fill(w, 0.9f / 65536f);
        w[0] = Float.NaN;
        float[] pos = new float[MESH.base().vertexCount() * 3];
        blender.blend(w, pos, null);
        assertArrayEquals(MESH.base().positionsView(), pos);
    }

    @Test
    void aCapKeepsTheLargestWeightsOnly() {
        FloatBlender capped = new FloatBlender(MESH, 2);
        FloatBlender full = new FloatBlender(MESH);
        int len = MESH.base().vertexCount() * 3;
        float[] a = new float[len];
        float[] b = new float[len];
        float[] w = new float[MESH.targets().size()];
        w[1] = 0.2f;
        w[3] = 0.7f;
        w[5] = 0.1f;
        w[8] = 0.5f;
        capped.blend(w, a, null);
        float[] top2 = new float[w.length];
        top2[3] = 0.7f;
        top2[8] = 0.5f;
        full.blend(top2, b, null);
        assertArrayEquals(b, a);
    }

    @Test
    void blendingAllocatesNothing() {
        FloatBlender blender = new FloatBlender(MESH, 4);
        int len = MESH.base().vertexCount() * 3;
        float[] pos = new float[len];
        float[] nrm = new float[len];
        float[] w = randomWeights(new Random(9), MESH.targets().size());
        for (int i = 0; i < 2000; i++) {
            blender.blend(w, pos, nrm); // warm up: let the JIT settle
        }
        long bytes =
                AllocationMeter.bytesAllocatedBy(
                        () -> {
                            for (int i = 0; i < 5000; i++) {
                                blender.blend(w, pos, nrm);
                            }
                        });
        assertTrue(bytes < 1024, "allocated " + bytes + " bytes in 5000 blends");
    }

    /** Weights in [-1, 1], a quarter of them 0, at least one negative. */
    static float[] signedWeights(Random rnd, int n) {
        float[] w = new float[n];
        for (int i = 0; i < n; i++) {
            w[i] = rnd.nextInt(4) == 0 ? 0f : rnd.nextFloat() * 2 - 1;
        }
        w[rnd.nextInt(n)] = -rnd.nextFloat();
        return w;
    }

    static float[] randomWeights(Random rnd, int n) {
        float[] w = new float[n];
        for (int i = 0; i < n; i++) {
            w[i] = rnd.nextInt(4) == 0 ? 0f : rnd.nextFloat();
        }
        return w;
    }

    @Test
    void aBlendOfSomeVerticesGivesTheFullBlendsNumbersThereAndTheBaseElsewhere() {
        int[] some = {5, 17, 3, 200};
        FloatBlender full = new FloatBlender(MESH);
        FloatBlender part = FloatBlender.ofVertices(MESH, some);
        float[] m0 = MESH.base().positionsView();
        float[] all = new float[m0.length];
        float[] few = new float[m0.length];
        Random rnd = new Random(3);
        for (int trial = 0; trial < 50; trial++) {
            float[] w = randomWeights(rnd, MESH.targets().size());
            w[trial % w.length] = 1f / 131072f; // below the 2^-16 skip: both leave it out
            full.blend(w, all, null);
            part.blend(w, few, null);
            java.util.Arrays.sort(some);
            for (int v = 0; v < m0.length / 3; v++) {
                boolean listed = java.util.Arrays.binarySearch(some, v) >= 0;
                for (int k = 0; k < 3; k++) {
                    // Exactly equal: the same terms added in the same order.
                    assertEquals(listed ? all[3 * v + k] : m0[3 * v + k], few[3 * v + k], 0f);
                }
            }
        }
    }
}
