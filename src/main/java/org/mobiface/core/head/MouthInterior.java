package org.mobiface.core.head;

/**
 * Everything behind the lips: the inner surfaces of both lips (continuing the skin from the mouth
 * slit back into the mouth), a dark mouth cavity closing behind them, upper and lower teeth on an
 * arch, and a tongue. Built so that whatever shows through an open mouth is inner lip, teeth,
 * tongue or cavity, never a hole. Upper teeth are labelled to stay on the skull; lower teeth and
 * the tongue to ride on the jaw.
 *
 * <p>Deterministic; not thread-safe while building.
 */
final class MouthInterior {
    /** Inner-lip rings: how far each goes up (upper lip) or down, and back, from the slit. */
    private static final double[][] LIP_RINGS = {{0.0025, 0.004}, {0.0055, 0.0095}};

    /** Cavity rings behind the lips: depth behind the lip front, half width, half height, dy. */
    private static final double[][] CAVITY_RINGS = {
        {0.016, 0.026, 0.016, -0.002},
        {0.030, 0.030, 0.020, -0.003},
        {0.046, 0.026, 0.018, -0.003},
        {0.058, 0.014, 0.010, -0.002},
    };

    private static final double CAVITY_DEPTH = 0.062;

    /** Lip thickness in front of the upper incisors. */
    private static final double LIP_THICKNESS = 0.0075;

    /** Vertex of the tongue's tip and of the middle of its top (MPEG-4 6.1 and 6.2). */
    int tongueTip;

    int tongueTop;

    /** Middle of the upper and lower incisors' biting edge (MPEG-4 9.10 and 9.11). */
    int upperIncisor;

    int lowerIncisor;

    void build(MeshBuilder b, HeadSculptor head) {
        FaceLayout f = head.layout;
        int jm = head.mouthRow;
        int cr = head.mouthRightCol;
        int cl = head.mouthLeftCol;
        int m = cl - cr; // intervals along the slit
        // the loop around the mouth opening: upper lip right->left, then lower lip left->right
        int loopSize = 2 * m;
        int[][] rings = new int[LIP_RINGS.length + 1][loopSize];
        for (int k = 0; k <= m; k++) {
            rings[0][k] = head.upper[jm][cr + k];
        }
        for (int k = 1; k < m; k++) {
            rings[0][loopSize - k] = head.lower[jm][cr + k];
        }
        float[] pos = b.pos;
        for (int r = 0; r < LIP_RINGS.length; r++) {
            double up = LIP_RINGS[r][0];
            double back = LIP_RINGS[r][1];
            for (int k = 0; k < loopSize; k++) {
                int src = rings[0][k];
                double x = pos[3 * src];
                double y = pos[3 * src + 1];
                double z = pos[3 * src + 2];
                double s = Math.min(1, Math.abs(x) / f.mouthHalfWidth);
                double taper = StrictMath.sqrt(1 - s * s);
                boolean corner = k == 0 || k == m;
                boolean upperLip = k < m;
                int region =
                        corner
                                ? FaceRegions.STRIP_CORNER
                                : upperLip ? FaceRegions.STRIP_UPPER : FaceRegions.STRIP_LOWER;
                double dy = corner ? 0 : (upperLip ? up : -up) * Math.max(taper, 0.25);
                rings[r + 1][k] =
                        b.vertex(
                                x * (1 - 0.04 * (r + 1)),
                                y + dy,
                                z - back,
                                b.uv[2 * src],
                                b.uv[2 * src + 1],
                                region);
            }
        }
        b.part("skin", "skin");
        for (int r = 0; r < LIP_RINGS.length; r++) {
            loopStrip(b, rings[r], rings[r + 1]);
        }
        // the cavity continues from the last inner-lip ring and closes at the back
        b.part("mouth", "mouth");
        int[] prev = rings[LIP_RINGS.length];
        for (double[] ring : CAVITY_RINGS) {
            int[] next = new int[loopSize];
            for (int k = 0; k < loopSize; k++) {
                double a = loopAngle(k, m);
                next[k] =
                        b.vertex(
                                ring[1] * StrictMath.cos(a),
                                f.mouthY + ring[3] + ring[2] * StrictMath.sin(a),
                                f.mouthZ - ring[0],
                                k / (double) loopSize,
                                ring[0] / CAVITY_DEPTH,
                                FaceRegions.MOUTH_BAG);
            }
            loopStrip(b, prev, next);
            prev = next;
        }
        int pole =
                b.vertex(
                        0,
                        f.mouthY - 0.002,
                        f.mouthZ - CAVITY_DEPTH,
                        0.5,
                        1,
                        FaceRegions.MOUTH_BAG);
        for (int k = 0; k < loopSize; k++) {
            b.triangle(prev[k], pole, prev[(k + 1) % loopSize]);
        }
        buildTeeth(b, f);
        buildTongue(b, f);
    }

