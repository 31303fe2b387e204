package org.mobiface.export;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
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
        try (ImageInputStream in = new BoundedImageInput(data)) {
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
