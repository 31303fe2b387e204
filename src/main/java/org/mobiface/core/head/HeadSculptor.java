package org.mobiface.core.head;

import static org.mobiface.core.head.Falloff.gauss;
import static org.mobiface.core.head.Falloff.gauss2;
import static org.mobiface.core.head.Falloff.smoothstep;

/**
 * The skin of the default head: a grid of rows (neck to crown) and columns (around the head) laid
 * over three profile curves, then shaped by named stages. Stages, in order:
 *
 * <ol>
 *   <li>{@link #skull}: front, side and back profiles (Catmull-Rom through hand-placed control
 *       points) joined by superelliptic cross-sections;
 *   <li>{@link #sculptFace}: nose, brow ridge, cheekbones, lips, chin, ears as smooth bumps;
 *   <li>{@link #openEyelids}: each eye is a slit along one grid row; the lids are pulled apart
 *       above and below it, so closing them (blink) is the same stage with a smaller opening;
 *   <li>{@link #wrapEyelids}: the skin around each eye is laid onto a sphere a little larger than
 *       the eyeball, so the lids slide over the eye and never cut through it.
 * </ol>
 *
 * <p>The mouth is a slit along another row: the vertices between the corners exist twice, once for
 * the upper lip and once for the lower, at the same neutral position, so the lips touch in the
 * neutral face and part cleanly when the jaw opens.
 *
 * <p>Deterministic (no randomness, fixed iteration order). Not thread-safe while building; the
 * finished object is only read.
 */
final class HeadSculptor {
    // Profile control rows: front (y, z), side (y, half-width x, z), back (y, z). Row k of each
    // array is the same row of the grid. Units: metres.
    private static final double[][] FRONT = {
        {-0.215, 0.040}, // 0 base of the neck
        {-0.180, 0.042}, // 1 neck
        {-0.150, 0.045}, // 2 throat
        {-0.128, 0.064}, // 3 under the chin
        {-0.119, 0.086}, // 4 bottom of the chin
        {-0.106, 0.097}, // 5 chin
        {-0.091, 0.095}, // 6 below the lower lip
        {-0.081, 0.097}, // 7 lower lip
        {-0.073, 0.098}, // 8 mouth line
        {-0.062, 0.100}, // 9 upper lip
        {-0.050, 0.097}, // 10 base of the nose
        {-0.030, 0.094}, // 11 middle of the nose (the nose itself is a sculpt stage)
        {0.000, 0.092}, // 12 eyes
        {0.022, 0.095}, // 13 brows
        {0.050, 0.093}, // 14 forehead
        {0.078, 0.081}, // 15 upper forehead
        {0.100, 0.054}, // 16 front of the crown
        {0.113, -0.005}, // 17 crown
    };
    private static final double[][] SIDE = {
        {-0.215, 0.056, -0.010},
        {-0.180, 0.053, -0.010},
        {-0.150, 0.054, -0.010},
        {-0.120, 0.059, -0.008},
        {-0.102, 0.064, -0.004},
        {-0.092, 0.066, -0.002},
        {-0.084, 0.067, -0.001},
        {-0.078, 0.068, 0.000},
        {-0.073, 0.069, 0.000},
        {-0.062, 0.070, 0.000},
        {-0.050, 0.070, 0.000},
        {-0.030, 0.072, 0.000},
        {0.000, 0.075, -0.002},
        {0.022, 0.078, -0.004},
        {0.050, 0.077, -0.006},
        {0.078, 0.070, -0.008},
        {0.099, 0.051, -0.009},
        {0.113, 0.000, -0.005},
    };
    private static final double[][] BACK = {
        {-0.215, -0.050},
        {-0.180, -0.053},
        {-0.150, -0.057},
        {-0.125, -0.065},
        {-0.100, -0.078},
        {-0.078, -0.090},
        {-0.058, -0.099},
        {-0.040, -0.106},
        {-0.022, -0.110},
        {-0.004, -0.112},
        {0.014, -0.112},
        {0.032, -0.109},
        {0.050, -0.101},
        {0.066, -0.091},
        {0.082, -0.076},
        {0.097, -0.056},
        {0.108, -0.032},
        {0.113, -0.005},
    };

    /** Grid rows per segment between control rows (denser over the face). */
    private static final int[] ROWS_PER_SEGMENT = {
        3, 3, 3, 4, 4, 4, 3, 3, 4, 4, 7, 9, 7, 5, 4, 4, 5
    };

