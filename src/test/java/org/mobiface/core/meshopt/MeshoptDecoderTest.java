package org.mobiface.core.meshopt;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.Arrays;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;

/**
 * The pure-Java decoder against meshoptimizer's own encoder (and native decoder), on random data of
 * every shape the codecs care about, and against every truncation and byte flip of a stream.
 */
class MeshoptDecoderTest {
    private static MeshoptStream stream(byte[] b) {
        return new MeshoptStream(b, 0, b.length, "test.glb", "/bufferViews/0");
    }

    /**
     * Byte data with smooth, noisy, constant and random byte positions, so every delta mode occurs.
     */
    private static byte[] attributes(Random r, int count, int stride) {
        byte[] b = new byte[count * stride];
        int[] walk = new int[stride];
        int[] step = new int[stride];
        for (int k = 0; k < stride; k++) {
            step[k] = new int[] {0, 1, 3, 9, 40, 256}[r.nextInt(6)];
            walk[k] = r.nextInt(256);
        }
        for (int i = 0; i < count; i++) {
            for (int k = 0; k < stride; k++) {
                if (step[k] == 256) {
                    walk[k] = r.nextInt(256);
                } else if (step[k] > 0) {
                    walk[k] += r.nextInt(2 * step[k] + 1) - step[k];
                }
                if (r.nextInt(200) == 0) {
                    walk[k] += r.nextInt(256); // an outlier: sentinel escapes
                }
                b[i * stride + k] = (byte) walk[k];
            }
        }
        return b;
    }

    @Test
    void attributesRoundTripThroughMeshoptimizersEncoder() {
        Random r = new Random(1);
        int[] strides = {4, 8, 12, 16, 20, 32, 64, 128, 252, 256};
        int[] counts = {1, 2, 15, 16, 17, 255, 256, 257, 1000, 4099};
        int cases = 0;
        for (int stride : strides) {
            for (int count : counts) {
                byte[] data = attributes(r, count, stride);
                byte[] enc = NativeMeshopt.encodeVertices(data, count, stride);
                byte[] ours = MeshoptDecoder.decodeVertices(count, stride, stream(enc));
                assertArrayEquals(data, ours, "stride " + stride + " count " + count);
                cases++;
            }
        }
        assertEquals(100, cases);
    }

    /** The triangles of a w × h vertex grid in scan order, two per cell (edge reuse). */
    static int[] grid(int w, int h) {
        int[] t = new int[6 * (w - 1) * (h - 1)];
        int k = 0;
        for (int y = 0; y + 1 < h; y++) {
            for (int x = 0; x + 1 < w; x++) {
                int a = y * w + x, b = a + 1, c = a + w, d = c + 1;
                t[k++] = a;
                t[k++] = c;
                t[k++] = b;
                t[k++] = b;
                t[k++] = c;
                t[k++] = d;
            }
        }
        return t;
    }

    /** Triangles of a grid in scan order (edge reuse), then shuffled, then random. */
    private static int[] triangles(Random r, int kind, int w, int h) {
        int n = 2 * (w - 1) * (h - 1);
        int[] t = grid(w, h);
        if (kind >= 1) {
            for (int i = n - 1; i > 0; i--) {
                int j = r.nextInt(i + 1);
                for (int c = 0; c < 3; c++) {
                    int s = t[3 * i + c];
                    t[3 * i + c] = t[3 * j + c];
                    t[3 * j + c] = s;
                }
            }
        }
        if (kind == 2) {
            for (int i = 0; i < t.length; i += 3) {
                t[i] = r.nextInt(w * h);
                do {
                    t[i + 1] = r.nextInt(w * h);
                } while (t[i + 1] == t[i]);
                do {
                    t[i + 2] = r.nextInt(w * h);
                } while (t[i + 2] == t[i] || t[i + 2] == t[i + 1]);
            }
        }
        return t;
    }

