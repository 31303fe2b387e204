package org.mobiface.core.head;

import static org.mobiface.core.head.Falloff.gauss;
import static org.mobiface.core.head.Falloff.gauss2;
import static org.mobiface.core.head.Falloff.smoothstep;

import org.mobiface.core.mesh.TextureImage;

/**
 * Procedural textures of the default head, painted from the head's own geometry so lips, brows and
 * hairline land where the sculpt put them: skin (with lips, brows, cropped hair, lash line,
 * nostrils), eyes (pupil, iris, sclera on the eyeball's polar map), teeth (with gaps and gums) and
 * tongue. Colour variation comes from a hashed lattice value noise, so the textures are the same on
 * every run and every JVM. Stateless apart from the sculptor it reads; not thread-safe.
 */
final class HeadTextures {
    static final int SKIN_SIZE = 512;

    private final HeadSculptor head;
    private final float[] pos;

    HeadTextures(HeadSculptor head, float[] neutralPositions) {
        this.head = head;
        this.pos = neutralPositions;
    }

    // ---- skin ------------------------------------------------------------------------------

    TextureImage skin() {
        int n = SKIN_SIZE;
        int[] px = new int[n * n];
        double[] p = new double[3];
        for (int y = 0; y < n; y++) {
            double v = 1 - (y + 0.5) / n;
            for (int x = 0; x < n; x++) {
                double u = (x + 0.5) / n;
                double gi = u * HeadSculptor.COLUMNS;
                double gj = v * head.rows;
                gridPoint(gi, gj, p);
                px[y * n + x] = skinColour(p, gi, gj);
            }
        }
        return new TextureImage("skin", n, n, px);
    }

    /** Neutral position at fractional grid coordinates (bilinear over the upper copies). */
    private void gridPoint(double gi, double gj, double[] out) {
        int i = Math.min((int) gi, HeadSculptor.COLUMNS - 1);
        int j = Math.min((int) gj, head.rows - 1);
        double fi = gi - i;
        double fj = gj - j;
        int a = head.upper[j][i];
        int b = head.upper[j][i + 1];
        int c = head.upper[j + 1][i + 1];
        int d = head.upper[j + 1][i];
        for (int k = 0; k < 3; k++) {
            double bottom = pos[3 * a + k] * (1 - fi) + pos[3 * b + k] * fi;
            double top = pos[3 * d + k] * (1 - fi) + pos[3 * c + k] * fi;
            out[k] = bottom * (1 - fj) + top * fj;
        }
    }