    /** Control row of the mouth line and of the eyes. */
    private static final int MOUTH_ROW = 8;

    private static final int EYE_ROW = 12;

    /** Columns around the head (even; column 0 and COLUMNS are the seam at the back). */
    static final int COLUMNS = 92;

    final int rows; // grid rows are 0..rows, rows = crown
    final double[] rowT;
    final double[] colU;
    final int mouthRow;
    final int eyeRow;
    final int mouthLeftCol; // +X corner
    final int mouthRightCol;
    final int[] eyeInnerCol = new int[2];
    final int[] eyeOuterCol = new int[2];
    final FaceLayout layout = new FaceLayout();

    /** Vertex of grid point (row, col) as seen from above the row (the upper copy at a slit). */
    int[][] upper;

    /** Vertex of grid point (row, col) as seen from below (the lower copy at a slit). */
    int[][] lower;

    HeadSculptor() {
        int r = 0;
        for (int n : ROWS_PER_SEGMENT) {
            r += n;
        }
        rows = r;
        rowT = new double[rows + 1];
        int k = 0;
        int mr = -1;
        int er = -1;
        for (int seg = 0; seg < ROWS_PER_SEGMENT.length; seg++) {
            for (int m = 0; m < ROWS_PER_SEGMENT[seg]; m++) {
                if (seg == MOUTH_ROW && m == 0) {
                    mr = k;
                }
                if (seg == EYE_ROW && m == 0) {
                    er = k;
                }
                rowT[k++] = seg + m / (double) ROWS_PER_SEGMENT[seg];
            }
        }
        rowT[rows] = FRONT.length - 1;
        mouthRow = mr;
        eyeRow = er;
        colU = columnAngles();
        double[] p = new double[3];
        // mouth corners: the columns nearest x = +-25 mm on the mouth row
        mouthLeftCol = nearestColumn(mouthRow, 0.0245, p);
        mouthRightCol = COLUMNS - mouthLeftCol;
        skull(rowT[mouthRow], colU[mouthLeftCol], p);
        layout.mouthHalfWidth = p[0];
        skull(rowT[mouthRow], 0, p);
        layout.mouthY = p[1];
        layout.mouthZ = p[2];
        skull(rowT[rows], 0, p);
        layout.chinBottomY = FRONT[4][0];
        layout.chinFrontZ = FRONT[5][1];
        // eyes: slit from about 17 mm to 47 mm off the midline
        int inner = nearestColumn(eyeRow, 0.0165, p);
        int outer = nearestColumn(eyeRow, 0.0465, p);
        eyeInnerCol[0] = inner;
        eyeOuterCol[0] = outer;
        eyeInnerCol[1] = COLUMNS - inner;
        eyeOuterCol[1] = COLUMNS - outer;
        skull(rowT[eyeRow], colU[inner], p);
        double xi = p[0];
        skull(rowT[eyeRow], colU[outer], p);
        double xo = p[0];
        layout.eyeSlitY = p[1];
        layout.eyeSlitHalfWidth = (xo - xi) / 2;
        double mid = (xo + xi) / 2;
        layout.eyeSlitMidX[0] = mid;
        layout.eyeSlitMidX[1] = -mid;
        // the eyeball sits so its front is a little behind the skull surface there
        double zFront = surfaceZ(eyeRow, mid);
        for (int e = 0; e < 2; e++) {
            layout.eyeCentre[e][0] = e == 0 ? mid : -mid;
            layout.eyeCentre[e][1] =
                    layout.eyeSlitY + (FaceLayout.UPPER_LID_OPEN - FaceLayout.LOWER_LID_OPEN) / 2;
            layout.eyeCentre[e][2] = zFront - FaceLayout.EYE_RADIUS - 0.0030;
        }
        layout.hingeY = -0.025;
        layout.hingeZ = -0.012;
    }

    /** Column angles: dense over the face and ears, sparse at the back; exactly symmetric. */
    private static double[] columnAngles() {
        int steps = 8192;
        double[] cdf = new double[steps + 1];
        for (int s = 1; s <= steps; s++) {
            double u = Math.PI * (s - 0.5) / steps;
            cdf[s] = cdf[s - 1] + columnDensity(u);
        }
        int half = COLUMNS / 2;
        double[] u = new double[COLUMNS + 1];
        int s = 0;
        for (int k = 0; k <= half; k++) {
            double target = cdf[steps] * k / half;
            while (s < steps && cdf[s + 1] < target) {
                s++;
            }
            double f = k == half ? 1 : (target - cdf[s]) / (cdf[s + 1] - cdf[s]);
            double angle = k == half ? Math.PI : Math.PI * (s + f) / steps;
            u[half + k] = angle;
            u[half - k] = -angle;
        }
        return u;
    }

