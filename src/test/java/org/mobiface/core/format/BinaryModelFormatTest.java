package org.mobiface.core.format;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Random;
import java.util.zip.CRC32;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.TestMorphMeshes;
import org.mobiface.core.mesh.TextureImage;

class BinaryModelFormatTest {
    private static final MorphMesh SPHERE = TestMorphMeshes.sphere(21, 0.1f, 12, 16, 8, 0.8);

    @Test
    void roundTripKeepsTopologyExactlyAndGeometryWithinTheQuantisationBound() throws IOException {
        MorphMesh back = roundTrip(SPHERE);
        Mesh a = SPHERE.base();
        Mesh b = back.base();
        assertEquals(a.vertexCount(), b.vertexCount());
        assertEquals(a.parts().size(), b.parts().size());
        for (int i = 0; i < a.parts().size(); i++) {
            assertEquals(a.parts().get(i).name(), b.parts().get(i).name());
            assertEquals(a.parts().get(i).material(), b.parts().get(i).material());
            assertArrayEquals(a.parts().get(i).indices(), b.parts().get(i).indices());
        }
        assertEquals(
                new ArrayList<>(a.materials().keySet()), new ArrayList<>(b.materials().keySet()));
        for (Material m : a.materials().values()) {
            Material n = b.materials().get(m.name());
            assertArrayEquals(m.diffuse(), n.diffuse());
            assertArrayEquals(m.specular(), n.specular());
            assertEquals(m.shininess(), n.shininess());
            assertEquals(m.texture(), n.texture());
            assertEquals(m.doubleSided(), n.doubleSided());
        }
        assertEquals(
                new ArrayList<>(a.textures().keySet()), new ArrayList<>(b.textures().keySet()));
        for (TextureImage t : a.textures().values()) {
            TextureImage u = b.textures().get(t.name());
            assertEquals(t.width(), u.width());
            assertEquals(t.height(), u.height());
            assertArrayEquals(t.pixels(), u.pixels());
        }
        assertEquals(
                new ArrayList<>(SPHERE.featurePoints().keySet()),
                new ArrayList<>(back.featurePoints().keySet()));
        for (FeaturePoint p : SPHERE.featurePoints().values()) {
            assertEquals(p.vertex(), back.featurePoints().get(p.id()).vertex());
        }

        float[] box = a.bounds();
        float[] pa = a.positionsView();
        float[] pb = b.positionsView();
        for (int i = 0; i < pa.length; i++) {
            double extent = box[3 + i % 3] - box[i % 3];
            assertEquals(pa[i], pb[i], extent / 131070 + 1e-6 * extent, "position " + i);
        }
        float[] na = a.normalsView();
        float[] nb = b.normalsView();
        for (int v = 0; v < na.length / 3; v++) {
            double dx = na[3 * v] - nb[3 * v];
            double dy = na[3 * v + 1] - nb[3 * v + 1];
            double dz = na[3 * v + 2] - nb[3 * v + 2];
            assertTrue(Math.sqrt(dx * dx + dy * dy + dz * dz) <= 7e-5, "normal " + v);
        }
        float[] ua = a.texCoordsView();
        float[] ub = b.texCoordsView();
        for (int i = 0; i < ua.length; i++) {
            assertEquals(ua[i], ub[i], 1.0 / 131070 + 1e-7, "texcoord " + i); // range is [0,1]
        }
        assertEquals(SPHERE.targets().size(), back.targets().size());
        for (int t = 0; t < SPHERE.targets().size(); t++) {
            MorphTarget x = SPHERE.targets().get(t);
            MorphTarget y = back.targets().get(t);
            assertEquals(x.name(), y.name());
            assertArrayEquals(x.verticesView(), y.verticesView());
            assertDeltasWithinBound(x.positionDeltasView(), y.positionDeltasView());
            assertDeltasWithinBound(x.normalDeltasView(), y.normalDeltasView());
        }
    }

    @Test
    void writingIsDeterministicAndMemoryBytesIsTheFileSize() throws IOException {
        byte[] one = bytes(SPHERE);
        byte[] two = bytes(SPHERE);
        assertArrayEquals(one, two);
        assertEquals(one.length, BinaryModelFormat.memoryBytes(SPHERE));
        Mesh b = SPHERE.base();
        long dense =
                (1L + SPHERE.targets().size()) * b.vertexCount() * 32L + 4L * 3 * b.triangleCount();
        for (TextureImage t : b.textures().values()) {
            dense += 4L * t.width() * t.height();
        }
        assertEquals(dense, BinaryModelFormat.denseFloatBytes(SPHERE));
        assertTrue(BinaryModelFormat.memoryBytes(SPHERE) * 3 < dense);
    }