    private int skinColour(double[] p, double gi, double gj) {
        FaceLayout f = head.layout;
        double x = p[0];
        double y = p[1];
        double z = p[2];
        double ax = Math.abs(x);
        double fine = noise(x / 0.0025, y / 0.0025, z / 0.0025) - 0.5;
        double coarse = noise(x / 0.012 + 7.3, y / 0.012, z / 0.012) - 0.5;
        double r = 226 + 14 * fine + 12 * coarse;
        double g = 176 + 12 * fine + 9 * coarse;
        double b = 150 + 10 * fine + 8 * coarse;
        // warmth on cheeks, nose and ears
        double flush =
                0.55 * gauss2((ax - 0.043) / 0.018, (y + 0.020) / 0.016)
                        + 0.35 * gauss2(x / 0.010, (y + 0.033) / 0.010) * smoothstep(0.10, 0.115, z)
                        + 0.30 * smoothstep(0.070, 0.080, ax);
        r += 8 * flush;
        g -= 14 * flush;
        b -= 10 * flush;
        double[] rgb = {r, g, b};
        // lips: the vermilion, as the sculpt's lip shape
        double s = ax / f.mouthHalfWidth;
        double dy = y - f.mouthY;
        double lip = 0;
        if (s < 1.08 && z > f.mouthZ - 0.015) {
            double lateral = 1 - smoothstep(0.88, 1.06, s);
            double top = 0.0078 * (1 - 0.30 * s * s) - 0.0011 * gauss(x / 0.0040);
            double bottom = 0.0100 * (1 - 0.40 * s * s);
            double upperBand = dy >= 0 ? 1 - smoothstep(top - 0.0006, top + 0.0006, dy) : 0;
            double lowerBand = dy < 0 ? 1 - smoothstep(bottom - 0.0008, bottom + 0.0008, -dy) : 0;
            lip = lateral * Math.max(upperBand, lowerBand);
        }
        double lipShade = 0.8 + 0.4 * fine;
        mix(rgb, lip, 188 * lipShade, 98 * lipShade, 96 * lipShade);
        // nostrils: dark ovals under the nose
        double nostril =
                (1 - smoothstep(0.6, 1.0, hypot((ax - 0.0076) / 0.0040, (dy - 0.0255) / 0.0026)))
                        * smoothstep(f.mouthZ + 0.004, f.mouthZ + 0.010, z);
        mix(rgb, nostril, 70, 40, 38);
        // eyebrows: arched bands with hair-like streaks
        for (int e = 0; e < 2; e++) {
            double side = e == 0 ? 1 : -1;
            double bx = x * side;
            double t = (bx - 0.013) / 0.046; // 0 inner end, 1 outer end
            if (t > -0.15 && t < 1.15) {
                double centre =
                        0.0205
                                + 0.0075
                                        * StrictMath.sin(
                                                Math.PI * Math.min(Math.max(t, 0), 1) * 0.85);
                double half = 0.0038 * (1 - 0.55 * t);
                double d = Math.abs(y - centre) / Math.max(half, 0.0012);
                double ends = smoothstep(-0.15, 0.05, t) * (1 - smoothstep(0.92, 1.12, t));
                double streak = noise(bx / 0.0006, (y - 0.25 * bx) / 0.0030, 3.1);
                double brow = (1 - smoothstep(0.55, 1.05, d)) * ends * (0.55 + 0.45 * streak);
                mix(rgb, Math.min(1, brow * 1.1), 66, 47, 36);
            }
        }
        // the fold of each upper lid, a few millimetres above its margin, and a warmer lid
        for (int e = 0; e < 2; e++) {
            double se = (x - f.eyeSlitMidX[e]) / f.eyeSlitHalfWidth;
            if (Math.abs(se) < 1.15 && y > f.eyeSlitY) {
                double open = FaceLayout.UPPER_LID_OPEN * Math.max(0, 1 - se * se);
                double fold = f.eyeSlitY + open + 0.0036 * (1 - 0.35 * se * se);
                double along = 1 - smoothstep(0.85, 1.15, Math.abs(se));
                mix(rgb, 0.28 * along * gauss((y - fold) / 0.0008), 150, 100, 90);
                mix(
                        rgb,
                        0.10 * along * (1 - smoothstep(fold - 0.001, fold + 0.001, y)),
                        200,
                        130,
                        125);
            }
        }
        // lash line along the upper lid margin
        if (gj >= head.eyeRow - 0.05
                && gj < head.eyeRow + 0.7
                && head.isEyeSlitInterior((int) StrictMath.round(gi))) {
            double k = 1 - smoothstep(0.2, 0.7, gj - head.eyeRow);
            mix(rgb, 0.85 * k, 40, 30, 28);
        }
        // cropped hair over the scalp
        double c = z / StrictMath.sqrt(x * x + z * z); // cosine of the angle from the front
        double hairline;
        if (c > 0) {
            hairline = 0.040 + 0.036 * c * c * c;
        } else {
            hairline = 0.040 + 0.115 * c; // down to the nape at the back
        }
        double hair = smoothstep(hairline - 0.002, hairline + 0.005, y);
        double strand = noise(x / 0.0008, y / 0.0008, z / 0.0008);
        double tone = 0.75 + 0.35 * strand + 0.2 * coarse;
        mix(rgb, hair, 58 * tone, 42 * tone, 32 * tone);
        return argb(rgb[0], rgb[1], rgb[2]);
    }

    // ---- eyes ------------------------------------------------------------------------------

    /** The eyeball's map: top row is the front pole (pupil), u runs around the view axis. */
    static TextureImage eye() {
        int w = 256;
        int h = 128;
        int[] px = new int[w * h];
        double pupil = 0.165;
        double iris = 0.505;
        for (int y = 0; y < h; y++) {
            double theta = Math.PI * (y + 0.5) / h;
            for (int x = 0; x < w; x++) {
                double a = 2 * Math.PI * (x + 0.5) / w;
                double[] rgb;
                if (theta < pupil) {
                    rgb = new double[] {12, 10, 10};
                } else if (theta < iris) {
                    double t = (theta - pupil) / (iris - pupil);
                    double fibres = noise(StrictMath.cos(a) * 14, StrictMath.sin(a) * 14, t * 2.5);
                    double ring = smoothstep(0.78, 1.0, t); // dark limbal ring
                    double collarette = gauss((t - 0.28) / 0.08);
                    double k = (0.75 + 0.45 * fibres) * (1 - 0.55 * ring);
                    rgb =
                            new double[] {
                                (70 + 60 * collarette) * k,
                                (105 + 40 * collarette) * k,
                                (120 - 30 * collarette) * k
                            };
                    double edge = 1 - smoothstep(0.0, 0.06, t);
                    mix(rgb, edge, 12, 10, 10);
                } else {
                    double back = smoothstep(iris, Math.PI * 0.6, theta);
                    double vein =
                            StrictMath.pow(
                                    noise(StrictMath.cos(a) * 9, StrictMath.sin(a) * 9, theta * 6),
                                    6);
                    rgb = new double[] {242 - 10 * back, 238 - 26 * back, 230 - 30 * back};
                    mix(rgb, 0.6 * vein * back, 200, 90, 90);
                    double edge = 1 - smoothstep(iris, iris + 0.05, theta);
                    mix(rgb, edge * 0.5, 40, 50, 60);
                }
                px[y * w + x] = argb(rgb[0], rgb[1], rgb[2]);
            }
        }
        return new TextureImage("eye", w, h, px);
    }

