package org.mobiface.core.head;

/**
 * Region labels of the default head's vertices and the weights that tie them to the jaw. The labels
 * are what makes the deformation region-aware: the upper and lower lips are separate surfaces at
 * the mouth line, so a lower-lip parameter moves only vertices labelled lower, and the jaw carries
 * the lower lip, chin, lower teeth and tongue but never the upper teeth.
 *
 * <p>Stateless and thread-safe.
 */
final class FaceRegions {
    /** Skin above the mouth line (rows above it, and the upper copies of the mouth slit). */
    static final int SKIN_UPPER = 0;

    /** Skin below the mouth line (rows below it, and the lower copies of the mouth slit). */
    static final int SKIN_LOWER = 1;

    /** Skin on the mouth row outside the slit, including the two mouth corners. */
    static final int SKIN_SHARED = 2;

    /** Inner surface of the upper lip, running from the mouth line back into the mouth. */
    static final int STRIP_UPPER = 3;

    /** Inner surface of the lower lip. */
    static final int STRIP_LOWER = 4;

    /** The inner-lip strip at the mouth corners, shared by both lips. */
    static final int STRIP_CORNER = 5;

    /** The dark mouth cavity; its jaw weight depends on height. */
    static final int MOUTH_BAG = 6;

    static final int TEETH_UPPER = 7;
    static final int TEETH_LOWER = 8;
    static final int TONGUE = 9;
    static final int EYE = 10;

    private FaceRegions() {}

    static boolean isSkin(int region) {
        return region <= SKIN_SHARED;
    }

    static boolean isLipSurface(int region) {
        return region <= MOUTH_BAG;
    }

    /** True if the vertex belongs with the upper lip (for upper-lip parameters). */
    static boolean followsUpperLip(int region) {
        return region == SKIN_UPPER
                || region == SKIN_SHARED
                || region == STRIP_UPPER
                || region == STRIP_CORNER
                || region == MOUTH_BAG;
    }

    /** True if the vertex belongs with the lower lip (for lower-lip parameters). */
    static boolean followsLowerLip(int region) {
        return region == SKIN_LOWER
                || region == SKIN_SHARED
                || region == STRIP_LOWER
                || region == STRIP_CORNER
                || region == MOUTH_BAG;
    }

    /**
     * How much of the jaw's rotation a vertex takes, 0 (skull) to 1 (jaw).
     *
     * <p>Away from the mouth the weight is a smooth function of position: 0 above the mouth line, 1
     * below it, fading out toward the ears and down the neck. Near the mouth the lips' labels
     * override it: the lower lip takes the whole jaw, the upper lip none. That override fades to
     * nothing at the mouth corners, so the only discontinuity is the mouth slit itself.
     */
    static double jawWeight(FaceLayout f, int region, double x, double y, double z) {
        switch (region) {
            case TEETH_UPPER:
            case EYE:
                return 0;
            case TEETH_LOWER:
            case TONGUE:
                return 1;
            case MOUTH_BAG:
                return Falloff.smoothstep(f.mouthY + 0.006, f.mouthY - 0.006, y);
            default:
                break;
        }
        double smooth = Falloff.smoothstep(f.mouthY + 0.018, f.mouthY - 0.022, y);
        // fade toward the ears and the back of the head
        smooth *= 1 - Falloff.smoothstep(0.050, 0.072, Math.abs(x));
        smooth *= Falloff.smoothstep(-0.030, 0.020, z);
        // the neck below the jaw stays put
        smooth *= Falloff.smoothstep(f.chinBottomY - 0.045, f.chinBottomY - 0.010, y);
        double s = Math.abs(x) / f.mouthHalfWidth;
        if (s >= 1) {
            return smooth;
        }
        double lateral = StrictMath.sqrt(1 - s * s);
        double vertical = 1 - Falloff.smoothstep(0.004, 0.022, Math.abs(y - f.mouthY));
        double near = lateral * vertical;
        double label;
        if (region == SKIN_LOWER || region == STRIP_LOWER) {
            label = 1;
        } else if (region == SKIN_UPPER || region == STRIP_UPPER) {
            label = 0;
        } else {
            return smooth;
        }
        return smooth + (label - smooth) * near;
    }
}
