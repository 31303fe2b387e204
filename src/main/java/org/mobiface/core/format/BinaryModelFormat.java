package org.mobiface.core.format;

import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.zip.CRC32;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.TextureImage;

/**
 * The compact binary model format for the handset ({@code .mfm}): a {@link MorphMesh} with its
 * parts, materials, textures, sparse morph targets and feature points, quantised where that is
 * invisible and guarded by a CRC32. The byte layout, the limits and the quantisation bounds are in
 * {@code docs/binary-format.md}; in short:
 *
 * <ul>
 *   <li>positions: 16 bits per axis over the bounding box (error ≤ half a step, extent/131070);
 *   <li>normals: octahedral, 2 × 16 bits (≤ 7·10^−5 rad; decoded normals are unit length);
 *   <li>texture coordinates: 16 bits per axis over their range (≤ range/131070);
 *   <li>target deltas: 16 bits per axis over the target's largest delta on that axis (≤ max/65534),
 *       vertex indices as varint gaps;
 *   <li>colours, shininess and the ranges: float32, exact; textures: ARGB, raw or run-length.
 * </ul>
 *
 * <p>Versions: 1, and 2, which adds each material's sidedness ({@link Material#doubleSided()}). The
 * writer writes the lowest version that holds the model, so a model whose materials are all
 * double-sided (what version 1 means) gives the same bytes as before version 2 existed and stays
 * readable by a version 1 reader; the reader takes both.
 *
 * <p>Reading never trusts the file: the payload length, every count and every size is checked
 * against a fixed limit and against the bytes actually present before anything is allocated, the
 * checksum is verified before the payload is parsed, and each problem becomes one {@link
 * InvalidInputException} naming the byte offset and what was wrong. Big-endian throughout, as Java
 * ME's {@code DataInputStream} reads.
 *
 * <p>Stateless and thread-safe.
 */
public final class BinaryModelFormat {
    /** "MFMD": MobiFace MoDel. */
    static final byte[] MAGIC = {'M', 'F', 'M', 'D'};

    /** The newest version this class reads and writes. */
    static final int VERSION = 2;

    /** The version that added the material sidedness byte. */
    static final int VERSION_SIDED = 2;

    static final int HEADER_BYTES = 12;

    static final int MAX_PAYLOAD_BYTES = 64 << 20;
    static final int MAX_VERTICES = 1 << 20;
    static final long MAX_INDICES = 3L << 21;
    static final int MAX_PARTS = 256;
    static final int MAX_MATERIALS = 256;
    static final int MAX_TEXTURES = 64;
    static final int MAX_TEXTURE_SIDE = 2048;
    static final long MAX_TEXTURE_PIXELS = 8L << 20;
    static final int MAX_TARGETS = 1024;
    static final int MAX_FEATURE_POINTS = 1024;
    static final int MAX_NAME_BYTES = 1024;

    /** Largest coordinate magnitude (and delta, and texture coordinate) the format accepts. */
    static final double MAX_COORD = 1e6;

    private static final int RAW = 0;
    private static final int RUN_LENGTH = 1;
    private static final int NO_TEXTURE = 0;
    private static final int HAS_TEXTURE = 1;
    private static final int SINGLE_SIDED = 0;
    private static final int DOUBLE_SIDED = 1;

    private BinaryModelFormat() {}

    // ------------------------------------------------------------------ writing

    /**
     * Writes the model. Deterministic: the same model gives the same bytes.
     *
     * @throws IllegalArgumentException if the model exceeds the format's limits or holds a
     *     non-finite number
     */
    public static void write(MorphMesh m, OutputStream out) throws IOException {
        int version = versionFor(m.base());
        byte[] payload = payload(m, version);
        ByteArrayOutputStream file = new ByteArrayOutputStream(HEADER_BYTES + payload.length + 4);
        DataOutputStream d = new DataOutputStream(file);
        d.write(MAGIC);
        d.writeShort(version);
        d.writeShort(0); // flags, reserved
        d.writeInt(payload.length);
        d.write(payload);
        CRC32 crc = new CRC32();
        crc.update(file.toByteArray(), 0, file.size());
        d.writeInt((int) crc.getValue());
        d.flush();
        file.writeTo(out);
    }

