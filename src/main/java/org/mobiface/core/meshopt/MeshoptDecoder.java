package org.mobiface.core.meshopt;

/**
 * Decodes {@code EXT_meshopt_compression} buffer views: the bytes a glTF loader would have read
 * from an uncompressed view, from the compressed range the extension names. Pure Java and
 * platform-neutral, so the Android app reads gltfpack-optimised avatars too; written from the
 * ratified specification (KhronosGroup/glTF, extensions/2.0/Vendor/EXT_meshopt_compression,
 * Appendices A and B), not from meshoptimizer's code. Tests check it against meshoptimizer's own
 * encoder and native decoder.
 *
 * <p>{@link #decode} checks the extension's own rules first (mode and filter names, stride per mode
 * and filter, count), then runs the codec ({@link VertexCodec}, {@link IndexCodec}) and the filter
 * ({@link MeshoptFilters}). A problem is an {@link org.mobiface.core.InvalidInputException} naming
 * the stream and, for a corrupt stream, the byte where decoding broke.
 *
 * <p>Stateless and thread-safe.
 */
public final class MeshoptDecoder {
    /** Largest decoded view accepted, in bytes (the glTF reader's file limit is smaller). */
    public static final int MAX_DECODED_BYTES = Integer.MAX_VALUE - 8;

    private MeshoptDecoder() {}

    /**
     * Decodes one stream.
     *
     * @param mode {@code ATTRIBUTES}, {@code TRIANGLES} or {@code INDICES}
     * @param filter {@code NONE}, {@code OCTAHEDRAL}, {@code QUATERNION}, {@code EXPONENTIAL}, or
     *     null for none
     * @param count elements (vertices, or indices for the index modes)
     * @param stride bytes per element
     * @return {@code count * stride} decoded bytes
     */
    public static byte[] decode(
            String mode, String filter, int count, int stride, MeshoptStream s) {
        String f = filter == null ? "NONE" : filter;
        if (count < 1) {
            throw s.whole("count " + count + " must be at least 1");
        }
        if ((long) count * stride > MAX_DECODED_BYTES) {
            throw s.whole(count + " elements of " + stride + " bytes are too many");
        }
        byte[] out = new byte[count * stride];
        switch (mode) {
            case "ATTRIBUTES":
                if (stride < 4 || stride > 256 || stride % 4 != 0) {
                    throw s.whole(
                            "byteStride "
                                    + stride
                                    + " of ATTRIBUTES must be 4..256 and a multiple of 4");
                }
                checkFilter(f, stride, s);
                VertexCodec.decode(out, count, stride, s);
                switch (f) {
                    case "OCTAHEDRAL" -> MeshoptFilters.octahedral(out, count, stride);
                    case "QUATERNION" -> MeshoptFilters.quaternion(out, count);
                    case "EXPONENTIAL" -> MeshoptFilters.exponential(out, count, stride);
                    default -> {}
                }
                return out;
            case "TRIANGLES":
            case "INDICES":
                if (stride != 2 && stride != 4) {
                    throw s.whole("byteStride " + stride + " of " + mode + " must be 2 or 4");
                }
                if (!f.equals("NONE")) {
                    throw s.whole("filter " + f + " cannot apply to " + mode);
                }
                if (mode.equals("TRIANGLES")) {
                    IndexCodec.decodeTriangles(out, count, stride, s);
                } else {
                    IndexCodec.decodeSequence(out, count, stride, s);
                }
                return out;
            default:
                throw s.whole("mode " + mode + " is not ATTRIBUTES, TRIANGLES or INDICES");
        }
    }

    private static void checkFilter(String f, int stride, MeshoptStream s) {
        switch (f) {
            case "NONE", "EXPONENTIAL" -> {}
            case "OCTAHEDRAL" -> {
                if (stride != 4 && stride != 8) {
                    throw s.whole("filter OCTAHEDRAL needs byteStride 4 or 8, not " + stride);
                }
            }
            case "QUATERNION" -> {
                if (stride != 8) {
                    throw s.whole("filter QUATERNION needs byteStride 8, not " + stride);
                }
            }
            default ->
                    throw s.whole(
                            "filter " + f + " is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL");
        }
    }

    /** Decodes an attribute stream without filter (tests and benchmarks call the codecs alone). */
    public static byte[] decodeVertices(int count, int stride, MeshoptStream s) {
        return decode("ATTRIBUTES", "NONE", count, stride, s);
    }
}
