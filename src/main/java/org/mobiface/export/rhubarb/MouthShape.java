package org.mobiface.export.rhubarb;

/**
 * Rhubarb Lip Sync's mouth shapes: the six basic Hanna-Barbera shapes A-F, which every Rhubarb file
 * may use, and the three extended ones G, H and X, which a run may leave out ({@code
 * --extended-shapes}). Each extended shape stands in for a basic one when it is left out, as
 * Rhubarb's {@code getBasicShape} table has it: G (f, v) becomes A, H (long l) becomes C and X
 * (idle) becomes A, the closed mouth.
 *
 * <p>Preston Blair names are those of Rhubarb's {@code --datUsePrestonBlair} (OpenToonz reads only
 * these).
 */
public enum MouthShape {
    A("MBP", true),
    B("etc", true),
    C("E", true),
    D("AI", true),
    E("O", true),
    F("U", true),
    G("FV", false),
    H("L", false),
    X("rest", false);

    private final String prestonBlairName;
    private final boolean basic;

    MouthShape(String prestonBlairName, boolean basic) {
        this.prestonBlairName = prestonBlairName;
        this.basic = basic;
    }

    /** The Preston Blair name of Rhubarb's DAT exporter: MBP, etc, E, AI, O, U, FV, L, rest. */
    public String prestonBlairName() {
        return prestonBlairName;
    }

    /** Whether this is one of the six basic shapes A-F, which every shape set holds. */
    public boolean isBasic() {
        return basic;
    }

    /** The basic shape that stands in for this one when a shape set leaves it out. */
    public MouthShape basicShape() {
        switch (this) {
            case G:
            case X:
                return A;
            case H:
                return C;
            default:
                return this;
        }
    }

    /** The shape named by a one-letter label (A-H or X, upper case), or null. */
    public static MouthShape ofLabel(String label) {
        if (label == null || label.length() != 1) {
            return null;
        }
        char c = label.charAt(0);
        if ((c >= 'A' && c <= 'H') || c == 'X') {
            return valueOf(label);
        }
        return null;
    }
}