    /**
     * The bytes the model takes in this format: the size of the file {@link #write} produces, which
     * is also what a handset holding the model as loaded (quantised, textures as stored) keeps in
     * memory.
     */
    public static long memoryBytes(MorphMesh m) {
        return HEADER_BYTES + payload(m, versionFor(m.base())).length + 4L;
    }

    /**
     * The naive alternative for comparison: every target as its own dense float mesh, {@code (1 +
     * targets) × vertices × (3 position + 3 normal + 2 uv) × 4} bytes, plus 4-byte indices and the
     * textures as raw ARGB (counted on both sides, so the ratio compares the geometry).
     */
    public static long denseFloatBytes(MorphMesh m) {
        Mesh b = m.base();
        long bytes = (1L + m.targets().size()) * b.vertexCount() * (3 + 3 + 2) * 4L;
        for (MeshPart p : b.parts()) {
            bytes += 4L * p.indexCount();
        }
        for (TextureImage t : b.textures().values()) {
            bytes += 4L * t.width() * t.height();
        }
        return bytes;
    }

    /** The lowest version that holds the model: 2 if some material is single-sided, else 1. */
    static int versionFor(Mesh b) {
        for (Material mat : b.materials().values()) {
            if (!mat.doubleSided()) {
                return VERSION_SIDED;
            }
        }
        return 1;
    }

    private static byte[] payload(MorphMesh m, int version) {
        try {
            ByteArrayOutputStream bytes = new ByteArrayOutputStream();
            DataOutputStream d = new DataOutputStream(bytes);
            Mesh b = m.base();
            writeTextures(b, d);
            List<String> materialNames = writeMaterials(b, version, d);
            writeGeometry(b, d);
            writeParts(b, materialNames, d);
            writeTargets(m, d);
            writeFeaturePoints(m, d);
            d.flush();
            if (bytes.size() > MAX_PAYLOAD_BYTES) {
                throw new IllegalArgumentException(
                        "model needs " + bytes.size() + " bytes, limit " + MAX_PAYLOAD_BYTES);
            }
            return bytes.toByteArray();
        } catch (IOException e) {
            throw new IllegalStateException("in-memory stream failed", e);
        }
    }

    private static void writeTextures(Mesh b, DataOutputStream d) throws IOException {
        checkCount(b.textures().size(), MAX_TEXTURES, "textures");
        d.writeShort(b.textures().size());
        long pixels = 0;
        for (TextureImage t : b.textures().values()) {
            writeString(d, t.name());
            if (t.width() > MAX_TEXTURE_SIDE || t.height() > MAX_TEXTURE_SIDE) {
                throw new IllegalArgumentException(
                        "texture " + t.name() + " larger than " + MAX_TEXTURE_SIDE + " pixels");
            }
            pixels += (long) t.width() * t.height();
            checkCount(pixels, MAX_TEXTURE_PIXELS, "texture pixels");
            d.writeShort(t.width());
            d.writeShort(t.height());
            int[] px = t.pixels();
            byte[] rle = ArgbRunLength.encode(px);
            if (rle.length < px.length * 4) {
                d.writeByte(RUN_LENGTH);
                d.writeInt(rle.length);
                d.write(rle);
            } else {
                d.writeByte(RAW);
                d.writeInt(px.length * 4);
                for (int p : px) {
                    d.writeInt(p);
                }
            }
        }
    }

    private static List<String> writeMaterials(Mesh b, int version, DataOutputStream d)
            throws IOException {
        checkCount(b.materials().size(), MAX_MATERIALS, "materials");
        d.writeShort(b.materials().size());
        List<String> names = new ArrayList<>();
        for (Material mat : b.materials().values()) {
            names.add(mat.name());
            writeString(d, mat.name());
            for (float f : mat.diffuse()) {
                writeFloat(d, f, "diffuse of " + mat.name());
            }
            for (float f : mat.specular()) {
                writeFloat(d, f, "specular of " + mat.name());
            }
            writeFloat(d, mat.shininess(), "shininess of " + mat.name());
            if (mat.texture() == null) {
                d.writeByte(NO_TEXTURE);
            } else {
                d.writeByte(HAS_TEXTURE);
                writeString(d, mat.texture());
            }
            if (version >= VERSION_SIDED) {
                d.writeByte(mat.doubleSided() ? DOUBLE_SIDED : SINGLE_SIDED);
            }
        }
        return names;
    }