    @Test
    void wideIndicesAboveSixtyFiveThousandVertices() throws IOException {
        MorphMesh big = TestMorphMeshes.sphere(22, 1f, 256, 256, 2, 0.2);
        assertTrue(big.base().vertexCount() > 65536);
        MorphMesh back = roundTrip(big);
        for (int i = 0; i < big.base().parts().size(); i++) {
            assertArrayEquals(
                    big.base().parts().get(i).indices(), back.base().parts().get(i).indices());
        }
    }

    @Test
    void flatTexturesRunLengthCodeAndNoisyOnesStayRawBothExact() throws IOException {
        int[] flat = new int[64 * 64];
        Arrays.fill(flat, 0xFF806040);
        flat[100] = 0x12345678;
        int[] noisy = new int[64 * 64];
        Random rnd = new Random(5);
        for (int i = 0; i < noisy.length; i++) {
            noisy[i] = rnd.nextInt();
        }
        MorphMesh withFlat = tiny(new TextureImage("t", 64, 64, flat));
        MorphMesh withNoise = tiny(new TextureImage("t", 64, 64, noisy));
        assertTrue(bytes(withFlat).length < 1000);
        assertTrue(bytes(withNoise).length > 64 * 64 * 4);
        assertArrayEquals(flat, roundTrip(withFlat).base().textures().get("t").pixels());
        assertArrayEquals(noisy, roundTrip(withNoise).base().textures().get("t").pixels());
    }

    // ----------------------------------------------------------- corruption, field by field

    /** Offsets of the fields of {@link #tiny} (docs/binary-format.md); the test checks the size. */
    private static final int TEX_COUNT = 12;

    private static final int TEX_NAME = 14;
    private static final int TEX_WIDTH = 17;
    private static final int TEX_ENCODING = 21;
    private static final int TEX_LENGTH = 22;
    private static final int SHININESS = 63;
    private static final int VERTEX_COUNT = 68;
    private static final int BBOX = 72;
    private static final int PART_MATERIAL = 159;
    private static final int INDICES = 165;
    private static final int TARGET_COUNT = 171;
    private static final int TARGET_GAPS = 180;
    private static final int POS_SCALES = 182;
    private static final int FP_COUNT = 230;
    private static final int FP_VERTEX = 237;
    private static final int TOTAL = 245;

    @Test
    void theTinyModelHasTheDocumentedLayout() throws IOException {
        byte[] f = bytes(tiny(new TextureImage("x", 1, 1, new int[] {0xFF00FF00})));
        assertEquals(TOTAL, f.length);
        assertEquals(1, u16(f, TEX_COUNT));
        assertEquals(3, u32(f, VERTEX_COUNT));
        assertEquals(1, u16(f, TARGET_COUNT));
        assertEquals(1, u16(f, FP_COUNT));
        assertEquals(1, f[TARGET_GAPS]); // vertex 1: gap 1 after "−1"
        assertEquals(0, f[TARGET_GAPS + 1]); // vertex 2 right after
    }

    /**
     * Version 2 adds one sidedness byte after each material's texture field; a model whose
     * materials are all double-sided is still written as version 1, byte for byte as before.
     */
    @Test
    void singleSidedMaterialsTakeVersionTwoAndAllDoubleSidedStaysVersionOne() throws IOException {
        TextureImage texel = new TextureImage("x", 1, 1, new int[] {0xFF00FF00});
        byte[] v1 = bytes(tiny(texel));
        assertEquals(1, u16(v1, 4));
        assertTrue(roundTrip(tiny(texel)).base().materials().get("m").doubleSided());

        MorphMesh single = tiny(texel).withDoubleSided(false);
        byte[] v2 = bytes(single);
        assertEquals(2, u16(v2, 4));
        assertEquals(TOTAL + 1, v2.length);
        int sides = SHININESS + 5; // after shininess (4) and the texture flag (1)
        assertEquals(0, v2[sides]);
        assertEquals(
                Arrays.toString(Arrays.copyOfRange(v1, 12 + 4, sides)),
                Arrays.toString(Arrays.copyOfRange(v2, 12 + 4, sides)));
        assertFalse(roundTrip(single).base().materials().get("m").doubleSided());
        assertEquals(v2.length, BinaryModelFormat.memoryBytes(single));

        expect(patch(v2, sides, 2, true), "byte " + sides, "sidedness is 2");
    }

