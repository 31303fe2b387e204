package org.mobiface.core.head;

import static org.mobiface.core.head.Falloff.smoothstep;

import java.util.Map;
import org.mobiface.core.mpeg4.Fapu;

/**
 * Turns a target's MPEG-4 FAP amplitudes into vertex positions of the default head: each FAP moves
 * its feature point by {@code amplitude · FAPU/1024} along its direction, and that displacement is
 * spread to the vertices of its region with a smooth, compactly supported falloff (Wendland's C2
 * kernel over an ellipsoid around the neutral feature point). The region labels of {@link
 * FaceRegions} keep the upper and lower lips apart at the mouth line.
 *
 * <p>Three parameters are not spread this way: the eyelid FAPs re-run the sculptor's lid stage with
 * the lids partly closed (so the lids slide over the eyeball shell rather than cutting through it),
 * and open_jaw / thrust_jaw rotate and shift everything the jaw carries about the jaw's hinge.
 * Last, any skin vertex near an eye whose straight path from the neutral position would dip into
 * the eyeball is pushed out, so every blend weight in [0,1] keeps the lids outside the eye.
 *
 * <p>Runs at generation time only (targets are baked); not thread-safe.
 */
final class FeaturePointDeformer {
    /** Closest a lid may come to the eyeball surface along its path, in metres. */
    static final double EYE_CLEARANCE = 0.0005;

    private final HeadSculptor head;
    private final float[] base;
    private final int[] region;
    private final Map<String, Integer> featurePoints;
    private final Fapu fapu;
    private final int vertexCount;

    FeaturePointDeformer(
            HeadSculptor head,
            float[] base,
            int[] region,
            Map<String, Integer> featurePoints,
            Fapu fapu) {
        this.head = head;
        this.base = base;
        this.region = region;
        this.featurePoints = featurePoints;
        this.fapu = fapu;
        this.vertexCount = base.length / 3;
    }

    /** Positions of the whole mesh for a recipe, written into {@code out}. */
    void pose(Map<Fap, Integer> recipe, float[] out) {
        System.arraycopy(base, 0, out, 0, base.length);
        double[] lids = {
            lidClosure(recipe, Fap.CLOSE_T_L_EYELID, true),
            lidClosure(recipe, Fap.CLOSE_B_L_EYELID, false),
            lidClosure(recipe, Fap.CLOSE_T_R_EYELID, true),
            lidClosure(recipe, Fap.CLOSE_B_R_EYELID, false)
        };
        if (lids[0] != 0 || lids[1] != 0 || lids[2] != 0 || lids[3] != 0) {
            head.skinPositions(lids, out);
        }
        for (Map.Entry<Fap, Integer> e : recipe.entrySet()) {
            Fap fap = e.getKey();
            if (fap.reach != Fap.Reach.JAW && fap.reach != Fap.Reach.EYELID) {
                spread(fap, e.getValue(), out);
            }
        }
        Integer open = recipe.get(Fap.OPEN_JAW);
        Integer thrust = recipe.get(Fap.THRUST_JAW);
        if (open != null || thrust != null) {
            moveJaw(
                    open == null ? 0 : open * fapu.unit(Fapu.Unit.MNS),
                    thrust == null ? 0 : thrust * fapu.unit(Fapu.Unit.MNS),
                    out);
        }
        keepLidsOutsideEyes(out);
    }

    /**
     * Fraction of a lid's neutral opening that a closing FAP removes. The lids meet at the slit
     * line, which divides IRISD0 into the upper lid's share and the lower's; a FAP of {@code share
     * · 1024} closes that lid fully.
     */
    private static double lidClosure(Map<Fap, Integer> recipe, Fap fap, boolean upperLid) {
        Integer v = recipe.get(fap);
        if (v == null) {
            return 0;
        }
        double open = FaceLayout.UPPER_LID_OPEN + FaceLayout.LOWER_LID_OPEN;
        double share = (upperLid ? FaceLayout.UPPER_LID_OPEN : FaceLayout.LOWER_LID_OPEN) / open;
        return v / 1024.0 / share;
    }

    private void spread(Fap fap, int amplitude, float[] out) {
        double d = amplitude * fapu.unit(fap.unit());
        double mx = fap.dx * d;
        double my = fap.dy * d;
        double mz = fap.dz * d;
        int c = featurePoints.get(fap.featurePoint());
        double cx = base[3 * c];
        double cy = base[3 * c + 1];
        double cz = base[3 * c + 2];
        Fap.Reach reach = fap.reach;
        double rx = reach.rx < 0 ? head.layout.mouthHalfWidth : reach.rx;
        for (int v = 0; v < vertexCount; v++) {
            double mask = mask(reach, region[v], base[3 * v + 1]);
            if (mask == 0) {
                continue;
            }
            double ex = (base[3 * v] - cx) / rx;
            double ey = (base[3 * v + 1] - cy) / reach.ry;
            double ez = (base[3 * v + 2] - cz) / reach.rz;
            double r2 = ex * ex + ey * ey + ez * ez;
            if (r2 >= 1) {
                continue;
            }
            double w = mask * wendland(StrictMath.sqrt(r2));
            out[3 * v] += (float) (w * mx);
            out[3 * v + 1] += (float) (w * my);
            out[3 * v + 2] += (float) (w * mz);
        }
    }