    private static void writeGeometry(Mesh b, DataOutputStream d) throws IOException {
        int n = b.vertexCount();
        checkCount(n, MAX_VERTICES, "vertices");
        d.writeInt(n);
        float[] pos = b.positionsView();
        float[] box = range(pos, 3, "position");
        for (float f : box) {
            d.writeFloat(f);
        }
        for (int i = 0; i < pos.length; i++) {
            d.writeShort(quantiseUnsigned(pos[i], box[i % 3], box[3 + i % 3]));
        }
        float[] nrm = b.normalsView();
        short[] oct = new short[2];
        for (int v = 0; v < n; v++) {
            float x = nrm[3 * v];
            float y = nrm[3 * v + 1];
            float z = nrm[3 * v + 2];
            if (!isFinite(x) || !isFinite(y) || !isFinite(z)) {
                throw new IllegalArgumentException("normal of vertex " + v + " is not finite");
            }
            OctahedralNormal.encode(x, y, z, oct, 0);
            d.writeShort(oct[0]);
            d.writeShort(oct[1]);
        }
        float[] uv = b.texCoordsView();
        float[] uvBox = range(uv, 2, "texture coordinate");
        for (float f : uvBox) {
            d.writeFloat(f);
        }
        for (int i = 0; i < uv.length; i++) {
            d.writeShort(quantiseUnsigned(uv[i], uvBox[i % 2], uvBox[2 + i % 2]));
        }
    }

    private static void writeParts(Mesh b, List<String> materialNames, DataOutputStream d)
            throws IOException {
        checkCount(b.parts().size(), MAX_PARTS, "parts");
        d.writeShort(b.parts().size());
        boolean wide = b.vertexCount() > 65536;
        for (MeshPart p : b.parts()) {
            writeString(d, p.name());
            d.writeShort(materialNames.indexOf(p.material()));
            checkCount(p.indexCount(), MAX_INDICES, "indices of part " + p.name());
            d.writeInt(p.indexCount());
            for (int i = 0; i < p.indexCount(); i++) {
                if (wide) {
                    d.writeInt(p.index(i));
                } else {
                    d.writeShort(p.index(i));
                }
            }
        }
    }

    private static void writeTargets(MorphMesh m, DataOutputStream d) throws IOException {
        checkCount(m.targets().size(), MAX_TARGETS, "targets");
        d.writeShort(m.targets().size());
        for (MorphTarget t : m.targets()) {
            writeString(d, t.name());
            int[] vs = t.verticesView();
            d.writeInt(vs.length);
            int prev = -1;
            for (int v : vs) {
                writeVarint(d, v - prev - 1);
                prev = v;
            }
            writeDeltas(d, t.positionDeltasView(), "position deltas of " + t.name());
            writeDeltas(d, t.normalDeltasView(), "normal deltas of " + t.name());
        }
    }

    private static void writeDeltas(DataOutputStream d, float[] deltas, String what)
            throws IOException {
        float[] scale = new float[3];
        for (int i = 0; i < deltas.length; i++) {
            if (!isFinite(deltas[i]) || Math.abs(deltas[i]) > MAX_COORD) {
                throw new IllegalArgumentException(what + " hold " + deltas[i]);
            }
            scale[i % 3] = Math.max(scale[i % 3], Math.abs(deltas[i]));
        }
        for (float s : scale) {
            d.writeFloat(s);
        }
        for (int i = 0; i < deltas.length; i++) {
            float s = scale[i % 3];
            d.writeShort(s == 0 ? 0 : (int) Math.round(deltas[i] / (double) s * 32767.0));
        }
    }

    private static void writeFeaturePoints(MorphMesh m, DataOutputStream d) throws IOException {
        checkCount(m.featurePoints().size(), MAX_FEATURE_POINTS, "feature points");
        d.writeShort(m.featurePoints().size());
        for (FeaturePoint p : m.featurePoints().values()) {
            writeString(d, p.id());
            d.writeInt(p.vertex());
        }
    }