    private static int[] ints(byte[] b, int size) {
        ByteBuffer bb = ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN);
        int[] out = new int[b.length / size];
        for (int i = 0; i < out.length; i++) {
            out[i] = size == 2 ? bb.getShort() & 0xFFFF : bb.getInt();
        }
        return out;
    }

    /** meshoptimizer may rotate a triangle's corners; compare triangles as rotations. */
    private static void assertSameTriangles(int[] want, int[] got, String what) {
        assertEquals(want.length, got.length, what);
        for (int i = 0; i < want.length; i += 3) {
            boolean same = false;
            for (int rot = 0; rot < 3 && !same; rot++) {
                same =
                        got[i] == want[i + rot]
                                && got[i + 1] == want[i + (rot + 1) % 3]
                                && got[i + 2] == want[i + (rot + 2) % 3];
            }
            if (!same) {
                fail(what + ": triangle " + i / 3 + " differs");
            }
        }
    }

    @Test
    void trianglesRoundTripThroughMeshoptimizersEncoder() {
        Random r = new Random(2);
        int[][] grids = {{2, 2}, {3, 5}, {17, 9}, {64, 64}, {300, 250}};
        for (int kind = 0; kind < 3; kind++) {
            for (int[] g : grids) {
                int[] t = triangles(r, kind, g[0], g[1]);
                int vertices = g[0] * g[1];
                byte[] enc = NativeMeshopt.encodeTriangles(t, vertices);
                for (int size : new int[] {2, 4}) {
                    if (size == 2 && vertices > 65536) {
                        continue;
                    }
                    byte[] ours =
                            MeshoptDecoder.decode("TRIANGLES", null, t.length, size, stream(enc));
                    assertSameTriangles(
                            t, ints(ours, size), "kind " + kind + " " + g[0] + "x" + g[1]);
                }
            }
        }
    }

    @Test
    void indexSequencesRoundTripThroughMeshoptimizersEncoder() {
        Random r = new Random(3);
        for (int n : new int[] {1, 2, 7, 100, 5000}) {
            int[] seq = new int[n];
            for (int i = 0; i < n; i++) {
                seq[i] =
                        switch (i % 3) {
                            case 0 -> i / 2; // a strip-like rising run
                            case 1 -> r.nextInt(70000);
                            default -> 65535 - i % 65535;
                        };
            }
            byte[] enc = NativeMeshopt.encodeSequence(seq, 70000);
            byte[] ours = MeshoptDecoder.decode("INDICES", "NONE", n, 4, stream(enc));
            assertArrayEquals(seq, ints(ours, 4), "n " + n);
        }
    }

    @Test
    void octahedralQuaternionAndExponentialFiltersMatchMeshoptimizer() {
        Random r = new Random(4);
        int count = 1000;
        for (int stride : new int[] {4, 8}) {
            for (int bits = 4; bits <= (stride == 4 ? 8 : 16); bits += 2) {
                float[] v = new float[4 * count];
                for (int i = 0; i < count; i++) {
                    double x = r.nextGaussian(), y = r.nextGaussian(), z = r.nextGaussian();
                    double len = Math.sqrt(x * x + y * y + z * z);
                    v[4 * i] = (float) (x / len);
                    v[4 * i + 1] = (float) (y / len);
                    v[4 * i + 2] = (float) (z / len);
                    v[4 * i + 3] = r.nextBoolean() ? 1f : -1f;
                }
                byte[] enc = NativeMeshopt.encodeOct(v, count, stride, bits);
                byte[] want = NativeMeshopt.decodeFilter(enc, count, stride, 'o');
                byte[] ours = enc.clone();
                MeshoptFilters.octahedral(ours, count, stride);
                assertWithinOne(want, ours, stride == 8 ? 2 : 1, "oct " + stride + "/" + bits);
            }
        }
        for (int bits = 4; bits <= 16; bits += 3) {
            float[] q = new float[4 * count];
            for (int i = 0; i < count; i++) {
                double a = r.nextGaussian(), b = r.nextGaussian(), c = r.nextGaussian();
                double d = r.nextGaussian();
                double len = Math.sqrt(a * a + b * b + c * c + d * d);
                q[4 * i] = (float) (a / len);
                q[4 * i + 1] = (float) (b / len);
                q[4 * i + 2] = (float) (c / len);
                q[4 * i + 3] = (float) (d / len);
            }
            byte[] enc = NativeMeshopt.encodeQuat(q, count, bits);
            byte[] want = NativeMeshopt.decodeFilter(enc, count, 8, 'q');
            byte[] ours = enc.clone();
            MeshoptFilters.quaternion(ours, count);
            assertWithinOne(want, ours, 2, "quat " + bits);
        }
        for (int bits = 1; bits <= 24; bits += 23 / 4) {
            float[] f = new float[3 * count];
            for (int i = 0; i < f.length; i++) {
                f[i] = (float) (r.nextGaussian() * Math.pow(10, r.nextInt(9) - 4));
            }
            byte[] enc = NativeMeshopt.encodeExp(f, count, 12, bits);
            byte[] want = NativeMeshopt.decodeFilter(enc, count, 12, 'e');
            byte[] ours = enc.clone();
            MeshoptFilters.exponential(ours, count, 12);
            assertArrayEquals(want, ours, "exp " + bits); // exact: 2^e * m is exact in float
        }
    }

    /** Components equal within one unit (the specification's 1 ULP). */
    private static void assertWithinOne(byte[] want, byte[] got, int size, String what) {
        int[] w = size == 2 ? shorts(want) : signed(want);
        int[] g = size == 2 ? shorts(got) : signed(got);
        for (int i = 0; i < w.length; i++) {
            if (Math.abs(w[i] - g[i]) > 1) {
                fail(what + ": component " + i + ": meshoptimizer " + w[i] + ", ours " + g[i]);
            }
        }
    }

    private static int[] shorts(byte[] b) {
        ByteBuffer bb = ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN);
        int[] out = new int[b.length / 2];
        for (int i = 0; i < out.length; i++) {
            out[i] = bb.getShort();
        }
        return out;
    }

    private static int[] signed(byte[] b) {
        int[] out = new int[b.length];
        for (int i = 0; i < b.length; i++) {
            out[i] = b[i];
        }
        return out;
    }

    /**
     * Every truncation and every single-byte flip of each kind of stream either decodes (a flipped
     * delta is other valid data: the format has no checksum) or throws one InvalidInputException
     * line naming the stream and a byte; nothing else escapes and no read leaves the stream.
     */
    @Test
    void everyTruncationAndByteFlipIsOneLineErrorOrValidData() {
        Random r = new Random(5);
        byte[] attrs = NativeMeshopt.encodeVertices(attributes(r, 300, 12), 300, 12);
        int[] tri = triangles(r, 1, 12, 10);
        byte[] tris = NativeMeshopt.encodeTriangles(tri, 120);
        byte[] seq = NativeMeshopt.encodeSequence(Arrays.copyOf(tri, 90), 120);
        Object[][] streams = {
            {"ATTRIBUTES", attrs, 300, 12},
            {"TRIANGLES", tris, tri.length, 2},
            {"INDICES", seq, 90, 4}
        };
        for (Object[] st : streams) {
            String mode = (String) st[0];
            byte[] enc = (byte[]) st[1];
            int count = (Integer) st[2];
            int stride = (Integer) st[3];
            int truncErrors = 0;
            for (int len = 0; len < enc.length; len++) {
                byte[] cut = Arrays.copyOf(enc, len);
                if (tryDecode(mode, count, stride, cut) != null) {
                    truncErrors++;
                }
            }
            // The length is part of the format (the tail sits at the end): every cut is refused.
            assertEquals(enc.length, truncErrors, mode + ": every truncation is an error");
            int flips = 0, flipErrors = 0;
            for (int i = 0; i < enc.length; i++) {
                for (int bit = 0; bit < 8; bit++) {
                    byte[] f = enc.clone();
                    f[i] ^= (byte) (1 << bit);
                    flips++;
                    if (tryDecode(mode, count, stride, f) != null) {
                        flipErrors++;
                    }
                }
            }
            assertTrue(flipErrors > 0, mode + ": some flips are detected");
            assertTrue(flipErrors <= flips);
        }
    }

    /** The error line, or null if the stream decoded; fails on any other exception. */
    private static String tryDecode(String mode, int count, int stride, byte[] b) {
        try {
            MeshoptDecoder.decode(mode, null, count, stride, stream(b));
            return null;
        } catch (InvalidInputException e) {
            String m = e.getMessage();
            assertFalse(m.contains("\n"), m);
            assertTrue(m.startsWith("test.glb: /bufferViews/0: "), m);
            return m;
        }
    }

    @Test
    void headerVersionsAndParametersAreNamed() {
        byte[] enc = NativeMeshopt.encodeVertices(new byte[64], 16, 4);
        byte[] v1 = enc.clone();
        v1[0] = (byte) 0xa1;
        assertEquals(
                "test.glb: /bufferViews/0: byte 0 of the compressed stream: vertex codec version 1"
                        + " is not part of EXT_meshopt_compression (only version 0)",
                tryDecode("ATTRIBUTES", 16, 4, v1));
        assertEquals(
                "test.glb: /bufferViews/0: filter QUATERNION needs byteStride 8, not 4",
                message(
                        () ->
                                MeshoptDecoder.decode(
                                        "ATTRIBUTES", "QUATERNION", 16, 4, stream(enc))));
        assertEquals(
                "test.glb: /bufferViews/0: mode LINES is not ATTRIBUTES, TRIANGLES or INDICES",
                message(() -> MeshoptDecoder.decode("LINES", null, 16, 4, stream(enc))));
    }

    private static String message(Runnable r) {
        try {
            r.run();
        } catch (InvalidInputException e) {
            return e.getMessage();
        }
        return null;
    }

    @Test
    void nativeDecoderAgreesOnOurRoundTripData() {
        // The two decoders on the same stream give the same bytes (the benchmark compares them).
        Random r = new Random(6);
        byte[] data = attributes(r, 2000, 16);
        byte[] enc = NativeMeshopt.encodeVertices(data, 2000, 16);
        assertArrayEquals(
                NativeMeshopt.decodeVertices(enc, 2000, 16),
                MeshoptDecoder.decodeVertices(2000, 16, stream(enc)));
    }
}
