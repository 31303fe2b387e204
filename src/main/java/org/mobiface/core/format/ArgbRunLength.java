package org.mobiface.core.format;

import java.io.ByteArrayOutputStream;

/**
 * A lossless run-length code for ARGB pixels, PackBits-style over 32-bit pixels: a header byte h
 * &lt; 128 is followed by h+1 literal pixels; h ≥ 128 by one pixel repeated h−126 times (2..129).
 * Pixels are big-endian ARGB. Good for the flat regions of a handset face texture; photographic
 * textures stay raw (the writer keeps whichever is smaller).
 *
 * <p>Stateless and thread-safe.
 */
final class ArgbRunLength {
    static final int MAX_LITERAL = 128;
    static final int MAX_RUN = 129;

    private ArgbRunLength() {}

    static byte[] encode(int[] px) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        int i = 0;
        int n = px.length;
        while (i < n) {
            int run = 1;
            while (i + run < n && run < MAX_RUN && px[i + run] == px[i]) {
                run++;
            }
            if (run >= 2) {
                out.write(run + 126);
                writePixel(out, px[i]);
                i += run;
                continue;
            }
            // Literals until the next pair of equal pixels (a run is cheaper from there).
            int lit = 1;
            while (i + lit < n
                    && lit < MAX_LITERAL
                    && !(i + lit + 1 < n && px[i + lit] == px[i + lit + 1])) {
                lit++;
            }
            out.write(lit - 1);
            for (int k = 0; k < lit; k++) {
                writePixel(out, px[i + k]);
            }
            i += lit;
        }
        return out.toByteArray();
    }

    /**
     * Decodes exactly {@code pixels} pixels from exactly {@code dataLength} bytes at the cursor;
     * the caller has bounded {@code pixels}, so the allocation is bounded too.
     */
    static int[] decode(ByteCursor in, int pixels, int dataLength, String what) {
        long start = in.offset();
        if (dataLength > in.remaining()) {
            throw in.error(what + " claims " + dataLength + " bytes, " + in.remaining() + " left");
        }
        int[] px = new int[pixels];
        int i = 0;
        while (i < pixels) {
            if (in.offset() - start >= dataLength) {
                throw in.error(what + " ends after " + i + " of " + pixels + " pixels");
            }
            long at = in.offset();
            int h = in.u8(what);
            int n = h < 128 ? h + 1 : h - 126;
            if (n > pixels - i) {
                throw in.error(at, what + " packet of " + n + " pixels overruns the image");
            }
            if (h < 128) {
                for (int k = 0; k < n; k++) {
                    px[i++] = in.s32(what);
                }
            } else {
                int p = in.s32(what);
                for (int k = 0; k < n; k++) {
                    px[i++] = p;
                }
            }
        }
        if (in.offset() - start != dataLength) {
            throw in.error(
                    what + " used " + (in.offset() - start) + " bytes, header said " + dataLength);
        }
        return px;
    }

    private static void writePixel(ByteArrayOutputStream out, int p) {
        out.write(p >>> 24);
        out.write(p >>> 16);
        out.write(p >>> 8);
        out.write(p);
    }
}
