package org.mobiface.export.gltf;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.Base64;
import java.util.HashMap;
import java.util.Map;
import org.mobiface.core.format.ModelLimits;

/**
 * The binary side of a glTF file: buffers (GLB chunk, data: URI or external file), buffer views and
 * accessors (strided, normalised, sparse), read with every offset, length and count checked against
 * the bytes that are really there before anything is allocated. Package-private; not thread-safe
 * (caches buffers), one instance per file read.
 */
final class GltfAccessors {
    static final int BYTE = 5120;
    static final int UNSIGNED_BYTE = 5121;
    static final int SHORT = 5122;
    static final int UNSIGNED_SHORT = 5123;
    static final int UNSIGNED_INT = 5125;
    static final int FLOAT = 5126;

    private final GltfJson json;
    private final JsonNode root;
    private final byte[] glbBin;
    private final GltfReader.Resolver resolver;
    private final Map<Integer, byte[]> buffers = new HashMap<>();
    private final Map<Integer, View> decoded = new HashMap<>(); // EXT_meshopt_compression views
    private final String source;

    GltfAccessors(
            String source,
            GltfJson json,
            JsonNode root,
            byte[] glbBin,
            GltfReader.Resolver resolver) {
        this.source = source;
        this.json = json;
        this.root = root;
        this.glbBin = glbBin;
        this.resolver = resolver;
    }

    /** Decodes a {@code data:...;base64,} URI; null if {@code uri} is no data URI. */
    byte[] dataUri(String uri, String ptr) {
        if (!uri.startsWith("data:")) {
            return null;
        }
        int comma = uri.indexOf(',');
        if (comma < 0 || !uri.substring(0, comma).endsWith(";base64")) {
            throw json.error(ptr, "only base64 data: URIs are supported");
        }
        try {
            return Base64.getDecoder().decode(uri.substring(comma + 1));
        } catch (IllegalArgumentException e) {
            throw json.error(ptr, "bad base64 in data: URI");
        }
    }

    /** The bytes of a URI (data: or external); null if an external file is missing. */
    byte[] resolve(String uri, String ptr) throws IOException {
        byte[] d = dataUri(uri, ptr);
        if (d != null) {
            return d;
        }
        if (resolver == null) {
            return null;
        }
        return resolver.read(uri);
    }

    /** Buffer {@code i}, at least {@code byteLength} bytes as the JSON claims. */
    byte[] buffer(int i, String from) throws IOException {
        byte[] b = buffers.get(i);
        if (b != null) {
            return b;
        }
        JsonNode buf = json.element(root, "buffers", i, from);
        String ptr = "/buffers/" + i;
        long len = json.integer(buf, "byteLength", ptr, 1, ModelLimits.MAX_FILE_BYTES);
        String uri = json.string(buf, "uri", ptr);
        if (uri == null) {
            if (glbBin == null) {
                throw json.error(ptr, "has no uri and the file has no GLB binary chunk");
            }
            b = glbBin;
        } else {
            b = resolve(uri, ptr + "/uri");
            if (b == null) {
                throw json.error(
                        ptr + "/uri", "buffer file " + GltfReader.clip(uri) + " not found");
            }
        }
        if (b.length < len) {
            throw json.error(
                    ptr + "/byteLength", len + " but the data has only " + b.length + " bytes");
        }
        buffers.put(i, b);
        return b;
    }

    /** A checked view of a buffer view: its bytes, start, length and stride (0 = tight). */
    static final class View {
        final byte[] data;
        final int offset;
        final int length;
        final int stride;

        View(byte[] data, int offset, int length, int stride) {
            this.data = data;
            this.offset = offset;
            this.length = length;
            this.stride = stride;
        }
    }