    @Test
    void eachCorruptionGivesOneCleanLineNamingTheByte() throws IOException {
        byte[] good = bytes(tiny(new TextureImage("x", 1, 1, new int[] {0xFF00FF00})));
        expect(patch(good, 0, 'X', false), "byte 0", "magic");
        expect(patch16(good, 4, 3, false), "byte 4", "unsupported version 3");
        expect(patch16(good, 4, 0, false), "byte 4", "unsupported version 0");
        expect(patch16(good, 6, 1, false), "byte 6", "flags");
        expect(patch32(good, 8, 0x7FFFFFFF, false), "byte 8", "exceeds the limit");
        expect(patch32(good, 8, 1_000_000, false), "byte " + TOTAL, "truncated");
        expect(Arrays.copyOf(good, 100), "byte 100", "truncated");
        expect(Arrays.copyOf(good, 5), "byte 4", "truncated");
        expect(new byte[0], "byte 0", "magic");
        expect(Arrays.copyOf(good, TOTAL + 1), "byte " + TOTAL, "after the checksum");
        expect(patch(good, 100, 0x55, false), "byte " + (TOTAL - 4), "checksum mismatch");
        // The rest lie consistently: the checksum is recomputed, so the parser must catch them.
        expect(patch16(good, TEX_WIDTH, 4096, true), "byte " + TEX_WIDTH, "1..2048");
        expect(patch(good, TEX_ENCODING, 7, true), "byte " + TEX_ENCODING, "unknown encoding");
        expect(patch32(good, TEX_LENGTH, 8, true), "byte " + TEX_LENGTH, "expected 4");
        expect(patch(good, TEX_NAME + 2, 0xFF, true), "byte " + TEX_NAME, "UTF-8");
        expect(patch32(good, SHININESS, 0x7F800000, true), "byte " + SHININESS, "finite");
        expect(patch32(good, BBOX, 0x7FC00000, true), "byte " + BBOX, "finite");
        expect(patch32(good, BBOX, Float.floatToIntBits(5f), true), "byte " + BBOX, "above max");
        expect(patch32(good, VERTEX_COUNT, 1000, true), "byte " + VERTEX_COUNT, "needs at least");
        expect(patch32(good, VERTEX_COUNT, -1, true), "byte " + VERTEX_COUNT, "exceeds the limit");
        expect(patch16(good, PART_MATERIAL, 3, true), "byte " + PART_MATERIAL, "material 3 of 1");
        expect(patch16(good, INDICES + 2, 7, true), "byte " + (INDICES + 2), "index 7 outside");
        expect(patch16(good, TARGET_COUNT, 2, true), "byte ", "target 1");
        expect(patch(good, TARGET_GAPS + 1, 4, true), "byte " + (TARGET_GAPS + 1), "vertex 6 of 3");
        expect(patch(good, TARGET_GAPS, 0x80, true), "byte ", "target 0");
        expect(
                patch32(good, POS_SCALES, Float.floatToIntBits(-1f), true),
                "byte " + POS_SCALES,
                "negative");
        expect(patch16(good, FP_COUNT, 0xFFFF, true), "byte " + FP_COUNT, "exceeds the limit");
        expect(patch32(good, FP_VERTEX, 3, true), "byte " + FP_VERTEX, "vertex 3 of 3");
        // A payload one byte longer than its sections.
        byte[] longer = Arrays.copyOf(good, TOTAL + 1);
        longer[TOTAL] = longer[TOTAL - 1];
        System.arraycopy(good, TOTAL - 4, longer, TOTAL - 3, 4);
        longer[TOTAL - 4] = 0;
        writeU32(longer, 8, TOTAL - 16 + 1);
        fixCrc(longer);
        expect(longer, "byte " + (TOTAL - 4), "left over");
    }

    @Test
    void fuzzedFilesOnlyEverFailCleanly() throws IOException {
        byte[] good = bytes(TestMorphMeshes.sphere(23, 0.1f, 6, 8, 4, 0.9));
        assertTimeoutPreemptively(
                Duration.ofMinutes(2), // a hang guard, not a timing
                () -> {
                    Random rnd = new Random(99);
                    for (int trial = 0; trial < 3000; trial++) {
                        byte[] f = good.clone();
                        int mode = rnd.nextInt(4);
                        if (mode == 0) {
                            f = Arrays.copyOf(f, rnd.nextInt(f.length));
                        } else {
                            int flips = 1 + rnd.nextInt(6);
                            for (int k = 0; k < flips; k++) {
                                int at = rnd.nextInt(f.length);
                                f[at] =
                                        rnd.nextBoolean()
                                                ? (byte) rnd.nextInt()
                                                : (byte) (f[at] ^ (1 << rnd.nextInt(8)));
                            }
                            if (mode >= 2) {
                                fixCrc(f); // make the parser, not the checksum, meet the damage
                            }
                        }
                        try {
                            BinaryModelFormat.read("fuzz.mfm", new ByteArrayInputStream(f));
                        } catch (InvalidInputException e) {
                            assertTrue(e.getMessage().startsWith("fuzz.mfm: "), e.getMessage());
                            assertFalse(e.getMessage().contains("\n"));
                        } catch (Throwable t) {
                            fail("trial " + trial + " threw " + t, t);
                        }
                    }
                });
    }

