package org.mobiface.export.gltf;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import org.mobiface.core.format.ModelLimits;
import org.mobiface.core.meshopt.MeshoptDecoder;
import org.mobiface.core.meshopt.MeshoptStream;

/**
 * {@code EXT_meshopt_compression} on buffer views: checks the extension object against its parent
 * view as the specification requires and decodes the compressed range with the core's {@link
 * MeshoptDecoder}. The parent view's own buffer (often a placeholder without data, or a fallback)
 * is never read. Package-private; stateless.
 */
final class GltfMeshopt {
    static final String NAME = "EXT_meshopt_compression";

    private GltfMeshopt() {}

    /** The extension object of a buffer view, or null when the view is stored plainly. */
    static JsonNode of(GltfJson json, JsonNode view, String ptr) {
        JsonNode ext = json.object(view, "extensions", ptr);
        return ext == null ? null : json.object(ext, NAME, ptr + "/extensions");
    }

    /**
     * The decoded bytes of buffer view {@code ptr}: exactly the parent's {@code byteLength}.
     *
     * @param acc reads the buffer that holds the compressed bytes
     */
    static byte[] decode(
            GltfJson json,
            String source,
            JsonNode view,
            JsonNode ext,
            String ptr,
            GltfAccessors acc)
            throws IOException {
        String eptr = ptr + "/extensions/" + NAME;
        int bi = json.index(ext, "buffer", eptr);
        byte[] buffer = acc.buffer(bi, eptr + "/buffer");
        long declared =
                json.integer(acc.bufferJson(bi), "byteLength", "/buffers/" + bi, 1, Long.MAX_VALUE);
        long off = json.integer(ext, "byteOffset", eptr, 0, Integer.MAX_VALUE, 0);
        long len = json.integer(ext, "byteLength", eptr, 1, Integer.MAX_VALUE);
        if (off + len > declared) {
            throw json.error(
                    eptr,
                    "bytes " + off + ".." + (off + len) + " run past the buffer's " + declared);
        }
        int stride = (int) json.integer(ext, "byteStride", eptr, 1, 256);
        int count = (int) json.integer(ext, "count", eptr, 1, Integer.MAX_VALUE);
        String mode = json.string(ext, "mode", eptr);
        if (mode == null) {
            throw json.error(eptr + "/mode", "required (ATTRIBUTES, TRIANGLES or INDICES)");
        }
        String filter = json.string(ext, "filter", eptr);
        long parentLength = json.integer(view, "byteLength", ptr, 1, Integer.MAX_VALUE);
        if (parentLength != (long) stride * count) {
            throw json.error(
                    ptr + "/byteLength",
                    parentLength
                            + " but the compressed data holds "
                            + count
                            + " elements of "
                            + stride
                            + " bytes");
        }
        if (parentLength > ModelLimits.MAX_FILE_BYTES) {
            throw json.error(
                    ptr + "/byteLength",
                    "decodes to "
                            + parentLength
                            + " bytes, more than the limit of "
                            + ModelLimits.MAX_FILE_BYTES);
        }
        long parentStride = json.integer(view, "byteStride", ptr, 1, 256, 0);
        if (parentStride != 0 && parentStride != stride) {
            throw json.error(
                    ptr + "/byteStride", parentStride + " but " + NAME + " says " + stride);
        }
        return MeshoptDecoder.decode(
                mode,
                filter,
                count,
                stride,
                new MeshoptStream(buffer, (int) off, (int) len, source, eptr));
    }
}
