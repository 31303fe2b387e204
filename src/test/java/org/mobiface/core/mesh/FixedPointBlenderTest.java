package org.mobiface.core.mesh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.IntBuffer;
import java.util.Arrays;
import java.util.Collections;
import java.util.Random;
import org.junit.jupiter.api.Test;

class FixedPointBlenderTest {
    /** Radius 1 model units, 12 overlapping targets. */
    private static final MorphMesh UNIT = TestMorphMeshes.sphere(2, 1f, 24, 32, 12, 0.7);

    /** A head-sized model in metres (radius 10 cm) with 25 targets, as many as the default set. */
    private static final MorphMesh METRES = TestMorphMeshes.sphere(3, 0.1f, 24, 32, 25, 0.9);

    @Test
    void agreesWithFloatWithin1e4OfTheDiagonalForRandomWeights() {
        Random rnd = new Random(11);
        for (int trial = 0; trial < 200; trial++) {
            float[] w = FloatBlenderTest.randomWeights(rnd, UNIT.targets().size());
            assertAgrees(UNIT, new FixedPointBlender(UNIT), w, 1e-4);
        }
    }

    @Test
    void agreesWithFloatForNegativeWeights() {
        Random rnd = new Random(21);
        for (int trial = 0; trial < 200; trial++) {
            float[] w = FloatBlenderTest.signedWeights(rnd, UNIT.targets().size());
            assertAgrees(UNIT, new FixedPointBlender(UNIT), w, 1e-4);
        }
        FixedPointBlender metres = new FixedPointBlender(METRES);
        float[] minusOnes = new float[METRES.targets().size()];
        Arrays.fill(minusOnes, -1f);
        assertAgrees(METRES, metres, minusOnes, 1e-4);
        for (int trial = 0; trial < 50; trial++) {
            assertAgrees(
                    METRES, metres, FloatBlenderTest.signedWeights(rnd, minusOnes.length), 1e-4);
        }
    }

    @Test
    void agreesWithFloatWithAllWeightsAtOne() {
        float[] w = new float[UNIT.targets().size()];
        Arrays.fill(w, 1f);
        assertAgrees(UNIT, new FixedPointBlender(UNIT), w, 1e-4);
    }

    @Test
    void aHeadInMetresAgreesEvenWithAllTwentyFiveWeightsAtOne() {
        FixedPointBlender blender = new FixedPointBlender(METRES);
        assertEquals(8, blender.guardBits());
        float[] ones = new float[METRES.targets().size()];
        Arrays.fill(ones, 1f);
        assertAgrees(METRES, blender, ones, 1e-4);
        Random rnd = new Random(12);
        for (int trial = 0; trial < 50; trial++) {
            float[] w = FloatBlenderTest.randomWeights(rnd, METRES.targets().size());
            assertAgrees(METRES, blender, w, 1e-4);
        }
    }

    @Test
    void staysWithinTheDocumentedBound() {
        // The class comment's bound, in steps of 2^-16, per coordinate:
        // 0.5 + 0.5 + 2^-s Σ (1+|w|)/2 + Σ |d|/2.
        FixedPointBlender fixed = new FixedPointBlender(METRES);
        double fine = Math.scalb(1.0, -fixed.guardBits());
        FloatBlender flt = new FloatBlender(METRES);
        int len = METRES.base().vertexCount() * 3;
        int[] fp = new int[len];
        float[] p = new float[len];
        Random rnd = new Random(13);
        for (int trial = 0; trial < 40; trial++) {
            // Half the trials with negative weights too: the bound is in |w|.
            float[] w =
                    trial % 2 == 0
                            ? FloatBlenderTest.randomWeights(rnd, METRES.targets().size())
                            : FloatBlenderTest.signedWeights(rnd, METRES.targets().size());
            if (trial == 0) {
                Arrays.fill(w, 1f);
            }
            if (trial == 1) {
                Arrays.fill(w, -1f);
            }
            fixed.blend(w, fp, null);
            flt.blend(w, p, null);
            double[] bound = new double[len];
            Arrays.fill(bound, 1.0);
            for (int t = 0; t < w.length; t++) {
                MorphTarget mt = METRES.targets().get(t);
                for (int j = 0; j < mt.size(); j++) {
                    for (int c = 0; c < 3; c++) {
                        double d = Math.abs(mt.positionDeltasView()[3 * j + c]);
                        bound[3 * mt.verticesView()[j] + c] +=
                                fine * (1 + Math.abs(w[t])) / 2 + d / 2;
                    }
                }
            }
            for (int i = 0; i < len; i++) {
                double err = Math.abs(fp[i] / 65536.0 - p[i]) * 65536.0;
                // Plus the float blender's own rounding, far below a step at this scale.
                assertTrue(err <= bound[i] + 0.01, "coordinate " + i + ": " + err + " steps");
            }
        }
    }

