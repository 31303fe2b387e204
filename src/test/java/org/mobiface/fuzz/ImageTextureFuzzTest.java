package org.mobiface.fuzz;

import java.io.ByteArrayInputStream;
import java.util.Iterator;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import org.mobiface.core.format.ModelLimits;
import org.mobiface.export.ImageTextures;

/**
 * A model's texture image on any bytes: the decoder the glTF and OBJ readers use for PNG, JPEG and
 * WebP (TwelveMonkeys' pure-Java WebP reader, for EXT_texture_webp), seeded with each.
 *
 * <p>Decoding is linear in the pixels an image declares, and a tiny file may rightly declare a
 * large image (a lossless WebP of one colour is a few bytes whatever its size: a 118-byte one of
 * 528×2817 pixels takes 1.1 s, found by a long run). {@code ImageTextures} bounds the pixels
 * ({@code ModelLimits}) and the heap they need; the time contract here is the reader's second plus
 * {@link #NANOS_PER_PIXEL} per declared pixel, so a blow-up beyond linear still fails.
 */
class ImageTextureFuzzTest {
    /** CPU a decode may take per declared pixel, beyond the contract's second. */
    static final long NANOS_PER_PIXEL = 1_000;

    @ReaderFuzzTest
    void image(byte[] input) throws Exception {
        // Beyond the limit the reader refuses the header before decoding, so the allowance stops
        // there (and 16449552 x 603979788 declared pixels would overflow the nanoseconds).
        long pixels = Math.min(declaredPixels(input), ModelLimits.MAX_TEXTURE_PIXELS);
        ReaderContract.holds(
                () -> ImageTextures.INSTANCE.decode("fuzz-texture", input),
                pixels * NANOS_PER_PIXEL);
    }

    /** Width × height from the image's header, 0 when no reader can tell; outside the timing. */
    private static long declaredPixels(byte[] input) {
        try (ImageInputStream in =
                ImageIO.createImageInputStream(new ByteArrayInputStream(input))) {
            Iterator<ImageReader> readers = in == null ? null : ImageIO.getImageReaders(in);
            if (readers == null || !readers.hasNext()) {
                return 0;
            }
            ImageReader r = readers.next();
            try {
                r.setInput(in, true, true);
                return Math.max(0, (long) r.getWidth(0) * r.getHeight(0));
            } finally {
                r.dispose();
            }
        } catch (Exception | StackOverflowError e) {
            return 0;
        }
    }
}
