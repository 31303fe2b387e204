package org.mobiface.core.head;

/**
 * Where the default head's features ended up once its rows and columns were laid out: the mouth
 * line, the eye centres and so on, in metres (Y up, facing +Z). Every stage after the skull reads
 * its geometry from here, so the lips, teeth, eyeballs and deformation agree. Immutable after
 * {@link HeadSculptor} fills it in.
 */
final class FaceLayout {
    /** Eyeball radius (an adult eye is about 24 mm across). */
    static final double EYE_RADIUS = 0.012;

    /** Distance of the eyelids from the eyeball surface: the lids glide over it at this gap. */
    static final double LID_GAP = 0.0009;

    /** Neutral opening of the upper and lower lid above / below the slit line at the middle. */
    static final double UPPER_LID_OPEN = 0.0075;

    static final double LOWER_LID_OPEN = 0.0025;

    /** Height of the mouth line (the slit between the lips). */
    double mouthY;

    /** Depth of the lips' front at the mouth line, centre. */
    double mouthZ;

    /** Half the distance between the mouth corners. */
    double mouthHalfWidth;

    double chinBottomY;
    double chinFrontZ;

    /** Eye centres: index 0 is the subject's left eye (+X), 1 the right eye (-X). */
    final double[][] eyeCentre = new double[2][3];

    /** Height of each eye's slit line, where the lids meet when closed. */
    double eyeSlitY;

    /** Middle and half-width in X of each eye's slit. */
    final double[] eyeSlitMidX = new double[2];

    double eyeSlitHalfWidth;

    /** The jaw's hinge (temporomandibular joint), as Y and Z; the axis is parallel to X. */
    double hingeY;

    double hingeZ;
}