    /**
     * The class comment's formula computed straightforwardly: vertex by vertex in target order,
     * each product the 64-bit one rounded halves up, the guard bits dropped once at the end. The
     * blender gives the same bits on the default head's master and its 922-triangle level, with 1,
     * 3 and all targets active, for weights in [−1,1] (0, ±1 and steps of 2^−16 among them) and
     * beyond.
     */
    @Test
    void givesTheReferenceBitForBitOnTheDefaultHeadsLevels() throws Exception {
        for (String model : new String[] {"default-head-922", "default-head"}) {
            MorphMesh mesh = org.mobiface.bench.BenchModels.load(model);
            FixedPointBlender blender = new FixedPointBlender(mesh);
            int targets = mesh.targets().size();
            int len = mesh.base().vertexCount() * 3;
            int[] pos = new int[len];
            int[] nrm = new int[len];
            int[] posOnly = new int[len];
            Random rnd = new Random(41);
            for (int active : new int[] {1, 3, targets}) {
                for (int trial = 0; trial < 12; trial++) {
                    float[] w = new float[targets];
                    for (int k = 0; k < active; k++) {
                        int t = active == targets ? k : rnd.nextInt(targets);
                        w[t] = specialOrRandomWeight(rnd, trial == 0 ? k : -1);
                    }
                    blender.blend(w, pos, nrm);
                    blender.blend(w, posOnly, null);
                    String what = model + ", " + active + " active, trial " + trial;
                    int[] p = reference(mesh, w, true, blender.guardBits());
                    assertArrayEquals(p, pos, what);
                    assertArrayEquals(p, posOnly, what);
                    assertArrayEquals(
                            reference(mesh, w, false, blender.normalGuardBits()), nrm, what);
                }
            }
        }
    }

    /**
     * More targets than one 64-bit word of the run cover's masks, on a head-sized model in metres
     * and one of radius 1 (fewer guard bits): still the reference's bits, the single-target frames
     * (one pass adds and drops the guard bits) included.
     */
    @Test
    void givesTheReferenceBitForBitWithSeventyTargets() {
        for (MorphMesh mesh :
                new MorphMesh[] {
                    TestMorphMeshes.sphere(4, 0.1f, 24, 32, 70, 0.5),
                    TestMorphMeshes.sphere(5, 1f, 24, 32, 70, 0.5)
                }) {
            FixedPointBlender blender = new FixedPointBlender(mesh);
            int len = mesh.base().vertexCount() * 3;
            int[] pos = new int[len];
            int[] nrm = new int[len];
            Random rnd = new Random(42);
            for (int trial = 0; trial < 60; trial++) {
                float[] w = new float[70];
                int active = trial % 3 == 0 ? 1 : trial % 3 == 1 ? 3 : 70;
                for (int k = 0; k < active; k++) {
                    w[active == 70 ? k : rnd.nextInt(70)] = specialOrRandomWeight(rnd, -1);
                }
                blender.blend(w, pos, nrm);
                assertArrayEquals(reference(mesh, w, true, blender.guardBits()), pos);
                assertArrayEquals(reference(mesh, w, false, blender.normalGuardBits()), nrm);
            }
        }
    }

    /** Weights where a product's rounding or a loop's choice could go wrong, then random ones. */
    private static float specialOrRandomWeight(Random rnd, int which) {
        float[] special = {
            1f,
            -1f,
            0f,
            1f / 65536f,
            -1f / 65536f,
            0.9f / 65536f,
            1.5f / 65536f,
            3f / 65536f,
            0.5f,
            -0.5f,
            1.25f,
            -7f,
            65535f / 65536f,
            -65535f / 65536f,
            32769f / 65536f
        };
        if (which >= 0 && which < special.length) {
            return special[which];
        }
        switch (rnd.nextInt(6)) {
            case 0:
                return special[rnd.nextInt(special.length)];
            case 1:
                return (rnd.nextInt(9) - 4) / 65536f;
            default:
                return rnd.nextFloat() * 2 - 1;
        }
    }

    private static int[] reference(MorphMesh mesh, float[] w, boolean positions, int bits) {
        float[] base = positions ? mesh.base().positionsView() : mesh.base().normalsView();
        long[] a = new long[base.length];
        for (int i = 0; i < base.length; i++) {
            a[i] = (long) FixedPoint.toFixed(base[i]) << bits;
        }
        float scale = Math.scalb(1f, 16 + bits);
        for (int t = 0; t < mesh.targets().size(); t++) {
            if (!(Math.abs(w[t]) >= 1f / 65536f)) {
                continue;
            }
            long wf = FixedPoint.toFixed(Math.max(-1f, Math.min(1f, w[t])));
            MorphTarget mt = mesh.targets().get(t);
            float[] d = positions ? mt.positionDeltasView() : mt.normalDeltasView();
            for (int j = 0; j < mt.size(); j++) {
                for (int c = 0; c < 3; c++) {
                    long fixed = Math.round(d[3 * j + c] * scale);
                    a[3 * mt.verticesView()[j] + c] += (wf * fixed + 0x8000) >> 16;
                }
            }
        }
        long half = bits == 0 ? 0 : 1L << (bits - 1);
        int[] r = new int[a.length];
        for (int i = 0; i < a.length; i++) {
            r[i] = (int) ((a[i] + half) >> bits);
        }
        return r;
    }

