package org.mobiface.core.meshopt;

import org.mobiface.core.InvalidInputException;

/**
 * One compressed byte range of an {@code EXT_meshopt_compression} buffer view, with the names its
 * errors carry: the file ({@code source}) and where in it the stream was named ({@code field}, a
 * JSON pointer such as {@code /bufferViews/3/extensions/EXT_meshopt_compression}). Positions in
 * errors count from the start of the stream, so a user can find the byte with a hex viewer.
 *
 * <p>Immutable; the bytes are not copied and must not change while a decoder reads them.
 */
public final class MeshoptStream {
    final byte[] data;
    final int offset;
    final int length;
    private final String source;
    private final String field;

    /**
     * @throws IllegalArgumentException if the range lies outside {@code data} (a caller's bug)
     */
    public MeshoptStream(byte[] data, int offset, int length, String source, String field) {
        if (offset < 0 || length < 0 || offset > data.length - length) {
            throw new IllegalArgumentException(
                    "range " + offset + "+" + length + " outside " + data.length + " bytes");
        }
        this.data = data;
        this.offset = offset;
        this.length = length;
        this.source = source;
        this.field = field;
    }

    public int length() {
        return length;
    }

    /** An error at byte {@code at} of the stream (0 = its first byte). */
    InvalidInputException at(int at, String reason) {
        return InvalidInputException.inField(
                source, field, "byte " + at + " of the compressed stream: " + reason);
    }

    /** An error about the stream as a whole (its parameters or length). */
    InvalidInputException whole(String reason) {
        return InvalidInputException.inField(source, field, reason);
    }
}