    // ---- teeth and tongue ------------------------------------------------------------------

    /** Teeth along the arch: u across the arch (ten teeth), v from biting edge (0) to gum (1). */
    static TextureImage teeth() {
        int w = 256;
        int h = 64;
        int[] px = new int[w * h];
        int teeth = 10;
        for (int y = 0; y < h; y++) {
            double v = 1 - (y + 0.5) / h;
            for (int x = 0; x < w; x++) {
                double u = (x + 0.5) / w;
                double inTooth = u * teeth - StrictMath.floor(u * teeth); // 0..1 across one tooth
                double gap = 1 - smoothstep(0.0, 0.07, Math.min(inTooth, 1 - inTooth));
                double shade = 0.92 + 0.08 * StrictMath.sin(Math.PI * inTooth);
                double[] rgb = {238 * shade, 232 * shade, 214 * shade};
                mix(rgb, 0.35 * (1 - smoothstep(0.0, 0.12, v)), 190, 190, 185); // translucent edge
                mix(rgb, 0.7 * gap, 120, 100, 90);
                // gum: scalloped above each tooth
                double gumLine = 0.80 - 0.10 * StrictMath.sin(Math.PI * inTooth);
                mix(rgb, smoothstep(gumLine - 0.03, gumLine + 0.03, v), 196, 104, 106);
                px[y * w + x] = argb(rgb[0], rgb[1], rgb[2]);
            }
        }
        return new TextureImage("teeth", w, h, px);
    }

    static TextureImage tongue() {
        int n = 64;
        int[] px = new int[n * n];
        for (int y = 0; y < n; y++) {
            for (int x = 0; x < n; x++) {
                double u = (x + 0.5) / n;
                double v = (y + 0.5) / n;
                double bumps = noise(u * 40, v * 24, 1.7);
                double groove = gauss((u - 0.25) / 0.02) * smoothstep(0.05, 0.3, v);
                double k = (0.85 + 0.25 * bumps) * (1 - 0.3 * groove);
                px[y * n + x] = argb(196 * k, 100 * k, 104 * k);
            }
        }
        return new TextureImage("tongue", n, n, px);
    }

    // ---- helpers ---------------------------------------------------------------------------

    private static void mix(double[] rgb, double a, double r, double g, double b) {
        if (a <= 0) {
            return;
        }
        a = Math.min(a, 1);
        rgb[0] += (r - rgb[0]) * a;
        rgb[1] += (g - rgb[1]) * a;
        rgb[2] += (b - rgb[2]) * a;
    }

    private static int argb(double r, double g, double b) {
        return 0xFF000000 | clamp(r) << 16 | clamp(g) << 8 | clamp(b);
    }

    private static int clamp(double c) {
        return (int) Math.max(0, Math.min(255, StrictMath.round(c)));
    }

    private static double hypot(double a, double b) {
        return StrictMath.sqrt(a * a + b * b);
    }

    /** Trilinear value noise in [0,1] over a hashed integer lattice (smooth, deterministic). */
    static double noise(double x, double y, double z) {
        int ix = (int) StrictMath.floor(x);
        int iy = (int) StrictMath.floor(y);
        int iz = (int) StrictMath.floor(z);
        double fx = fade(x - ix);
        double fy = fade(y - iy);
        double fz = fade(z - iz);
        double c000 = lattice(ix, iy, iz);
        double c100 = lattice(ix + 1, iy, iz);
        double c010 = lattice(ix, iy + 1, iz);
        double c110 = lattice(ix + 1, iy + 1, iz);
        double c001 = lattice(ix, iy, iz + 1);
        double c101 = lattice(ix + 1, iy, iz + 1);
        double c011 = lattice(ix, iy + 1, iz + 1);
        double c111 = lattice(ix + 1, iy + 1, iz + 1);
        double x00 = c000 + (c100 - c000) * fx;
        double x10 = c010 + (c110 - c010) * fx;
        double x01 = c001 + (c101 - c001) * fx;
        double x11 = c011 + (c111 - c011) * fx;
        double y0 = x00 + (x10 - x00) * fy;
        double y1 = x01 + (x11 - x01) * fy;
        return y0 + (y1 - y0) * fz;
    }

    private static double fade(double t) {
        return t * t * (3 - 2 * t);
    }

    private static double lattice(int x, int y, int z) {
        int h = x * 73856093 ^ y * 19349663 ^ z * 83492791;
        h ^= h >>> 13;
        h *= 0x5bd1e995;
        h ^= h >>> 15;
        return (h & 0xFFFFFF) / (double) 0xFFFFFF;
    }
}