    @Test
    void zeroWeightsGiveTheConvertedBaseExactly() {
        FixedPointBlender blender = new FixedPointBlender(UNIT);
        int len = UNIT.base().vertexCount() * 3;
        int[] pos = new int[len];
        int[] nrm = new int[len];
        blender.blend(new float[UNIT.targets().size()], pos, nrm);
        for (int i = 0; i < len; i++) {
            assertEquals(FixedPoint.toFixed(UNIT.base().positionsView()[i]), pos[i]);
            assertEquals(FixedPoint.toFixed(UNIT.base().normalsView()[i]), nrm[i]);
        }
    }

    @Test
    void sparseTargetsBlendExactlyLikeDenseOnes() {
        FixedPointBlender sparse = new FixedPointBlender(UNIT);
        FixedPointBlender dense = new FixedPointBlender(TestMorphMeshes.densified(UNIT));
        int len = UNIT.base().vertexCount() * 3;
        int[] a = new int[len];
        int[] b = new int[len];
        int[] c = new int[len];
        int[] d = new int[len];
        float[] w = FloatBlenderTest.randomWeights(new Random(14), UNIT.targets().size());
        sparse.blend(w, a, b);
        dense.blend(w, c, d);
        assertArrayEquals(c, a);
        assertArrayEquals(d, b);
    }

    @Test
    void intBuffersGetTheSameValuesFromTheirPositionAndKeepIt() {
        FixedPointBlender blender = new FixedPointBlender(UNIT);
        int len = UNIT.base().vertexCount() * 3;
        int[] pos = new int[len];
        int[] nrm = new int[len];
        float[] w = FloatBlenderTest.randomWeights(new Random(15), UNIT.targets().size());
        blender.blend(w, pos, nrm);
        IntBuffer heap = IntBuffer.allocate(len + 5);
        heap.position(5);
        IntBuffer direct =
                ByteBuffer.allocateDirect(len * 4).order(ByteOrder.nativeOrder()).asIntBuffer();
        blender.blend(w, heap, direct);
        assertEquals(5, heap.position());
        assertEquals(0, direct.position());
        int[] got = new int[len];
        heap.get(got);
        assertArrayEquals(pos, got);
        direct.get(got);
        assertArrayEquals(nrm, got);
    }

    @Test
    void weightsAreClampedToPlusMinusOne() {
        FixedPointBlender blender = new FixedPointBlender(UNIT);
        int len = UNIT.base().vertexCount() * 3;
        int[] a = new int[len];
        int[] b = new int[len];
        float[] w = new float[UNIT.targets().size()];
        Arrays.fill(w, 7f);
        blender.blend(w, a, null);
        Arrays.fill(w, 1f);
        blender.blend(w, b, null);
        assertArrayEquals(b, a);
    }

    @Test
    void rejectsAModelThatCouldOverflow() {
        Mesh big =
                new Mesh(
                        new float[] {40000f, 0f, 0f},
                        new float[] {1f, 0f, 0f},
                        new float[] {0f, 0f},
                        Collections.<MeshPart>emptyList(),
                        Collections.<Material>emptyList(),
                        Collections.<TextureImage>emptyList());
        MorphMesh m =
                new MorphMesh(
                        big,
                        Collections.<MorphTarget>emptyList(),
                        Collections.<FeaturePoint>emptyList());
        assertThrows(IllegalArgumentException.class, () -> new FixedPointBlender(m));
    }

    @Test
    void blendingAllocatesNothing() {
        FixedPointBlender blender = new FixedPointBlender(UNIT, 5);
        int len = UNIT.base().vertexCount() * 3;
        int[] pos = new int[len];
        int[] nrm = new int[len];
        IntBuffer bp =
                ByteBuffer.allocateDirect(len * 4).order(ByteOrder.nativeOrder()).asIntBuffer();
        IntBuffer bn = IntBuffer.allocate(len);
        float[] w = FloatBlenderTest.randomWeights(new Random(16), UNIT.targets().size());
        Runnable frames =
                () -> {
                    for (int i = 0; i < 3000; i++) {
                        blender.blend(w, pos, nrm);
                        blender.blend(w, bp, bn);
                    }
                };
        frames.run(); // warm up
        long bytes = AllocationMeter.bytesAllocatedBy(frames);
        assertTrue(bytes < 1024, "allocated " + bytes + " bytes in 6000 blends");
    }

    private static void assertAgrees(
            MorphMesh m, FixedPointBlender fixed, float[] w, double fractionOfDiagonal) {
        int len = m.base().vertexCount() * 3;
        float[] p = new float[len];
        float[] n = new float[len];
        int[] fp = new int[len];
        int[] fn = new int[len];
        new FloatBlender(m).blend(w, p, n);
        fixed.blend(w, fp, fn);
        double tol = fractionOfDiagonal * m.base().boundsDiagonal();
        for (int i = 0; i < len; i++) {
            assertEquals(p[i], FixedPoint.toFloat(fp[i]), tol, "position " + i);
            assertEquals(n[i], FixedPoint.toFloat(fn[i]), 1e-4, "normal " + i);
        }
    }
}