    private static double columnDensity(double u) {
        double front = 1.7 * StrictMath.exp(-StrictMath.pow(u / 0.80, 4));
        double ear = 0.75 * StrictMath.exp(-StrictMath.pow((u - 1.74) / 0.30, 2));
        return 0.30 + front + ear;
    }

    private int nearestColumn(int row, double x, double[] p) {
        int best = COLUMNS / 2;
        double bestD = Double.MAX_VALUE;
        for (int c = COLUMNS / 2; c <= COLUMNS * 3 / 4; c++) {
            skull(rowT[row], colU[c], p);
            double d = Math.abs(p[0] - x);
            if (d < bestD) {
                bestD = d;
                best = c;
            }
        }
        return best;
    }

    /** Skull depth at (row, x) by walking the row's columns. */
    private double surfaceZ(int row, double x) {
        double[] a = new double[3];
        double[] b = new double[3];
        for (int c = COLUMNS / 2; c < COLUMNS; c++) {
            skull(rowT[row], colU[c], a);
            skull(rowT[row], colU[c + 1], b);
            if (a[0] <= x && b[0] >= x) {
                double f = (x - a[0]) / (b[0] - a[0]);
                double[] q = a.clone();
                q[2] = a[2] + (b[2] - a[2]) * f;
                q[0] = x;
                q[1] = a[1] + (b[1] - a[1]) * f;
                sculptFace(q, colU[c]);
                return q[2];
            }
        }
        return a[2];
    }

    // ---- stage 1: the skull ---------------------------------------------------------------

    /** Position on the bare skull at row parameter t and column angle u (0 = front, +X left). */
    static void skull(double t, double u, double[] out) {
        double fy = spline(FRONT, t, 0);
        double fz = spline(FRONT, t, 1);
        double sy = spline(SIDE, t, 0);
        double sx = spline(SIDE, t, 1);
        double sz = spline(SIDE, t, 2);
        double by = spline(BACK, t, 0);
        double bz = spline(BACK, t, 1);
        double c = StrictMath.cos(u);
        double s = StrictMath.sin(u);
        double exponent = c >= 0 ? 2 / 2.35 : 2 / 2.15; // flatter face, rounder back
        double cw = StrictMath.pow(Math.abs(c), exponent);
        double sw = Math.copySign(StrictMath.pow(Math.abs(s), exponent), s);
        out[0] = sx * sw;
        if (c >= 0) {
            out[1] = sy + (fy - sy) * cw;
            out[2] = sz + (fz - sz) * cw;
        } else {
            out[1] = sy + (by - sy) * cw;
            out[2] = sz + (bz - sz) * cw;
        }
    }

    /** Centripetal-free uniform Catmull-Rom through control rows, at parameter t in [0, K-1]. */
    private static double spline(double[][] pts, double t, int k) {
        int n = pts.length;
        int i = (int) StrictMath.floor(t);
        if (i >= n - 1) {
            return pts[n - 1][k];
        }
        double f = t - i;
        double p0 = pts[Math.max(i - 1, 0)][k];
        double p1 = pts[i][k];
        double p2 = pts[i + 1][k];
        double p3 = pts[Math.min(i + 2, n - 1)][k];
        return 0.5
                * (2 * p1
                        + (-p0 + p2) * f
                        + (2 * p0 - 5 * p1 + 4 * p2 - p3) * f * f
                        + (-p0 + 3 * p1 - 3 * p2 + p3) * f * f * f);
    }

    // ---- stage 2: face features -------------------------------------------------------------

