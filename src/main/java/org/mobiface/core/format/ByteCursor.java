package org.mobiface.core.format;

import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import org.mobiface.core.InvalidInputException;

/**
 * Reads big-endian values from a byte array, checking every read against the end and reporting
 * problems as {@link InvalidInputException}s that name the absolute byte offset in the file. Every
 * count a caller is about to allocate for goes through {@link #requireCount} first, so a count that
 * lies can never allocate more than the file could hold.
 *
 * <p>Not thread-safe (it is a position in a buffer).
 */
final class ByteCursor {
    private final String source;
    private final byte[] buf;
    private final int end;

    /** File offset of buf[0]. */
    private final long fileOffset;

    private int pos;

    ByteCursor(String source, byte[] buf, int start, int end, long fileOffset) {
        this.source = source;
        this.buf = buf;
        this.pos = start;
        this.end = end;
        this.fileOffset = fileOffset;
    }

    /** The file offset of the next byte. */
    long offset() {
        return fileOffset + pos;
    }

    int remaining() {
        return end - pos;
    }

    InvalidInputException error(long at, String reason) {
        return InvalidInputException.inField(source, "byte " + at, reason);
    }

    InvalidInputException error(String reason) {
        return error(offset(), reason);
    }

    private void need(int n, String what) {
        if (n > end - pos) {
            throw error(
                    "truncated: data ends inside "
                            + what
                            + " (needs "
                            + n
                            + " bytes, "
                            + (end - pos)
                            + " left)");
        }
    }

    int u8(String what) {
        need(1, what);
        return buf[pos++] & 0xFF;
    }

    int u16(String what) {
        need(2, what);
        int v = ((buf[pos] & 0xFF) << 8) | (buf[pos + 1] & 0xFF);
        pos += 2;
        return v;
    }

    short s16(String what) {
        return (short) u16(what);
    }

    /** An unsigned 32-bit value. */
    long u32(String what) {
        need(4, what);
        return s32Unchecked() & 0xFFFFFFFFL;
    }

    int s32(String what) {
        need(4, what);
        return s32Unchecked();
    }

    private int s32Unchecked() {
        int v =
                ((buf[pos] & 0xFF) << 24)
                        | ((buf[pos + 1] & 0xFF) << 16)
                        | ((buf[pos + 2] & 0xFF) << 8)
                        | (buf[pos + 3] & 0xFF);
        pos += 4;
        return v;
    }

    /** A finite float32 with magnitude at most {@code maxAbs}. */
    float f32(String what, double maxAbs) {
        long at = offset();
        float f = Float.intBitsToFloat(s32(what));
        if (Float.isNaN(f) || Float.isInfinite(f)) {
            throw error(at, what + " is " + f + ", expected a finite number");
        }
        if (Math.abs(f) > maxAbs) {
            throw error(at, what + " is " + f + ", beyond the limit " + maxAbs);
        }
        return f;
    }

    /**
     * Reads a count of elements and checks it against the format's limit and against the bytes left
     * (each element takes at least {@code minBytesEach}), before anyone allocates for it.
     */
    int requireCount(long count, long at, long limit, int minBytesEach, String what) {
        if (count > limit) {
            throw error(at, what + " count " + count + " exceeds the limit " + limit);
        }
        if (count * minBytesEach > remaining()) {
            throw error(
                    at,
                    what
                            + " count "
                            + count
                            + " needs at least "
                            + count * minBytesEach
                            + " bytes, "
                            + remaining()
                            + " left");
        }
        return (int) count;
    }

    /** A u16 byte length and that many bytes of strict UTF-8. */
    String string(String what, int maxBytes) {
        long at = offset();
        int n = u16(what + " length");
        if (n > maxBytes) {
            throw error(at, what + " is " + n + " bytes long, limit " + maxBytes);
        }
        need(n, what);
        CharsetDecoder dec =
                StandardCharsets.UTF_8
                        .newDecoder()
                        .onMalformedInput(CodingErrorAction.REPORT)
                        .onUnmappableCharacter(CodingErrorAction.REPORT);
        try {
            String s = dec.decode(ByteBuffer.wrap(buf, pos, n)).toString();
            pos += n;
            return s;
        } catch (CharacterCodingException e) {
            throw error(at, what + " is not valid UTF-8");
        }
    }

    /** An unsigned LEB128 value of at most 5 bytes that fits in 31 bits. */
    int varint(String what) {
        long at = offset();
        long v = 0;
        for (int shift = 0; shift < 35; shift += 7) {
            int b = u8(what);
            v |= (long) (b & 0x7F) << shift;
            if ((b & 0x80) == 0) {
                if (v > Integer.MAX_VALUE) {
                    break;
                }
                return (int) v;
            }
        }
        throw error(at, what + " is not a varint below 2^31");
    }
}