    /** {min..., max...} per component, or zeros when empty; rejects non-finite and huge values. */
    private static float[] range(float[] values, int stride, String what) {
        float[] r = new float[2 * stride];
        if (values.length == 0) {
            return r;
        }
        for (int k = 0; k < stride; k++) {
            r[k] = Float.POSITIVE_INFINITY;
            r[stride + k] = Float.NEGATIVE_INFINITY;
        }
        for (int i = 0; i < values.length; i++) {
            float f = values[i];
            if (!isFinite(f) || Math.abs(f) > MAX_COORD) {
                throw new IllegalArgumentException(
                        what + " " + i + " is " + f + ", limit ±" + MAX_COORD);
            }
            r[i % stride] = Math.min(r[i % stride], f);
            r[stride + i % stride] = Math.max(r[stride + i % stride], f);
        }
        return r;
    }

    private static int quantiseUnsigned(float v, float min, float max) {
        double extent = (double) max - min;
        return extent == 0 ? 0 : (int) Math.round((v - (double) min) / extent * 65535.0);
    }

    private static void writeFloat(DataOutputStream d, float f, String what) throws IOException {
        if (!isFinite(f) || Math.abs(f) > MAX_COORD) {
            throw new IllegalArgumentException(what + " is " + f);
        }
        d.writeFloat(f);
    }

    private static void writeString(DataOutputStream d, String s) throws IOException {
        byte[] b = s.getBytes(StandardCharsets.UTF_8);
        if (b.length > MAX_NAME_BYTES) {
            throw new IllegalArgumentException("name longer than " + MAX_NAME_BYTES + " bytes");
        }
        d.writeShort(b.length);
        d.write(b);
    }

    private static void writeVarint(DataOutputStream d, int v) throws IOException {
        while ((v & ~0x7F) != 0) {
            d.writeByte((v & 0x7F) | 0x80);
            v >>>= 7;
        }
        d.writeByte(v);
    }

    private static void checkCount(long n, long limit, String what) {
        if (n > limit) {
            throw new IllegalArgumentException(
                    "model has " + n + " " + what + ", the format allows " + limit);
        }
    }

    private static boolean isFinite(float f) {
        return !Float.isNaN(f) && !Float.isInfinite(f);
    }

    // ------------------------------------------------------------------ reading

    /**
     * Reads a model and consumes the stream to its end (nothing may follow the checksum).
     *
     * @param sourceName the file name for messages
     * @throws InvalidInputException for anything wrong with the bytes, naming the byte offset
     * @throws IOException if the stream itself fails
     */
    public static MorphMesh read(String sourceName, InputStream in) throws IOException {
        byte[] header = new byte[HEADER_BYTES];
        int got = readUpTo(in, header, 0, HEADER_BYTES);
        ByteCursor h = new ByteCursor(sourceName, header, 0, got, 0);
        for (int i = 0; i < MAGIC.length; i++) {
            if (i >= got || header[i] != MAGIC[i]) {
                throw h.error(0, "not a mobiface binary model (expected magic \"MFMD\")");
            }
        }
        h.u32("magic");
        int version = h.u16("version");
        if (version < 1 || version > VERSION) {
            throw h.error(
                    4,
                    "unsupported version " + version + " (this reader knows 1 to " + VERSION + ")");
        }
        int flags = h.u16("flags");
        if (flags != 0) {
            throw h.error(6, "unknown flags 0x" + Integer.toHexString(flags) + " (expected 0)");
        }
        long length = h.u32("payload length");
        if (length > MAX_PAYLOAD_BYTES) {
            throw h.error(
                    8, "payload length " + length + " exceeds the limit " + MAX_PAYLOAD_BYTES);
        }
        int payloadLength = (int) length;
        int total = HEADER_BYTES + payloadLength + 4;
        // Grow with the data actually present, so a lying length cannot allocate 64 MiB up front.
        byte[] file = Arrays.copyOf(header, Math.min(total, 1 << 16));
        int have = HEADER_BYTES;
        while (have < total) {
            if (have == file.length) {
                file = Arrays.copyOf(file, (int) Math.min(total, 2L * file.length));
            }
            int n = readUpTo(in, file, have, file.length - have);
            if (n == 0) {
                break;
            }
            have += n;
        }
        if (have < total) {
            throw InvalidInputException.inField(
                    sourceName,
                    "byte " + have,
                    "truncated: the file ends here, the header announced "
                            + total
                            + " bytes in all");
        }
        if (in.read() != -1) {
            throw InvalidInputException.inField(
                    sourceName, "byte " + total, "unexpected data after the checksum");
        }
        CRC32 crc = new CRC32();
        crc.update(file, 0, total - 4);
        ByteCursor tail = new ByteCursor(sourceName, file, total - 4, total, 0);
        long stored = tail.u32("checksum");
        if (stored != crc.getValue()) {
            throw tail.error(
                    total - 4,
                    "checksum mismatch (stored 0x"
                            + Long.toHexString(stored)
                            + ", computed 0x"
                            + Long.toHexString(crc.getValue())
                            + "): the file is damaged");
        }
        ByteCursor c = new ByteCursor(sourceName, file, HEADER_BYTES, total - 4, 0);
        try {
            MorphMesh m = parsePayload(c, version);
            if (c.remaining() != 0) {
                throw c.error(c.remaining() + " bytes left over after the last section");
            }
            return m;
        } catch (IllegalArgumentException e) {
            // A rule of the mesh types that the checks above did not anticipate.
            throw InvalidInputException.of(sourceName, "inconsistent model: " + e.getMessage())
                    .withCause(e);
        }
    }