    View view(int i, String from) throws IOException {
        JsonNode v = json.element(root, "bufferViews", i, from);
        String ptr = "/bufferViews/" + i;
        JsonNode meshopt = GltfMeshopt.of(json, v, ptr);
        if (meshopt != null) {
            View d = decoded.get(i);
            if (d == null) {
                byte[] bytes = GltfMeshopt.decode(json, source, v, meshopt, ptr, this);
                int stride = (int) json.integer(v, "byteStride", ptr, 4, 252, 0);
                d = new View(bytes, 0, bytes.length, stride);
                decoded.put(i, d);
            }
            return d;
        }
        int bi = json.index(v, "buffer", ptr);
        byte[] b = buffer(bi, ptr + "/buffer");
        long declared =
                json.integer(buffers(bi), "byteLength", "/buffers/" + bi, 1, Long.MAX_VALUE);
        long off = json.integer(v, "byteOffset", ptr, 0, Integer.MAX_VALUE, 0);
        long len = json.integer(v, "byteLength", ptr, 1, Integer.MAX_VALUE);
        int stride = (int) json.integer(v, "byteStride", ptr, 4, 252, 0);
        if (stride % 4 != 0) {
            throw json.error(ptr + "/byteStride", "must be a multiple of 4");
        }
        if (off + len > declared) {
            throw json.error(
                    ptr,
                    "bytes " + off + ".." + (off + len) + " run past the buffer's " + declared);
        }
        return new View(b, (int) off, (int) len, stride);
    }

    private JsonNode buffers(int i) {
        return root.get("buffers").get(i);
    }

    /** The JSON of buffer {@code i} (already checked by {@link #buffer}). */
    JsonNode bufferJson(int i) {
        return buffers(i);
    }

    static int componentSize(int type) {
        return switch (type) {
            case BYTE, UNSIGNED_BYTE -> 1;
            case SHORT, UNSIGNED_SHORT -> 2;
            case UNSIGNED_INT, FLOAT -> 4;
            default -> 0;
        };
    }

    static int components(String type) {
        return switch (type) {
            case "SCALAR" -> 1;
            case "VEC2" -> 2;
            case "VEC3" -> 3;
            case "VEC4" -> 4;
            case "MAT2" -> 4;
            case "MAT3" -> 9;
            case "MAT4" -> 16;
            default -> 0;
        };
    }

    /** The accessor's element count, checked against {@code maxCount}. */
    int count(int a, String from, long maxCount) {
        JsonNode acc = json.element(root, "accessors", a, from);
        return (int) json.integer(acc, "count", "/accessors/" + a, 1, maxCount);
    }

    /**
     * Accessor {@code a} as floats ({@code count * components}), normalised integers mapped to
     * [0,1] or [-1,1] as the spec says, sparse substitutions applied.
     *
     * @param wantComponents the element type the attribute needs (3 for VEC3)
     * @param maxCount the most elements the caller accepts
     */
    float[] floats(int a, String from, int wantComponents, long maxCount) throws IOException {
        JsonNode acc = json.element(root, "accessors", a, from);
        String ptr = "/accessors/" + a;
        int count = (int) json.integer(acc, "count", ptr, 1, maxCount);
        String type = json.string(acc, "type", ptr);
        int comps = type == null ? 0 : components(type);
        if (comps != wantComponents) {
            throw json.error(
                    ptr + "/type",
                    "expected "
                            + (wantComponents == 1 ? "SCALAR" : "VEC" + wantComponents)
                            + ", got "
                            + type);
        }
        int ct = (int) json.integer(acc, "componentType", ptr, 0, 100000);
        int cs = componentSize(ct);
        if (cs == 0) {
            throw json.error(ptr + "/componentType", ct + " is no glTF component type");
        }
        boolean normalized = json.bool(acc, "normalized", ptr);
        if (ct == FLOAT && normalized) {
            throw json.error(ptr + "/normalized", "float accessors cannot be normalized");
        }
        View v = null;
        long off = 0;
        if (acc.get("bufferView") != null) {
            v = view(json.index(acc, "bufferView", ptr), ptr + "/bufferView");
            off = json.integer(acc, "byteOffset", ptr, 0, Integer.MAX_VALUE, 0);
            checkFits(v, off, count, cs * comps, cs, ptr);
        }
        float[] out = new float[count * comps];
        if (v != null) {
            read(v, off, count, comps, ct, cs, normalized, out, ptr);
        }
        JsonNode sparse = json.object(acc, "sparse", ptr);
        if (sparse != null) {
            applySparse(sparse, ptr + "/sparse", count, comps, ct, cs, normalized, out);
        }
        for (int i = 0; i < out.length; i++) {
            if (Float.isNaN(out[i]) || Float.isInfinite(out[i])) {
                throw json.error(ptr, "element " + (i / comps) + " is not a finite number");
            }
        }
        return out;
    }

