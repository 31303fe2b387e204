package org.mobiface.export;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.Iterator;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.format.ModelLimits;
import org.mobiface.core.format.TextureCodec;
import org.mobiface.core.mesh.TextureImage;

/**
 * The desktop's {@link TextureCodec}: PNG, JPEG and WebP (anything javax.imageio reads, WebP
 * through TwelveMonkeys) to {@link TextureImage} and PNG back. The image size is read from the
 * header and checked against {@link ModelLimits} before any pixel is decoded, so a small file
 * cannot ask for gigabytes; reading past the file's end is bounded ({@link BoundedImageInput}), so
 * a short one cannot cost seconds.
 *
 * <p>Thread-safe (each call uses its own reader and writer; the disk cache is off).
 */
public final class ImageTextures implements TextureCodec {
    /** The shared instance. */
    public static final ImageTextures INSTANCE = new ImageTextures();

    static {
        ImageIO.setUseCache(false);
    }

    private ImageTextures() {}

    @Override
    public TextureImage decode(String name, byte[] data) {
        WebpContainer webp = checkWebpContainer(name, data);
        // Bytes past the RIFF size are not part of the file (see WebpContainer#length).
        byte[] image =
                webp.length() < data.length ? java.util.Arrays.copyOf(data, webp.length()) : data;
        try (ImageInputStream in = new BoundedImageInput(image)) {
            Iterator<ImageReader> readers = ImageIO.getImageReaders(in);
            if (!readers.hasNext()) {
                throw InvalidInputException.of(
                        name,
                        "not an image format this platform reads (PNG, JPEG or WebP expected)");
            }
            ImageReader reader = readers.next();
            try {
                reader.setInput(in, true, true);
                int w = reader.getWidth(0);
                int h = reader.getHeight(0);
                if (w <= 0
                        || h <= 0
                        || w > ModelLimits.MAX_TEXTURE_SIDE
                        || h > ModelLimits.MAX_TEXTURE_SIDE
                        || (long) w * h > ModelLimits.MAX_TEXTURE_PIXELS) {
                    throw InvalidInputException.of(
                            name,
                            "image of "
                                    + w
                                    + "x"
                                    + h
                                    + " pixels exceeds the limit of "
                                    + ModelLimits.MAX_TEXTURE_PIXELS);
                }
                checkHeap(name, w, h, webp.lossy());
                BufferedImage img = reader.read(0);
                int[] argb = img.getRGB(0, 0, w, h, null, 0, w);
                return new TextureImage(name, w, h, argb);
            } finally {
                reader.dispose();
            }
        } catch (IOException e) {
            throw InvalidInputException.of(name, "unreadable image: " + e.getMessage())
                    .withCause(e);
        } catch (InvalidInputException e) {
            throw e;
        } catch (RuntimeException e) {
            // javax.imageio's decoders throw assorted unchecked exceptions on corrupt data
            // (IllegalArgumentException, IndexOutOfBounds, NegativeArraySize...): all mean a bad
            // file.
            throw InvalidInputException.of(
                            name, "corrupt image (" + e.getClass().getSimpleName() + ")")
                    .withCause(e);
        }
    }

    /**
     * What {@link #checkWebpContainer} found.
     *
     * @param length the bytes that are the file: for a WebP file, what its RIFF header declares.
     *     The WebP reader would read a chunk past it, unchecked (a 12-byte RIFF followed by a VP8
     *     chunk of 12288x5122 pixels, found by a one-hour run of {@code ImageTextureFuzzTest}, ran
     *     a 256 MB heap out, as its lossy image was never counted as lossy), so only these bytes
     *     are decoded. Other formats: the whole file.
     * @param lossy whether the file is a WebP holding a lossy (VP8) image
     */
    record WebpContainer(int length, boolean lossy) {}

