package org.mobiface.emulator.gl;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.mobiface.core.render.LightRig;

/** Measurements on rendered frames for the renderer tests. */
public final class ImageMeasures {
    private ImageMeasures() {}

    /** The clear colour the renderers use. */
    public static int background() {
        return LightRig.backgroundArgb();
    }

    /** Whether a pixel differs from the background by more than 24 in some channel. */
    public static boolean isForeground(int argb) {
        int bg = background();
        for (int s = 0; s < 24; s += 8) {
            if (Math.abs((argb >> s & 255) - (bg >> s & 255)) > 24) {
                return true;
            }
        }
        return false;
    }

    public static int foregroundCount(BufferedImage img, int x0, int y0, int x1, int y1) {
        int n = 0;
        for (int y = y0; y < y1; y++) {
            for (int x = x0; x < x1; x++) {
                if (isForeground(img.getRGB(x, y))) {
                    n++;
                }
            }
        }
        return n;
    }

    public static int foregroundCount(BufferedImage img) {
        return foregroundCount(img, 0, 0, img.getWidth(), img.getHeight());
    }

    /** Centroid {x, y} of the foreground pixels. */
    public static double[] foregroundCentroid(BufferedImage img) {
        double sx = 0;
        double sy = 0;
        long n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                if (isForeground(img.getRGB(x, y))) {
                    sx += x;
                    sy += y;
                    n++;
                }
            }
        }
        return new double[] {sx / n, sy / n};
    }

    /** Pixels in the rows [y0, y1) whose colour differs by more than 24 in some channel. */
    public static int changedPixels(BufferedImage a, BufferedImage b, int y0, int y1) {
        int n = 0;
        for (int y = y0; y < y1; y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                int p = a.getRGB(x, y);
                int q = b.getRGB(x, y);
                for (int s = 0; s < 24; s += 8) {
                    if (Math.abs((p >> s & 255) - (q >> s & 255)) > 24) {
                        n++;
                        break;
                    }
                }
            }
        }
        return n;
    }

    /** Peak signal-to-noise ratio over the RGB channels, in dB (infinite for equal images). */
    public static double psnr(BufferedImage a, BufferedImage b) {
        double se = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                int p = a.getRGB(x, y);
                int q = b.getRGB(x, y);
                for (int s = 0; s < 24; s += 8) {
                    double d = (p >> s & 255) - (q >> s & 255);
                    se += d * d;
                }
            }
        }
        double mse = se / (3.0 * a.getWidth() * a.getHeight());
        return mse == 0 ? Double.POSITIVE_INFINITY : 10 * Math.log10(255.0 * 255.0 / mse);
    }

    /** Mean absolute difference per channel (R, G, B), in 8-bit levels. */
    public static double[] meanAbsoluteError(BufferedImage a, BufferedImage b) {
        return meanAbsoluteError(a, b, 0, 0, a.getWidth(), a.getHeight());
    }

    /** Mean absolute difference per channel (R, G, B) inside [x0,x1) x [y0,y1). */
    public static double[] meanAbsoluteError(
            BufferedImage a, BufferedImage b, int x0, int y0, int x1, int y1) {
        long[] sum = new long[3];
        for (int y = y0; y < y1; y++) {
            for (int x = x0; x < x1; x++) {
                int p = a.getRGB(x, y);
                int q = b.getRGB(x, y);
                for (int c = 0; c < 3; c++) {
                    int s = 16 - 8 * c;
                    sum[c] += Math.abs((p >> s & 255) - (q >> s & 255));
                }
            }
        }
        double n = Math.max(1.0, (double) (x1 - x0) * (y1 - y0));
        return new double[] {sum[0] / n, sum[1] / n, sum[2] / n};
    }

    /**
     * The largest mean absolute difference (over the three channels together) of any tile of {@code
     * tile} x {@code tile} pixels: a local change, such as a mouth that opened, that a whole-image
     * mean would dilute.
     */
    public static double maxTileMeanAbsoluteError(BufferedImage a, BufferedImage b, int tile) {
        double worst = 0;
        for (int y0 = 0; y0 < a.getHeight(); y0 += tile) {
            for (int x0 = 0; x0 < a.getWidth(); x0 += tile) {
                int x1 = Math.min(a.getWidth(), x0 + tile);
                int y1 = Math.min(a.getHeight(), y0 + tile);
                double[] m = meanAbsoluteError(a, b, x0, y0, x1, y1);
                worst = Math.max(worst, (m[0] + m[1] + m[2]) / 3);
            }
        }
        return worst;
    }

    /** Intersection over union of the two frames' foreground masks (1 when both are empty). */
    public static double foregroundIoU(BufferedImage a, BufferedImage b) {
        long both = 0;
        long either = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                boolean p = isForeground(a.getRGB(x, y));
                boolean q = isForeground(b.getRGB(x, y));
                if (p && q) {
                    both++;
                }
                if (p || q) {
                    either++;
                }
            }
        }
        return either == 0 ? 1.0 : (double) both / either;
    }

    /** Writes a frame under target/test-frames/ for looking at. */
    public static void save(BufferedImage img, String name) {
        try {
            Path dir = Path.of("target", "test-frames");
            Files.createDirectories(dir);
            ImageIO.write(img, "png", dir.resolve(name + ".png").toFile());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