    /** Adds the nose, brows, cheekbones, lips, chin and ears to a skull point, in place. */
    void sculptFace(double[] p, double u) {
        double x = p[0];
        double y = p[1];
        double ax = Math.abs(x);
        double front = smoothstep(0.15, 0.55, StrictMath.cos(u));
        FaceLayout f = layout;
        double dz = 0;
        double dx = 0;
        // nose: a ridge from the root (between the eyes) to the tip, then under to the lip
        double yRoot = 0.012;
        double yTip = -0.034;
        double yBase = f.mouthY + 0.023;
        double rise;
        if (y > yRoot) {
            rise = 0.004 * (1 - smoothstep(yRoot, yRoot + 0.014, y));
        } else if (y > yTip) {
            double q = (yRoot - y) / (yRoot - yTip);
            rise = 0.004 + 0.021 * StrictMath.pow(q, 1.4);
        } else {
            double q = smoothstep(yTip, yBase, y);
            rise = 0.025 * StrictMath.pow(1 - q, 0.8);
        }
        double halfWidth =
                0.0075
                        + 0.0055 * smoothstep(yRoot, yTip, y)
                        + 0.004 * smoothstep(-0.030, -0.045, y);
        double across = ax / halfWidth;
        if (across < 1) {
            double w = 1 - across * across;
            dz += rise * w * w;
        }
        // rounded tip and the wings of the nostrils
        dz += 0.004 * gauss2(x / 0.007, (y - yTip - 0.001) / 0.008);
        dz += 0.006 * gauss2((ax - 0.0135) / 0.0055, (y - yBase - 0.006) / 0.0055);
        // brow ridge and forehead
        dz += 0.0045 * gauss((y - 0.021) / 0.009) * Falloff.bell(StrictMath.pow(x / 0.052, 4));
        dz -= 0.0025 * gauss2(x / 0.012, (y - 0.010) / 0.008); // dip at the root of the nose
        // cheekbones
        double cheek = gauss2((ax - 0.047) / 0.017, (y + 0.016) / 0.015);
        dz += 0.0065 * cheek;
        dx += Math.copySign(0.003 * cheek, x);
        // hollow of the cheek and the jaw line
        dz -= 0.003 * gauss2((ax - 0.045) / 0.014, (y - f.mouthY - 0.004) / 0.016);
        // lips
        double s = ax / f.mouthHalfWidth;
        double lat = s < 1.25 ? StrictMath.pow(Math.max(0, 1 - s * s / 1.5625), 0.6) : 0;
        double dyLip = y - f.mouthY;
        if (dyLip >= 0) {
            double bow = 0.0075 * (1 - 0.25 * s * s) - 0.0012 * gauss(x / 0.004);
            double r = dyLip / bow;
            dz += 0.0050 * lat * gauss((r - 0.45) / 0.62);
        } else {
            double r = -dyLip / 0.0095;
            dz += 0.0058 * lat * gauss((r - 0.50) / 0.60);
        }
        dz -= 0.0030 * gauss2((ax - f.mouthHalfWidth) / 0.006, dyLip / 0.006); // corners
        dz -= 0.0012 * gauss(x / 0.0032) * bump(dyLip, 0.009, 0.022); // philtrum
        dz -= 0.0030 * gauss2(x / 0.020, (dyLip + 0.019) / 0.0045); // under the lower lip
        dz += 0.0060 * gauss2(x / 0.021, (y + 0.101) / 0.012); // chin
        p[2] += dz * front;
        p[0] += dx * front;
        // ears, on the sides: an oval that stands out, thicker at its rim, hollow inside
        double side =
                smoothstep(0.55, 0.85, Math.abs(StrictMath.sin(u)))
                        * (StrictMath.cos(u) < 0.5 ? 1 : 0);
        if (side > 0) {
            double ey = (y + 0.012) / 0.032;
            double ez = (p[2] + 0.014) / 0.018;
            double r = StrictMath.sqrt(ey * ey + ez * ez);
            double outline = 1 - smoothstep(0.60, 1.0, r);
            double height =
                    0.0075
                            + 0.0105 * smoothstep(0.6, -0.8, ez)
                            + 0.0025 * gauss((r - 0.72) / 0.14)
                            - 0.004 * gauss(StrictMath.sqrt(ey * ey * 1.8 + ez * ez) / 0.40);
            p[0] += Math.copySign(side * outline * Math.max(height, 0.001), x);
        }
    }

    /** 1 between lo and hi (positive offsets), fading over 3 mm at either end. */
    private static double bump(double v, double lo, double hi) {
        return smoothstep(lo - 0.003, lo, v) * (1 - smoothstep(hi, hi + 0.003, v));
    }

    // ---- stage 3 and 4: eyelids ------------------------------------------------------------