    /** Angle on the cavity's ellipse of loop vertex k (0 = right corner, pi/2 = top middle). */
    private static double loopAngle(int k, int m) {
        return Math.PI - Math.PI * k / m;
    }

    /**
     * Quads between two loops, wound so the visible side faces into the mouth. The loops run along
     * the upper lip to +X, then back along the lower lip, and each lies behind the last.
     */
    private static void loopStrip(MeshBuilder b, int[] front, int[] back) {
        int n = front.length;
        for (int k = 0; k < n; k++) {
            int k1 = (k + 1) % n;
            b.quad(front[k], back[k], back[k1], front[k1]);
        }
    }

    private void buildTeeth(MeshBuilder b, FaceLayout f) {
        b.part("teeth", "teeth");
        double front = f.mouthZ - LIP_THICKNESS;
        // upper: gum line hidden behind the upper lip, biting edge just below the mouth line
        upperIncisor = arch(b, f, front, 0.0235, 0.028, f.mouthY + 0.0095, f.mouthY - 0.0006, true);
        lowerIncisor =
                arch(
                        b,
                        f,
                        front - 0.0016,
                        0.0215,
                        0.026,
                        f.mouthY - 0.0110,
                        f.mouthY - 0.0014,
                        false);
    }

    /**
     * One row of teeth as a band extruded along an elliptic arch: front face, biting edge, back
     * face. Texture u runs along the arch (tooth gaps are painted), v from gum (1) to edge (0).
     * Returns the vertex at the middle of the biting edge.
     */
    private static int arch(
            MeshBuilder b,
            FaceLayout f,
            double frontZ,
            double halfWidth,
            double depth,
            double gumY,
            double edgeY,
            boolean upper) {
        int segments = 28;
        double maxAngle = StrictMath.toRadians(78);
        double thick = 0.0062;
        int region = upper ? FaceRegions.TEETH_UPPER : FaceRegions.TEETH_LOWER;
        // profile: (inward offset, y, v), front face from gum to edge, round the edge, back up
        double dir = upper ? 1 : -1; // +1: gum above the edge
        double[][] profile = {
            {0, gumY, 1},
            {0, edgeY + dir * 0.0012, 0.12},
            {0.0008, edgeY, 0.02},
            {thick * 0.55, edgeY + dir * 0.0006, 0.0},
            {thick, edgeY + dir * 0.0035, 0.3},
            {thick, gumY, 1},
        };
        int first = b.vertexCount;
        int w = profile.length;
        double cz = frontZ - depth;
        for (int s = 0; s <= segments; s++) {
            double a = -maxAngle + 2 * maxAngle * s / segments;
            double px = halfWidth * StrictMath.sin(a);
            double pz = cz + depth * StrictMath.cos(a);
            // inward normal of the ellipse
            double nx = -StrictMath.sin(a) / halfWidth;
            double nz = -StrictMath.cos(a) / depth;
            double nl = StrictMath.sqrt(nx * nx + nz * nz);
            nx /= nl;
            nz /= nl;
            for (double[] pr : profile) {
                b.vertex(
                        px + nx * pr[0],
                        pr[1],
                        pz + nz * pr[0],
                        s / (double) segments,
                        pr[2],
                        region);
            }
        }
        for (int s = 0; s < segments; s++) {
            for (int k = 0; k < w - 1; k++) {
                int a0 = first + s * w + k;
                int a1 = a0 + 1;
                int b0 = a0 + w;
                int b1 = b0 + 1;
                if (upper) {
                    b.quad(a0, a1, b1, b0);
                } else {
                    b.quad(a0, b0, b1, a1);
                }
            }
        }
        return first + (segments / 2) * w + 2;
    }

    private void buildTongue(MeshBuilder b, FaceLayout f) {
        b.part("tongue", "tongue");
        int rings = 12;
        int segments = 20;
        double tipZ = f.mouthZ - LIP_THICKNESS - 0.0016 - 0.0045;
        double rz = 0.026;
        int first =
                b.ellipsoid(
                        0,
                        f.mouthY - 0.0125,
                        tipZ - rz,
                        0.0175,
                        0.0075,
                        rz,
                        rings,
                        segments,
                        FaceRegions.TONGUE);
        int w = segments + 1;
        tongueTip = first;
        // the top of the tongue, a third of the way back (phi = pi/2 is +Y)
        tongueTop = first + (rings / 3) * w + segments / 4;
        // flatten the underside: the tongue rests on the floor of the mouth
        for (int v = first; v < b.vertexCount; v++) {
            double y = b.pos[3 * v + 1] - (f.mouthY - 0.0125);
            if (y < 0) {
                b.pos[3 * v + 1] = (float) (f.mouthY - 0.0125 + y * 0.5);
            }
        }
    }
}
