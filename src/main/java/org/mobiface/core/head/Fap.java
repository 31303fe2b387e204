package org.mobiface.core.head;

import org.mobiface.core.mpeg4.Fapu;
import org.mobiface.core.mpeg4.Fapu.Unit;

/**
 * The MPEG-4 facial animation parameters (ISO/IEC 14496-2 Annex C numbering) the default head's
 * targets use: each moves one feature point along one direction, in one {@link Fapu} unit. "Left"
 * is the face's own left, +X. What a parameter may move besides its feature point is its {@link
 * Reach}: the region of the face and the radii of its smooth falloff.
 *
 * <p>The FAP number is MPEG-4's; the lid and jaw parameters are special-cased by {@link
 * FeaturePointDeformer} (lids re-run the lid stage, the jaw rotates about its hinge).
 */
public enum Fap {
    OPEN_JAW(3, "open_jaw", "2.1", Unit.MNS, 0, -1, 0, Reach.JAW),
    LOWER_T_MIDLIP(4, "lower_t_midlip", "2.2", Unit.MNS, 0, -1, 0, Reach.UPPER_LIP),
    RAISE_B_MIDLIP(5, "raise_b_midlip", "2.3", Unit.MNS, 0, 1, 0, Reach.LOWER_LIP),
    STRETCH_L_CORNERLIP(6, "stretch_l_cornerlip", "2.4", Unit.MW, 1, 0, 0, Reach.LIP_CORNER),
    STRETCH_R_CORNERLIP(7, "stretch_r_cornerlip", "2.5", Unit.MW, -1, 0, 0, Reach.LIP_CORNER),
    RAISE_L_CORNERLIP(12, "raise_l_cornerlip", "2.4", Unit.MNS, 0, 1, 0, Reach.LIP_CORNER),
    RAISE_R_CORNERLIP(13, "raise_r_cornerlip", "2.5", Unit.MNS, 0, 1, 0, Reach.LIP_CORNER),
    THRUST_JAW(14, "thrust_jaw", "2.1", Unit.MNS, 0, 0, 1, Reach.JAW),
    PUSH_B_LIP(16, "push_b_lip", "2.3", Unit.MNS, 0, 0, 1, Reach.LOWER_LIP),
    PUSH_T_LIP(17, "push_t_lip", "2.2", Unit.MNS, 0, 0, 1, Reach.UPPER_LIP),
    CLOSE_T_L_EYELID(19, "close_t_l_eyelid", "3.1", Unit.IRISD, 0, -1, 0, Reach.EYELID),
    CLOSE_T_R_EYELID(20, "close_t_r_eyelid", "3.2", Unit.IRISD, 0, -1, 0, Reach.EYELID),
    CLOSE_B_L_EYELID(21, "close_b_l_eyelid", "3.3", Unit.IRISD, 0, 1, 0, Reach.EYELID),
    CLOSE_B_R_EYELID(22, "close_b_r_eyelid", "3.4", Unit.IRISD, 0, 1, 0, Reach.EYELID),
    RAISE_L_I_EYEBROW(31, "raise_l_i_eyebrow", "4.1", Unit.ENS, 0, 1, 0, Reach.BROW),
    RAISE_R_I_EYEBROW(32, "raise_r_i_eyebrow", "4.2", Unit.ENS, 0, 1, 0, Reach.BROW),
    RAISE_L_M_EYEBROW(33, "raise_l_m_eyebrow", "4.3", Unit.ENS, 0, 1, 0, Reach.BROW),
    RAISE_R_M_EYEBROW(34, "raise_r_m_eyebrow", "4.4", Unit.ENS, 0, 1, 0, Reach.BROW),
    RAISE_L_O_EYEBROW(35, "raise_l_o_eyebrow", "4.5", Unit.ENS, 0, 1, 0, Reach.BROW),
    RAISE_R_O_EYEBROW(36, "raise_r_o_eyebrow", "4.6", Unit.ENS, 0, 1, 0, Reach.BROW),
    SQUEEZE_L_EYEBROW(37, "squeeze_l_eyebrow", "4.1", Unit.ES, -1, 0, 0, Reach.BROW),
    SQUEEZE_R_EYEBROW(38, "squeeze_r_eyebrow", "4.2", Unit.ES, 1, 0, 0, Reach.BROW),
    LIFT_L_CHEEK(41, "lift_l_cheek", "5.3", Unit.ENS, 0, 1, 0, Reach.CHEEK),
    LIFT_R_CHEEK(42, "lift_r_cheek", "5.4", Unit.ENS, 0, 1, 0, Reach.CHEEK),
    RAISE_TONGUE_TIP(44, "raise_tongue_tip", "6.1", Unit.MNS, 0, 1, 0, Reach.TONGUE_TIP),
    THRUST_TONGUE_TIP(45, "thrust_tongue_tip", "6.1", Unit.MW, 0, 0, 1, Reach.TONGUE_TIP),
    RAISE_TONGUE(46, "raise_tongue", "6.2", Unit.MNS, 0, 1, 0, Reach.TONGUE),
    STRETCH_L_NOSE(61, "stretch_l_nose", "9.1", Unit.ENS, 1, 0, 0, Reach.NOSE),
    STRETCH_R_NOSE(62, "stretch_r_nose", "9.2", Unit.ENS, -1, 0, 0, Reach.NOSE),
    RAISE_NOSE(63, "raise_nose", "9.3", Unit.ENS, 0, 1, 0, Reach.NOSE);

    /** Which vertices a parameter may move, and how far its influence reaches (metres). */
    enum Reach {
        JAW(0, 0, 0),
        /**
         * Radii in X are replaced by the mouth's half-width, so the influence ends at the corners.
         */
        UPPER_LIP(-1, 0.017, 0.030),
        LOWER_LIP(-1, 0.019, 0.030),
        LIP_CORNER(0.030, 0.024, 0.040),
        EYELID(0, 0, 0),
        BROW(0.030, 0.022, 0.035),
        CHEEK(0.024, 0.022, 0.035),
        TONGUE_TIP(0.030, 0.026, 0.032),
        TONGUE(0.028, 0.020, 0.035),
        NOSE(0.012, 0.014, 0.025);

        final double rx;
        final double ry;
        final double rz;

        Reach(double rx, double ry, double rz) {
            this.rx = rx;
            this.ry = ry;
            this.rz = rz;
        }
    }

    private final int number;
    private final String fapName;
    private final String featurePoint;
    private final Unit unit;
    final double dx;
    final double dy;
    final double dz;
    final Reach reach;

    Fap(
            int number,
            String name,
            String featurePoint,
            Unit unit,
            double dx,
            double dy,
            double dz,
            Reach reach) {
        this.number = number;
        this.fapName = name;
        this.featurePoint = featurePoint;
        this.unit = unit;
        this.dx = dx;
        this.dy = dy;
        this.dz = dz;
        this.reach = reach;
    }

    /** MPEG-4 FAP number. */
    public int number() {
        return number;
    }

    /** MPEG-4 name, e.g. {@code open_jaw}. */
    public String fapName() {
        return fapName;
    }

    /** The feature point it moves. */
    public String featurePoint() {
        return featurePoint;
    }

    public Unit unit() {
        return unit;
    }

    /** The parameter with this MPEG-4 name, or null. */
    public static Fap byName(String name) {
        for (Fap f : values()) {
            if (f.fapName.equals(name)) {
                return f;
            }
        }
        return null;
    }
}