    /**
     * Pulls the lids of eye {@code e} apart around its slit. {@code side} is +1 for vertices above
     * the slit (upper lid), -1 below. {@code upperClose} and {@code lowerClose} are the fraction of
     * the neutral opening removed (1 = lid on the slit line, negative = wider open).
     */
    void openEyelids(double[] p, int side, int e, double upperClose, double lowerClose) {
        FaceLayout f = layout;
        double s = (p[0] - f.eyeSlitMidX[e]) / f.eyeSlitHalfWidth;
        if (Math.abs(s) >= 1 || side == 0) {
            return;
        }
        double dy = p[1] - f.eyeSlitY;
        // the upper lid's highest point sits a little toward the nose, the lower's toward the ear
        double inward = e == 0 ? -1 : 1;
        if (side > 0) {
            double h =
                    FaceLayout.UPPER_LID_OPEN
                            * StrictMath.pow(1 - s * s, 0.62)
                            * (1 + 0.10 * s * inward);
            double fall = 1 - smoothstep(0, 0.018, Math.max(dy, 0));
            p[1] += h * (1 - upperClose) * fall;
        } else {
            double h =
                    FaceLayout.LOWER_LID_OPEN
                            * StrictMath.pow(1 - s * s, 0.75)
                            * (1 - 0.15 * s * inward);
            double fall = 1 - smoothstep(0, 0.012, Math.max(-dy, 0));
            p[1] -= h * (1 - lowerClose) * fall;
        }
    }

    /** Lays the skin near eye {@code e} onto a sphere {@link FaceLayout#LID_GAP} outside it. */
    void wrapEyelids(double[] p, int e) {
        double[] c = layout.eyeCentre[e];
        double ex = (p[0] - c[0]) / 0.0195;
        double ey = (p[1] - c[1]) / 0.0150;
        double el = StrictMath.sqrt(ex * ex + ey * ey);
        if (el > 2.4 || p[2] < c[2] - 0.004) {
            return;
        }
        double dx = p[0] - c[0];
        double dy = p[1] - c[1];
        double dz = p[2] - c[2];
        double r = StrictMath.sqrt(dx * dx + dy * dy + dz * dz);
        double shell = FaceLayout.EYE_RADIUS + FaceLayout.LID_GAP;
        double w = 1 - smoothstep(0.80, 1.45, el);
        double target = r + (shell - r) * w;
        // never inside the shell, but leave the surface continuous where the push starts
        if (target < shell) {
            target = shell;
        }
        double k = target / r;
        p[0] = c[0] + dx * k;
        p[1] = c[1] + dy * k;
        p[2] = c[2] + dz * k;
    }

    // ---- the grid ---------------------------------------------------------------------------

    /** Which lid side a grid vertex belongs to for eye {@code e}'s slit: +1, -1 or 0. */
    private int lidSide(int row, int col, boolean lowerCopy) {
        if (row > eyeRow) {
            return 1;
        }
        if (row < eyeRow) {
            return -1;
        }
        return lowerCopy ? -1 : (isEyeSlitInterior(col) ? 1 : 0);
    }

    boolean isMouthSlitInterior(int col) {
        return col > mouthRightCol && col < mouthLeftCol;
    }

    boolean isEyeSlitInterior(int col) {
        return (col > eyeInnerCol[0] && col < eyeOuterCol[0])
                || (col < eyeInnerCol[1] && col > eyeOuterCol[1]);
    }

    /**
     * Skin position of a grid vertex with the given eyelid closure (indices: 0 left upper, 1 left
     * lower, 2 right upper, 3 right lower).
     */
    void skinPosition(int row, int col, boolean lowerCopy, double[] lids, double[] out) {
        if (sculpted != null) {
            int v = lowerCopy ? lower[row][col] : upper[row][col];
            out[0] = sculpted[3 * v];
            out[1] = sculpted[3 * v + 1];
            out[2] = sculpted[3 * v + 2];
        } else {
            skull(rowT[row], colU[col], out);
            sculptFace(out, colU[col]);
        }
        int side = lidSide(row, col, lowerCopy);
        for (int e = 0; e < 2; e++) {
            openEyelids(out, side, e, lids[2 * e], lids[2 * e + 1]);
            wrapEyelids(out, e);
        }
    }

    /** Skull and face stages of every skin vertex (they do not depend on the lids), by vertex. */
    private double[] sculpted;