    @Test
    void theWriterRefusesWhatTheFormatCannotHold() {
        Mesh nan =
                new Mesh(
                        new float[] {Float.NaN, 0, 0},
                        new float[] {0, 0, 1},
                        new float[] {0, 0},
                        Collections.<MeshPart>emptyList(),
                        Collections.<Material>emptyList(),
                        Collections.<TextureImage>emptyList());
        MorphMesh m =
                new MorphMesh(
                        nan,
                        Collections.<MorphTarget>emptyList(),
                        Collections.<FeaturePoint>emptyList());
        assertThrows(
                IllegalArgumentException.class,
                () -> BinaryModelFormat.write(m, new ByteArrayOutputStream()));
    }

    // ----------------------------------------------------------- helpers

    /**
     * 3 vertices, one triangle, one 1-texel texture, a material without it, one target, one point.
     */
    private static MorphMesh tiny(TextureImage texture) {
        List<MeshPart> parts = new ArrayList<>();
        parts.add(new MeshPart("p", "m", new int[] {0, 1, 2}));
        List<Material> mats = new ArrayList<>();
        mats.add(
                new Material("m", new float[] {1, 0.5f, 0.25f, 1}, new float[] {0, 0, 0}, 8, null));
        List<TextureImage> tex = new ArrayList<>();
        tex.add(texture);
        Mesh base =
                new Mesh(
                        new float[] {0, 0, 0, 1, 0, 0, 0, 1, 0},
                        new float[] {0, 0, 1, 0, 0, 1, 0, 0, 1},
                        new float[] {0, 0, 1, 0, 0, 1},
                        parts,
                        mats,
                        tex);
        List<MorphTarget> targets = new ArrayList<>();
        targets.add(
                new MorphTarget(
                        "t",
                        new int[] {1, 2},
                        new float[] {0.1f, 0, 0, 0, 0.2f, 0},
                        new float[] {0, 0, 0, 0, 0, 0}));
        List<FeaturePoint> fps = new ArrayList<>();
        fps.add(new FeaturePoint("2.1", 0));
        return new MorphMesh(base, targets, fps);
    }

    private static void assertDeltasWithinBound(float[] a, float[] b) {
        float[] scale = new float[3];
        for (int i = 0; i < a.length; i++) {
            scale[i % 3] = Math.max(scale[i % 3], Math.abs(a[i]));
        }
        for (int i = 0; i < a.length; i++) {
            double s = scale[i % 3];
            assertEquals(a[i], b[i], s / 65534 + 1e-7 * s, "delta " + i);
        }
    }

    private static void expect(byte[] file, String where, String what) {
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () -> BinaryModelFormat.read("m.mfm", new ByteArrayInputStream(file)));
        String msg = e.getMessage();
        assertTrue(msg.startsWith("m.mfm: " + where), msg);
        assertTrue(msg.contains(what), msg);
        assertNull(e.getCause(), "no cause for a located problem: " + msg);
    }

    private static byte[] patch(byte[] good, int at, int value, boolean fixCrc) {
        byte[] f = good.clone();
        f[at] = (byte) value;
        if (fixCrc) {
            fixCrc(f);
        }
        return f;
    }

    private static byte[] patch16(byte[] good, int at, int value, boolean fixCrc) {
        byte[] f = good.clone();
        f[at] = (byte) (value >> 8);
        f[at + 1] = (byte) value;
        if (fixCrc) {
            fixCrc(f);
        }
        return f;
    }

    private static byte[] patch32(byte[] good, int at, int value, boolean fixCrc) {
        byte[] f = good.clone();
        writeU32(f, at, value);
        if (fixCrc) {
            fixCrc(f);
        }
        return f;
    }

    private static void writeU32(byte[] f, int at, int value) {
        f[at] = (byte) (value >> 24);
        f[at + 1] = (byte) (value >> 16);
        f[at + 2] = (byte) (value >> 8);
        f[at + 3] = (byte) value;
    }

    private static void fixCrc(byte[] f) {
        if (f.length < 4) {
            return;
        }
        CRC32 crc = new CRC32();
        crc.update(f, 0, f.length - 4);
        writeU32(f, f.length - 4, (int) crc.getValue());
    }

    private static int u16(byte[] f, int at) {
        return ((f[at] & 0xFF) << 8) | (f[at + 1] & 0xFF);
    }

    private static long u32(byte[] f, int at) {
        return ((long) u16(f, at) << 16) | u16(f, at + 2);
    }

    private static byte[] bytes(MorphMesh m) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        BinaryModelFormat.write(m, out);
        return out.toByteArray();
    }

    private static MorphMesh roundTrip(MorphMesh m) throws IOException {
        return BinaryModelFormat.read("round-trip.mfm", new ByteArrayInputStream(bytes(m)));
    }
}