    private static int readUpTo(InputStream in, byte[] b, int off, int len) throws IOException {
        int n = 0;
        while (n < len) {
            int r = in.read(b, off + n, len - n);
            if (r < 0) {
                break;
            }
            n += r;
        }
        return n;
    }

    private static MorphMesh parsePayload(ByteCursor c, int version) {
        List<TextureImage> textures = readTextures(c);
        List<Material> materials = readMaterials(c, version);
        long at = c.offset();
        int n = c.requireCount(c.u32("vertex count"), at, MAX_VERTICES, 14, "vertex");
        float[] box = new float[6];
        for (int k = 0; k < 6; k++) {
            box[k] = c.f32("bounding box", MAX_COORD);
        }
        checkRange(c, box, 3, at + 4, "bounding box");
        float[] pos = new float[3 * n];
        for (int i = 0; i < pos.length; i++) {
            pos[i] = dequantiseUnsigned(c.u16("position"), box[i % 3], box[3 + i % 3]);
        }
        float[] nrm = new float[3 * n];
        for (int v = 0; v < n; v++) {
            OctahedralNormal.decode(c.s16("normal"), c.s16("normal"), nrm, 3 * v);
        }
        long uvAt = c.offset();
        float[] uvBox = new float[4];
        for (int k = 0; k < 4; k++) {
            uvBox[k] = c.f32("texture coordinate range", MAX_COORD);
        }
        checkRange(c, uvBox, 2, uvAt, "texture coordinate range");
        float[] uv = new float[2 * n];
        for (int i = 0; i < uv.length; i++) {
            uv[i] = dequantiseUnsigned(c.u16("texture coordinate"), uvBox[i % 2], uvBox[2 + i % 2]);
        }
        List<MeshPart> parts = readParts(c, n, materials);
        Mesh base = new Mesh(pos, nrm, uv, parts, materials, textures);
        List<MorphTarget> targets = readTargets(c, n);
        List<FeaturePoint> points = readFeaturePoints(c, n);
        return new MorphMesh(base, targets, points);
    }