    /**
     * A WebP file's RIFF container must hold what it declares: the RIFF size and every chunk's size
     * within the file. The WebP reader trusts them and allocates by them (a 37-byte file declaring
     * a 2 GB VP8 chunk, found by {@code ImageTextureFuzzTest}, ran the heap out), so they are
     * checked here first, once. Other formats pass through.
     */
    static WebpContainer checkWebpContainer(String name, byte[] data) {
        if (data.length < 12 || !ascii(data, 0, "RIFF") || !ascii(data, 8, "WEBP")) {
            return new WebpContainer(data.length, false);
        }
        boolean lossy = false;
        boolean image = false;
        long riff = le32(data, 4) + 8;
        if (riff > data.length) {
            throw InvalidInputException.of(
                    name,
                    "truncated WebP: its RIFF header declares "
                            + riff
                            + " bytes, the file has "
                            + data.length);
        }
        int at = 12;
        while (at < riff) {
            if (at + 8 > riff) {
                throw InvalidInputException.of(
                        name, "corrupt WebP: a chunk header is cut off at byte " + at);
            }
            long size = le32(data, at + 4);
            if (size > riff - at - 8) {
                throw InvalidInputException.of(
                        name,
                        "corrupt WebP: chunk '"
                                + new String(data, at, 4, StandardCharsets.ISO_8859_1)
                                + "' at byte "
                                + at
                                + " declares "
                                + size
                                + " bytes, "
                                + (riff - at - 8)
                                + " remain");
            }
            lossy |= ascii(data, at, "VP8 ");
            image |= ascii(data, at, "VP8 ") || ascii(data, at, "VP8L") || ascii(data, at, "VP8X");
            at += 8 + (int) size + (int) (size & 1); // payloads are padded to an even length
        }
        if (!image) {
            throw InvalidInputException.of(
                    name,
                    "corrupt WebP: no image chunk (VP8, VP8L or VP8X) within the "
                            + riff
                            + " bytes its RIFF header declares");
        }
        return new WebpContainer((int) riff, lossy);
    }

    /**
     * Heap the decode takes per pixel: the decoded image, its ARGB copy and the {@link
     * TextureImage}'s own copy (4 bytes each), and a decoder's working rows (about 4 more); for a
     * lossy WebP, TwelveMonkeys' VP8 decoder keeps every macroblock's sub-blocks for the whole
     * frame (measured 66 to 131 MB per megapixel, so 128 bytes a pixel).
     */
    static final int BYTES_PER_PIXEL = 16;

    static final int LOSSY_WEBP_BYTES_PER_PIXEL = 128;

    /** Refuses, in one line, an image this JVM's heap cannot decode, instead of running it out. */
    private static void checkHeap(String name, int w, int h, boolean lossyWebp) {
        long need = (long) w * h * (lossyWebp ? LOSSY_WEBP_BYTES_PER_PIXEL : BYTES_PER_PIXEL);
        Runtime rt = Runtime.getRuntime();
        long free = rt.maxMemory() - (rt.totalMemory() - rt.freeMemory());
        if (need > free) {
            System.gc(); // garbage counts as used until collected; ask once before refusing
            free = rt.maxMemory() - (rt.totalMemory() - rt.freeMemory());
        }
        if (need > free) {
            throw InvalidInputException.of(
                    name,
                    "a "
                            + w
                            + "x"
                            + h
                            + (lossyWebp ? " lossy WebP" : " image")
                            + " needs about "
                            + (need >> 20)
                            + " MB of heap to decode and "
                            + (free >> 20)
                            + " MB are free (raise -Xmx, or use a smaller texture"
                            + (lossyWebp ? " or a PNG or lossless WebP)" : ")"));
        }
    }

    private static boolean ascii(byte[] d, int at, String s) {
        for (int i = 0; i < s.length(); i++) {
            if (d[at + i] != s.charAt(i)) {
                return false;
            }
        }
        return true;
    }

    private static long le32(byte[] d, int at) {
        return (d[at] & 0xFFL)
                | (d[at + 1] & 0xFFL) << 8
                | (d[at + 2] & 0xFFL) << 16
                | (d[at + 3] & 0xFFL) << 24;
    }

    @Override
    public byte[] encode(TextureImage image) {
        int w = image.width();
        int h = image.height();
        int[] argb = image.pixels();
        boolean opaque = true;
        for (int p : argb) {
            opaque &= (p >>> 24) == 0xFF;
        }
        BufferedImage img =
                new BufferedImage(
                        w, h, opaque ? BufferedImage.TYPE_INT_RGB : BufferedImage.TYPE_INT_ARGB);
        img.setRGB(0, 0, w, h, argb, 0, w);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            if (!ImageIO.write(img, "png", out)) {
                throw new IllegalStateException("no PNG writer in this Java runtime");
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out.toByteArray();
    }
}