    /** Checks that {@code count} elements starting at {@code off} lie inside the view. */
    private void checkFits(View v, long off, int count, int elem, int cs, String ptr) {
        if (off % cs != 0) {
            throw json.error(ptr + "/byteOffset", "not aligned to the component size " + cs);
        }
        long stride = v.stride == 0 ? elem : v.stride;
        if (stride < elem) {
            throw json.error(
                    ptr, "byteStride " + stride + " is less than an element of " + elem + " bytes");
        }
        long need = off + stride * (count - 1L) + elem;
        if (need > v.length) {
            throw json.error(
                    ptr + "/count",
                    count
                            + " elements need "
                            + need
                            + " bytes but the buffer view has "
                            + v.length);
        }
    }

    private void read(
            View v,
            long off,
            int count,
            int comps,
            int ct,
            int cs,
            boolean norm,
            float[] out,
            String ptr) {
        int elem = cs * comps;
        checkFits(v, off, count, elem, cs, ptr);
        long stride = v.stride == 0 ? elem : v.stride;
        ByteBuffer bb = ByteBuffer.wrap(v.data).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < count; i++) {
            int base = (int) (v.offset + off + stride * i);
            for (int c = 0; c < comps; c++) {
                out[i * comps + c] = component(bb, base + c * cs, ct, norm);
            }
        }
    }

    private static float component(ByteBuffer bb, int at, int ct, boolean norm) {
        switch (ct) {
            case FLOAT:
                return bb.getFloat(at);
            case BYTE:
                {
                    byte b = bb.get(at);
                    return norm ? Math.max(b / 127f, -1f) : b;
                }
            case UNSIGNED_BYTE:
                {
                    int b = bb.get(at) & 0xFF;
                    return norm ? b / 255f : b;
                }
            case SHORT:
                {
                    short s = bb.getShort(at);
                    return norm ? Math.max(s / 32767f, -1f) : s;
                }
            case UNSIGNED_SHORT:
                {
                    int s = bb.getShort(at) & 0xFFFF;
                    return norm ? s / 65535f : s;
                }
            default:
                {
                    long u = bb.getInt(at) & 0xFFFFFFFFL;
                    return norm ? (float) (u / 4294967295.0) : (float) u;
                }
        }
    }

    private void applySparse(
            JsonNode sparse,
            String ptr,
            int count,
            int comps,
            int ct,
            int cs,
            boolean norm,
            float[] out)
            throws IOException {
        int n = (int) json.integer(sparse, "count", ptr, 1, count);
        JsonNode ind = json.object(sparse, "indices", ptr);
        JsonNode val = json.object(sparse, "values", ptr);
        if (ind == null || val == null) {
            throw json.error(ptr, "needs indices and values");
        }
        int ict = (int) json.integer(ind, "componentType", ptr + "/indices", 0, 100000);
        if (ict != UNSIGNED_BYTE && ict != UNSIGNED_SHORT && ict != UNSIGNED_INT) {
            throw json.error(ptr + "/indices/componentType", "must be an unsigned integer type");
        }
        View iv =
                view(json.index(ind, "bufferView", ptr + "/indices"), ptr + "/indices/bufferView");
        int[] raw =
                readIndices(
                        iv,
                        json.integer(ind, "byteOffset", ptr + "/indices", 0, Integer.MAX_VALUE, 0),
                        n,
                        ict,
                        count,
                        ptr + "/indices");
        View vv = view(json.index(val, "bufferView", ptr + "/values"), ptr + "/values/bufferView");
        float[] values = new float[n * comps];
        // Sparse values are tightly packed whatever the view's stride says.
        View tight = new View(vv.data, vv.offset, vv.length, 0);
        read(
                tight,
                json.integer(val, "byteOffset", ptr + "/values", 0, Integer.MAX_VALUE, 0),
                n,
                comps,
                ct,
                cs,
                norm,
                values,
                ptr + "/values");
        for (int i = 0; i < n; i++) {
            if (i > 0 && raw[i] <= raw[i - 1]) {
                throw json.error(
                        ptr + "/indices", "index " + raw[i] + " at " + i + " does not increase");
            }
            System.arraycopy(values, i * comps, out, raw[i] * comps, comps);
        }
    }

    /** Reads {@code n} unsigned indices, each checked below {@code limit}. */
    private int[] readIndices(View v, long off, int n, int ct, int limit, String ptr) {
        int cs = componentSize(ct);
        if (off % cs != 0) {
            throw json.error(ptr + "/byteOffset", "not aligned to the component size " + cs);
        }
        long need = off + (long) cs * n;
        if (need > v.length) {
            throw json.error(
                    ptr,
                    n + " indices need " + need + " bytes but the buffer view has " + v.length);
        }
        int[] out = new int[n];
        ByteBuffer bb = ByteBuffer.wrap(v.data).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < n; i++) {
            int at = (int) (v.offset + off + (long) cs * i);
            long x =
                    switch (ct) {
                        case UNSIGNED_BYTE -> bb.get(at) & 0xFFL;
                        case UNSIGNED_SHORT -> bb.getShort(at) & 0xFFFFL;
                        default -> bb.getInt(at) & 0xFFFFFFFFL;
                    };
            if (x >= limit) {
                throw json.error(ptr, "index " + x + " at " + i + " is not below " + limit);
            }
            out[i] = (int) x;
        }
        return out;
    }

    /**
     * An index accessor (SCALAR, unsigned integer), each value checked below {@code vertexCount}.
     */
    int[] indices(int a, String from, int vertexCount) throws IOException {
        JsonNode acc = json.element(root, "accessors", a, from);
        String ptr = "/accessors/" + a;
        int count = (int) json.integer(acc, "count", ptr, 1, 3L * ModelLimits.MAX_TRIANGLES);
        if (!"SCALAR".equals(json.string(acc, "type", ptr))) {
            throw json.error(ptr + "/type", "indices must be SCALAR");
        }
        int ct = (int) json.integer(acc, "componentType", ptr, 0, 100000);
        if (ct != UNSIGNED_BYTE && ct != UNSIGNED_SHORT && ct != UNSIGNED_INT) {
            throw json.error(ptr + "/componentType", "indices must be an unsigned integer type");
        }
        if (json.object(acc, "sparse", ptr) != null) {
            // Sparse indices are legal but nobody writes them: read the dense result as floats.
            float[] f = floats(a, from, 1, 3L * ModelLimits.MAX_TRIANGLES);
            int[] out = new int[count];
            for (int i = 0; i < count; i++) {
                if (f[i] >= vertexCount) {
                    throw json.error(
                            ptr,
                            "index "
                                    + (long) f[i]
                                    + " at "
                                    + i
                                    + " is not below the vertex count "
                                    + vertexCount);
                }
                out[i] = (int) f[i];
            }
            return out;
        }
        if (acc.get("bufferView") == null) {
            return new int[count]; // all zeros, as the spec says of an accessor without data
        }
        View v = view(json.index(acc, "bufferView", ptr), ptr + "/bufferView");
        return readIndices(
                v,
                json.integer(acc, "byteOffset", ptr, 0, Integer.MAX_VALUE, 0),
                count,
                ct,
                vertexCount,
                ptr);
    }

    /** The bytes of buffer view {@code i} (for images). */
    byte[] viewBytes(int i, String from) throws IOException {
        View v = view(i, from);
        byte[] out = new byte[v.length];
        System.arraycopy(v.data, v.offset, out, 0, v.length);
        return out;
    }
}