    private static List<TextureImage> readTextures(ByteCursor c) {
        long at = c.offset();
        int count = c.requireCount(c.u16("texture count"), at, MAX_TEXTURES, 11, "texture");
        List<TextureImage> out = new ArrayList<>();
        Set<String> names = new HashSet<>();
        long pixels = 0;
        for (int i = 0; i < count; i++) {
            String what = "texture " + i;
            long nameAt = c.offset();
            String name = c.string(what + " name", MAX_NAME_BYTES);
            if (!names.add(name)) {
                throw c.error(nameAt, "duplicate texture name \"" + name + "\"");
            }
            long sizeAt = c.offset();
            int w = c.u16(what + " width");
            int h = c.u16(what + " height");
            if (w == 0 || h == 0 || w > MAX_TEXTURE_SIDE || h > MAX_TEXTURE_SIDE) {
                throw c.error(
                        sizeAt,
                        what
                                + " is "
                                + w
                                + "x"
                                + h
                                + ", expected 1.."
                                + MAX_TEXTURE_SIDE
                                + " a side");
            }
            pixels += (long) w * h;
            if (pixels > MAX_TEXTURE_PIXELS) {
                throw c.error(sizeAt, "textures exceed " + MAX_TEXTURE_PIXELS + " pixels in all");
            }
            long encAt = c.offset();
            int encoding = c.u8(what + " encoding");
            long lenAt = c.offset();
            long len = c.u32(what + " data length");
            if (len > c.remaining()) {
                throw c.error(
                        lenAt, what + " claims " + len + " bytes, " + c.remaining() + " left");
            }
            int[] px;
            if (encoding == RAW) {
                if (len != 4L * w * h) {
                    throw c.error(
                            lenAt, what + " raw data is " + len + " bytes, expected " + 4L * w * h);
                }
                px = new int[w * h];
                for (int k = 0; k < px.length; k++) {
                    px[k] = c.s32(what + " pixels");
                }
            } else if (encoding == RUN_LENGTH) {
                px = ArgbRunLength.decode(c, w * h, (int) len, what + " run-length data");
            } else {
                throw c.error(
                        encAt,
                        what + " has unknown encoding " + encoding + " (0 raw, 1 run-length)");
            }
            out.add(new TextureImage(name, w, h, px));
        }
        return out;
    }

    /** Version 1 has no sidedness byte: its materials are double-sided, as it always drew them. */
    private static List<Material> readMaterials(ByteCursor c, int version) {
        long at = c.offset();
        int count = c.requireCount(c.u16("material count"), at, MAX_MATERIALS, 35, "material");
        List<Material> out = new ArrayList<>();
        Set<String> names = new HashSet<>();
        for (int i = 0; i < count; i++) {
            String what = "material " + i;
            long nameAt = c.offset();
            String name = c.string(what + " name", MAX_NAME_BYTES);
            if (!names.add(name)) {
                throw c.error(nameAt, "duplicate material name \"" + name + "\"");
            }
            float[] diffuse = new float[4];
            for (int k = 0; k < 4; k++) {
                diffuse[k] = c.f32(what + " diffuse", MAX_COORD);
            }
            float[] specular = new float[3];
            for (int k = 0; k < 3; k++) {
                specular[k] = c.f32(what + " specular", MAX_COORD);
            }
            float shininess = c.f32(what + " shininess", MAX_COORD);
            long flagAt = c.offset();
            int flag = c.u8(what + " texture flag");
            String texture = null;
            if (flag == HAS_TEXTURE) {
                texture = c.string(what + " texture name", MAX_NAME_BYTES);
            } else if (flag != NO_TEXTURE) {
                throw c.error(flagAt, what + " texture flag is " + flag + ", expected 0 or 1");
            }
            boolean doubleSided = true;
            if (version >= VERSION_SIDED) {
                long sidesAt = c.offset();
                int sides = c.u8(what + " sidedness");
                if (sides != SINGLE_SIDED && sides != DOUBLE_SIDED) {
                    throw c.error(
                            sidesAt,
                            what
                                    + " sidedness is "
                                    + sides
                                    + ", expected 0 (single) or 1 (double)");
                }
                doubleSided = sides == DOUBLE_SIDED;
            }
            out.add(new Material(name, diffuse, specular, shininess, texture, doubleSided));
        }
        return out;
    }