    /** Wendland's C2 kernel: 1 at the centre, 0 with zero slope and curvature at r = 1. */
    static double wendland(double r) {
        double a = 1 - r;
        double a2 = a * a;
        return a2 * a2 * (4 * r + 1);
    }

    private double mask(Fap.Reach reach, int reg, double y) {
        switch (reach) {
            case UPPER_LIP:
                return FaceRegions.followsUpperLip(reg) ? 1 : 0;
            case LOWER_LIP:
                return FaceRegions.followsLowerLip(reg) ? 1 : 0;
            case LIP_CORNER:
                return FaceRegions.isLipSurface(reg) ? 1 : 0;
            case BROW:
                return FaceRegions.isSkin(reg)
                        ? smoothstep(head.layout.eyeSlitY, head.layout.eyeSlitY + 0.008, y)
                        : 0;
            case CHEEK:
            case NOSE:
                return FaceRegions.isSkin(reg) ? 1 : 0;
            case TONGUE:
            case TONGUE_TIP:
                return reg == FaceRegions.TONGUE ? 1 : 0;
            default:
                return 0;
        }
    }

    /**
     * Rotates the jaw about its hinge so the chin (2.1) drops by {@code drop}, and slides it
     * forward by {@code thrust}, each vertex in proportion to its jaw weight.
     */
    private void moveJaw(double drop, double thrust, float[] out) {
        FaceLayout f = head.layout;
        int chin = featurePoints.get("2.1");
        double ly = base[3 * chin + 1] - f.hingeY;
        double lz = base[3 * chin + 2] - f.hingeZ;
        double angle = drop / StrictMath.sqrt(ly * ly + lz * lz);
        for (int v = 0; v < vertexCount; v++) {
            double w =
                    FaceRegions.jawWeight(
                            f, region[v], base[3 * v], base[3 * v + 1], base[3 * v + 2]);
            if (w == 0) {
                continue;
            }
            double a = angle * w;
            double y = out[3 * v + 1] - f.hingeY;
            double z = out[3 * v + 2] - f.hingeZ;
            double cos = StrictMath.cos(a);
            double sin = StrictMath.sin(a);
            out[3 * v + 1] = (float) (f.hingeY + y * cos - z * sin);
            out[3 * v + 2] = (float) (f.hingeZ + y * sin + z * cos + thrust * w);
        }
    }

    private void keepLidsOutsideEyes(float[] out) {
        double limit = FaceLayout.EYE_RADIUS + EYE_CLEARANCE;
        for (int v = 0; v < vertexCount; v++) {
            if (!FaceRegions.isSkin(region[v])) {
                continue;
            }
            for (double[] c : head.layout.eyeCentre) {
                double bx = base[3 * v] - c[0];
                double by = base[3 * v + 1] - c[1];
                double bz = base[3 * v + 2] - c[2];
                if (bx * bx + by * by + bz * bz > 0.03 * 0.03) {
                    continue;
                }
                for (int iter = 0; iter < 40; iter++) {
                    double qx = out[3 * v] - c[0];
                    double qy = out[3 * v + 1] - c[1];
                    double qz = out[3 * v + 2] - c[2];
                    if (closestOnSegment(bx, by, bz, qx, qy, qz) >= limit) {
                        break;
                    }
                    out[3 * v] = (float) (c[0] + qx * 1.01);
                    out[3 * v + 1] = (float) (c[1] + qy * 1.01);
                    out[3 * v + 2] = (float) (c[2] + qz * 1.01);
                }
            }
        }
    }

    /** Distance from the origin to the segment from b to q. */
    static double closestOnSegment(
            double bx, double by, double bz, double qx, double qy, double qz) {
        double dx = qx - bx;
        double dy = qy - by;
        double dz = qz - bz;
        double len2 = dx * dx + dy * dy + dz * dz;
        double t = len2 == 0 ? 0 : -(bx * dx + by * dy + bz * dz) / len2;
        t = Math.max(0, Math.min(1, t));
        double px = bx + dx * t;
        double py = by + dy * t;
        double pz = bz + dz * t;
        return StrictMath.sqrt(px * px + py * py + pz * pz);
    }
}
