package org.mobiface.export;

import java.io.EOFException;
import java.io.IOException;
import javax.imageio.IIOException;
import javax.imageio.stream.ImageInputStreamImpl;

/**
 * An image file in memory as javax.imageio reads it, with a bound on reading past its end.
 *
 * <p>TwelveMonkeys' WebP bit reader refills its buffer a byte at a time and takes each {@link
 * EOFException} past the end as "no more bytes" and goes on decoding. A 77-byte lossless WebP that
 * declares 4033×9 pixels (found by {@code ImageTextureFuzzTest}) costs one exception with a stack
 * trace per refill for every pixel: seconds of CPU. Here the first {@link #EOF_LIMIT} reads past
 * the end throw one shared exception without a stack trace (a decoder's look-ahead at the end of a
 * good file costs nothing), and the next one throws an {@link IIOException} that no decoder
 * mistakes for the end of the file, so the read fails at once.
 *
 * <p>Not thread-safe, like every ImageInputStream.
 */
final class BoundedImageInput extends ImageInputStreamImpl {
    /** Reads past the end tolerated before the file counts as truncated. */
    static final int EOF_LIMIT = 4096;

    private static final EOFException END =
            new EOFException("end of image data") {
                @Override
                public synchronized Throwable fillInStackTrace() {
                    return this; // shared and thrown often: no stack trace to fill
                }
            };

    private final byte[] data;
    private int pastEnd;

    BoundedImageInput(byte[] data) {
        this.data = data;
    }

    @Override
    public int read() throws IOException {
        checkClosed();
        bitOffset = 0;
        if (streamPos >= data.length) {
            return -1;
        }
        return data[(int) streamPos++] & 0xFF;
    }

    @Override
    public int read(byte[] b, int off, int len) throws IOException {
        checkClosed();
        if (off < 0 || len < 0 || off + len > b.length || off + len < 0) {
            throw new IndexOutOfBoundsException("off " + off + ", len " + len);
        }
        bitOffset = 0;
        if (len == 0) {
            return 0;
        }
        if (streamPos >= data.length) {
            return -1;
        }
        int n = (int) Math.min(len, data.length - streamPos);
        System.arraycopy(data, (int) streamPos, b, off, n);
        streamPos += n;
        return n;
    }

    @Override
    public byte readByte() throws IOException {
        int b = read();
        if (b >= 0) {
            return (byte) b;
        }
        if (++pastEnd > EOF_LIMIT) {
            throw new IIOException(
                    "the image data ends before the image does ("
                            + data.length
                            + " bytes, read past their end "
                            + EOF_LIMIT
                            + " times)");
        }
        throw END;
    }

    @Override
    public long length() {
        return data.length;
    }
}
