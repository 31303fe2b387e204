package org.mobiface.core.meshopt;

/**
 * Mode 0 of {@code EXT_meshopt_compression} ("attributes"): decodes a stream of {@code count}
 * elements of {@code stride} bytes, written from the specification (KhronosGroup/glTF,
 * extensions/2.0/Vendor/EXT_meshopt_compression, Appendix A, "Mode 0: attributes").
 *
 * <p>The stream is a header byte {@code 0xa0}, attribute blocks, and a tail holding the baseline
 * element (the last {@code stride} bytes of a tail of {@code max(32, stride)} bytes). A block holds
 * up to {@code min((8192 / stride) & ~15, 256)} elements, stored byte position by byte position
 * ("deinterleaved"): for each of the {@code stride} bytes, two header bits per group of 16 elements
 * then the groups' deltas. A delta is the zigzag-coded 8-bit difference from the same byte of the
 * previous element (the baseline for the very first), kept as 0 (all zero), 2 or 4 bits with a
 * sentinel meaning "a full byte follows", or 8 bits.
 *
 * <p>Only version 0 exists in the ratified extension; meshoptimizer's newer version 1 ({@code
 * 0xa1}, used by {@code KHR_meshopt_compression}) is refused by name.
 *
 * <p>Every read is checked against the bytes before the tail, and the blocks must end exactly where
 * the tail starts, so a truncated stream is always an error; a changed byte may decode to other
 * data (the format has no checksum) but never reads outside the stream. Stateless and thread-safe;
 * allocates one 16-byte scratch array per call.
 */
final class VertexCodec {
    static final int HEADER = 0xa0;
    private static final int TAIL_MIN = 32;

    private VertexCodec() {}

    /** Largest elements per block for a stride (a multiple of 16, at most 256). */
    static int blockElements(int stride) {
        return Math.min((8192 / stride) & ~15, 256);
    }

    /**
     * Decodes into {@code out} ({@code count * stride} bytes from 0).
     *
     * @param stride 1..256 (the extension further requires a multiple of 4; checked by the caller)
     */
    static void decode(byte[] out, int count, int stride, MeshoptStream s) {
        byte[] d = s.data;
        int start = s.offset;
        int tail = Math.max(TAIL_MIN, stride);
        if (s.length < 1 + tail) {
            throw s.whole(
                    s.length
                            + " bytes is too short for an attribute stream of stride "
                            + stride
                            + " (header and a tail of "
                            + tail
                            + " bytes)");
        }
        int header = d[start] & 0xFF;
        if (header != HEADER) {
            throw s.at(
                    0,
                    (header & 0xF0) == 0xa0
                            ? "vertex codec version "
                                    + (header & 0x0F)
                                    + " is not part of EXT_meshopt_compression (only version 0)"
                            : String.format("header 0x%02x, expected 0xa0 (attributes)", header));
        }
        int end = start + s.length - tail; // blocks must stop here
        byte[] last = new byte[stride];
        System.arraycopy(d, start + s.length - stride, last, 0, stride);
        byte[] deltas = new byte[16];
        int pos = start + 1;
        int perBlock = blockElements(stride);
        for (int first = 0; first < count; first += perBlock) {
            int n = Math.min(perBlock, count - first);
            int groups = (n + 15) >>> 4;
            int headerBytes = (groups + 3) >>> 2;
            for (int k = 0; k < stride; k++) {
                if (pos + headerBytes > end) {
                    throw s.at(pos - start, "block header runs into the tail");
                }
                int bits = pos;
                pos += headerBytes;
                int p = last[k];
                int o = first * stride + k;
                for (int g = 0; g < groups; g++) {
                    int mode = (d[bits + (g >>> 2)] >>> ((g & 3) << 1)) & 3;
                    pos = group(d, pos, end, mode, deltas, s, start);
                    int m = Math.min(16, n - (g << 4));
                    for (int i = 0; i < m; i++) {
                        int z = deltas[i] & 0xFF;
                        p += (z & 1) != 0 ? ~(z >>> 1) : (z >>> 1);
                        out[o] = (byte) p;
                        o += stride;
                    }
                }
                last[k] = (byte) p;
            }
        }
        if (pos != end) {
            throw s.at(
                    pos - start,
                    (end - pos) + " bytes left over between the last block and the tail");
        }
    }

    /** Reads one group's 16 zigzag deltas into {@code out}; returns the next position. */
    private static int group(
            byte[] d, int pos, int end, int mode, byte[] out, MeshoptStream s, int start) {
        switch (mode) {
            case 0:
                java.util.Arrays.fill(out, (byte) 0);
                return pos;
            case 3:
                if (pos + 16 > end) {
                    throw s.at(pos - start, "16 byte deltas run into the tail");
                }
                System.arraycopy(d, pos, out, 0, 16);
                return pos + 16;
            case 1:
                { // 2-bit deltas, four to a byte, the first in the high bits; 3 escapes
                    if (pos + 4 > end) {
                        throw s.at(pos - start, "2-bit deltas run into the tail");
                    }
                    int extra = pos + 4;
                    for (int i = 0; i < 16; i += 4) {
                        int b = d[pos + (i >>> 2)] & 0xFF;
                        for (int shift = 6, k = i; shift >= 0; shift -= 2, k++) {
                            int v = (b >>> shift) & 3;
                            if (v == 3) {
                                if (extra >= end) {
                                    throw s.at(extra - start, "escaped delta runs into the tail");
                                }
                                v = d[extra++] & 0xFF;
                            }
                            out[k] = (byte) v;
                        }
                    }
                    return extra;
                }
            default:
                { // 4-bit deltas, two to a byte, the first in the high nibble; 15 escapes
                    if (pos + 8 > end) {
                        throw s.at(pos - start, "4-bit deltas run into the tail");
                    }
                    int extra = pos + 8;
                    for (int i = 0; i < 16; i += 2) {
                        int b = d[pos + (i >>> 1)] & 0xFF;
                        int hi = b >>> 4, lo = b & 15;
                        if (hi == 15) {
                            if (extra >= end) {
                                throw s.at(extra - start, "escaped delta runs into the tail");
                            }
                            hi = d[extra++] & 0xFF;
                        }
                        if (lo == 15) {
                            if (extra >= end) {
                                throw s.at(extra - start, "escaped delta runs into the tail");
                            }
                            lo = d[extra++] & 0xFF;
                        }
                        out[i] = (byte) hi;
                        out[i + 1] = (byte) lo;
                    }
                    return extra;
                }
        }
    }
}
