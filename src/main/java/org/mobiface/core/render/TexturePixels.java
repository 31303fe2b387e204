package org.mobiface.core.render;

import java.nio.Buffer;
import java.nio.ByteBuffer;
import org.mobiface.core.mesh.TextureImage;

/**
 * A texture's pixels as every host uploads them: ARGB pixels with row 0 at the top become RGBA
 * bytes with row 0 at the bottom (GL's t = 0, where {@code TextureImage} puts v = 0), resampled
 * bilinearly to a power of two per side because OpenGL ES 1.1 accepts nothing else (ES 2.0 would,
 * but only without mipmaps or repeat), and at most {@link #MAX_SIDE} per side. The GL calls that
 * upload them are the hosts' (the desktop's {@code TextureUpload}, the Android app's).
 *
 * <p>Stateless; thread-safe.
 */
public final class TexturePixels {
    private TexturePixels() {}

    /** The largest side uploaded; ES 1.1 guarantees 64, every Mesa and handset GPU does 1024. */
    public static final int MAX_SIDE = 1024;

    /** The nearest power of two to {@code side} (ties go up), at most {@link #MAX_SIDE}. */
    public static int powerOfTwoAtMost(int side) {
        int p = Integer.highestOneBit(Math.max(1, side));
        if (p < side && side - p >= 2 * p - side) {
            p *= 2;
        }
        return Math.min(p, MAX_SIDE);
    }

    /** RGBA bytes, bottom row first, resampled to w×h (bilinear, texel centres aligned). */
    public static ByteBuffer rgbaBottomUp(TextureImage img, int w, int h) {
        ByteBuffer out = ByteBuffer.allocateDirect(w * h * 4);
        int sw = img.width();
        int sh = img.height();
        boolean same = sw == w && sh == h;
        for (int y = 0; y < h; y++) {
            int top = h - 1 - y; // GL row y is image row h-1-y
            for (int x = 0; x < w; x++) {
                int argb;
                if (same) {
                    argb = img.pixel(x, top);
                } else {
                    argb = bilinear(img, (x + 0.5) * sw / w - 0.5, (top + 0.5) * sh / h - 0.5);
                }
                out.put((byte) (argb >> 16)).put((byte) (argb >> 8)).put((byte) argb);
                out.put((byte) (argb >>> 24));
            }
        }
        ((Buffer) out).flip(); // Buffer.flip(): ByteBuffer.flip() is newer than Android 26
        return out;
    }

    private static int bilinear(TextureImage img, double fx, double fy) {
        int x0 = clamp((int) Math.floor(fx), img.width());
        int y0 = clamp((int) Math.floor(fy), img.height());
        int x1 = clamp(x0 + 1, img.width());
        int y1 = clamp(y0 + 1, img.height());
        double tx = Math.min(1, Math.max(0, fx - Math.floor(fx)));
        double ty = Math.min(1, Math.max(0, fy - Math.floor(fy)));
        int a = img.pixel(x0, y0);
        int b = img.pixel(x1, y0);
        int c = img.pixel(x0, y1);
        int d = img.pixel(x1, y1);
        int result = 0;
        for (int shift = 0; shift < 32; shift += 8) {
            double top = lerp(a >>> shift & 255, b >>> shift & 255, tx);
            double bottom = lerp(c >>> shift & 255, d >>> shift & 255, tx);
            result |= (int) Math.round(lerp(top, bottom, ty)) << shift;
        }
        return result;
    }

    private static double lerp(double a, double b, double t) {
        return a + (b - a) * t;
    }

    private static int clamp(int v, int n) {
        return Math.max(0, Math.min(n - 1, v));
    }
}