    private static List<MeshPart> readParts(ByteCursor c, int vertices, List<Material> materials) {
        long at = c.offset();
        int count = c.requireCount(c.u16("part count"), at, MAX_PARTS, 8, "part");
        boolean wide = vertices > 65536;
        List<MeshPart> out = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            String what = "part " + i;
            String name = c.string(what + " name", MAX_NAME_BYTES);
            long matAt = c.offset();
            int mat = c.u16(what + " material");
            if (mat >= materials.size()) {
                throw c.error(matAt, what + " uses material " + mat + " of " + materials.size());
            }
            long countAt = c.offset();
            int n =
                    c.requireCount(
                            c.u32(what + " index count"),
                            countAt,
                            MAX_INDICES,
                            wide ? 4 : 2,
                            what + " index");
            if (n % 3 != 0) {
                throw c.error(countAt, what + " has " + n + " indices, not a multiple of 3");
            }
            int[] idx = new int[n];
            for (int k = 0; k < n; k++) {
                long idxAt = c.offset();
                long v = wide ? c.u32(what + " indices") : c.u16(what + " indices");
                if (v >= vertices) {
                    throw c.error(idxAt, what + " index " + v + " outside 0.." + (vertices - 1));
                }
                idx[k] = (int) v;
            }
            out.add(new MeshPart(name, materials.get(mat).name(), idx));
        }
        return out;
    }

    private static List<MorphTarget> readTargets(ByteCursor c, int vertices) {
        long at = c.offset();
        int count = c.requireCount(c.u16("target count"), at, MAX_TARGETS, 30, "target");
        List<MorphTarget> out = new ArrayList<>();
        Set<String> names = new HashSet<>();
        for (int i = 0; i < count; i++) {
            String what = "target " + i;
            long nameAt = c.offset();
            String name = c.string(what + " name", MAX_NAME_BYTES);
            if (!names.add(name)) {
                throw c.error(nameAt, "duplicate target name \"" + name + "\"");
            }
            long nAt = c.offset();
            // 1 varint byte + 6 + 6 delta bytes at least per moved vertex.
            int n =
                    c.requireCount(
                            c.u32(what + " vertex count"), nAt, vertices, 13, what + " vertex");
            int[] vs = new int[n];
            long prev = -1;
            for (int k = 0; k < n; k++) {
                long vAt = c.offset();
                long v = prev + 1 + c.varint(what + " vertex gap");
                if (v >= vertices) {
                    throw c.error(vAt, what + " moves vertex " + v + " of " + vertices);
                }
                vs[k] = (int) v;
                prev = v;
            }
            float[] dp = readDeltas(c, n, what + " position deltas");
            float[] dn = readDeltas(c, n, what + " normal deltas");
            out.add(new MorphTarget(name, vs, dp, dn));
        }
        return out;
    }

    private static float[] readDeltas(ByteCursor c, int n, String what) {
        float[] scale = new float[3];
        for (int k = 0; k < 3; k++) {
            long at = c.offset();
            scale[k] = c.f32(what + " scale", MAX_COORD);
            if (scale[k] < 0) {
                throw c.error(at, what + " scale is negative");
            }
        }
        float[] d = new float[3 * n];
        for (int i = 0; i < d.length; i++) {
            d[i] = (float) (c.s16(what) * (double) scale[i % 3] / 32767.0);
        }
        return d;
    }

    private static List<FeaturePoint> readFeaturePoints(ByteCursor c, int vertices) {
        long at = c.offset();
        int count =
                c.requireCount(
                        c.u16("feature point count"), at, MAX_FEATURE_POINTS, 6, "feature point");
        Map<String, FeaturePoint> out = new LinkedHashMap<>();
        for (int i = 0; i < count; i++) {
            String what = "feature point " + i;
            long idAt = c.offset();
            String id = c.string(what + " id", MAX_NAME_BYTES);
            long vAt = c.offset();
            long v = c.u32(what + " vertex");
            if (v >= vertices) {
                throw c.error(vAt, what + " (" + id + ") on vertex " + v + " of " + vertices);
            }
            if (out.put(id, new FeaturePoint(id, (int) v)) != null) {
                throw c.error(idAt, "duplicate feature point \"" + id + "\"");
            }
        }
        return new ArrayList<>(out.values());
    }

    private static void checkRange(ByteCursor c, float[] r, int stride, long at, String what) {
        for (int k = 0; k < stride; k++) {
            if (r[k] > r[stride + k]) {
                throw c.error(at, what + " has min " + r[k] + " above max " + r[stride + k]);
            }
        }
    }

    private static float dequantiseUnsigned(int q, float min, float max) {
        return (float) (min + q * (((double) max - min) / 65535.0));
    }
}