    /** Adds the skin's vertices and triangles (part "skin") to the builder. */
    void build(MeshBuilder b) {
        upper = new int[rows + 1][COLUMNS + 1];
        lower = new int[rows + 1][COLUMNS + 1];
        double[] p = new double[3];
        double[] open = new double[4];
        for (int j = 0; j <= rows; j++) {
            for (int i = 0; i <= COLUMNS; i++) {
                skinPosition(j, i, false, open, p);
                int region =
                        j > mouthRow
                                ? FaceRegions.SKIN_UPPER
                                : j < mouthRow
                                        ? FaceRegions.SKIN_LOWER
                                        : isMouthSlitInterior(i)
                                                ? FaceRegions.SKIN_UPPER
                                                : FaceRegions.SKIN_SHARED;
                double u = i / (double) COLUMNS;
                double v = j / (double) rows;
                upper[j][i] = b.vertex(p[0], p[1], p[2], u, v, region);
                lower[j][i] = upper[j][i];
                boolean slit =
                        (j == mouthRow && isMouthSlitInterior(i))
                                || (j == eyeRow && isEyeSlitInterior(i));
                if (slit) {
                    skinPosition(j, i, true, open, p);
                    int reg = j == mouthRow ? FaceRegions.SKIN_LOWER : region;
                    lower[j][i] = b.vertex(p[0], p[1], p[2], u, v, reg);
                }
            }
        }
        b.part("skin", "skin");
        for (int j = 0; j < rows; j++) {
            for (int i = 0; i < COLUMNS; i++) {
                int a = upper[j][i];
                int bb = upper[j][i + 1];
                int c = lower[j + 1][i + 1];
                int d = lower[j + 1][i];
                if (j + 1 == rows) {
                    b.triangle(a, bb, c); // the crown: one triangle to the pole
                } else {
                    b.quad(a, bb, c, d);
                }
            }
        }
        capNeck(b);
        for (int j = 0; j <= rows; j++) {
            b.weldGroups.add(new int[] {upper[j][0], upper[j][COLUMNS]});
        }
        int[] pole = new int[COLUMNS + 1];
        for (int i = 0; i <= COLUMNS; i++) {
            pole[i] = upper[rows][i];
        }
        b.weldGroups.add(pole);
        double[] cache = new double[3 * b.vertexCount];
        for (int j = 0; j <= rows; j++) {
            for (int i = 0; i <= COLUMNS; i++) {
                skull(rowT[j], colU[i], p);
                sculptFace(p, colU[i]);
                System.arraycopy(p, 0, cache, 3 * upper[j][i], 3);
                System.arraycopy(p, 0, cache, 3 * lower[j][i], 3);
            }
        }
        sculpted = cache;
    }

    /** Closes the bottom of the neck with a flat disc (own vertices: a crease at its rim). */
    private void capNeck(MeshBuilder b) {
        float[] p = b.pos;
        double cx = 0;
        double cy = 0;
        double cz = 0;
        for (int i = 0; i < COLUMNS; i++) {
            int v = upper[0][i];
            cx += p[3 * v];
            cy += p[3 * v + 1];
            cz += p[3 * v + 2];
        }
        cx /= COLUMNS;
        cy /= COLUMNS;
        cz /= COLUMNS;
        int centre = b.vertex(cx, cy, cz, 0.5, 0, FaceRegions.SKIN_LOWER);
        int[] ring = new int[COLUMNS];
        for (int i = 0; i < COLUMNS; i++) {
            int v = upper[0][i];
            ring[i] =
                    b.vertex(
                            p[3 * v],
                            p[3 * v + 1],
                            p[3 * v + 2],
                            b.uv[2 * v],
                            0,
                            FaceRegions.SKIN_LOWER);
        }
        for (int i = 0; i < COLUMNS; i++) {
            // counter-clockwise seen from below, so the disc faces down
            b.triangle(centre, ring[(i + 1) % COLUMNS], ring[i]);
        }
    }

    /** Recomputes every skin vertex for a lid pose into {@code out} (whole-mesh positions). */
    void skinPositions(double[] lids, float[] out) {
        double[] p = new double[3];
        for (int j = 0; j <= rows; j++) {
            for (int i = 0; i <= COLUMNS; i++) {
                skinPosition(j, i, false, lids, p);
                put(out, upper[j][i], p);
                if (lower[j][i] != upper[j][i]) {
                    skinPosition(j, i, true, lids, p);
                    put(out, lower[j][i], p);
                }
            }
        }
    }

    private static void put(float[] out, int v, double[] p) {
        out[3 * v] = (float) p[0];
        out[3 * v + 1] = (float) p[1];
        out[3 * v + 2] = (float) p[2];
    }
}
