package org.mobiface.export.rhubarb;

import java.util.Collections;
import java.util.EnumSet;
import java.util.Set;
import org.mobiface.core.InvalidInputException;

/**
 * The mouth shapes a Rhubarb file may use: always A-F, plus the extended shapes asked for
 * (Rhubarb's {@code --extendedShapes}, default {@code GHX}). A shape outside the set is written as
 * its basic shape ({@link MouthShape#basicShape()}). Immutable and thread-safe.
 */
public final class ShapeSet {
    /** Rhubarb's default: every extended shape. */
    public static final ShapeSet ALL = new ShapeSet(EnumSet.allOf(MouthShape.class));

    private final Set<MouthShape> shapes;

    private ShapeSet(EnumSet<MouthShape> shapes) {
        this.shapes = Collections.unmodifiableSet(shapes);
    }

    /**
     * Parses Rhubarb's extended-shapes string: any of the letters G, H and X, in any order, or the
     * empty string for the basic shapes alone. As in Rhubarb, naming a basic shape (A-F) is allowed
     * and changes nothing.
     *
     * @throws InvalidInputException (field {@code --extended-shapes}) for any other character
     */
    public static ShapeSet parseExtended(String letters) {
        EnumSet<MouthShape> set = EnumSet.range(MouthShape.A, MouthShape.F);
        for (int i = 0; i < letters.length(); i++) {
            MouthShape s = MouthShape.ofLabel(letters.substring(i, i + 1));
            if (s == null) {
                throw InvalidInputException.inField(
                        letters,
                        "--extended-shapes",
                        "expected any of the letters G, H and X (or \"\" for A-F only), got '"
                                + letters.charAt(i)
                                + "'");
            }
            set.add(s);
        }
        return new ShapeSet(set);
    }

    public boolean contains(MouthShape shape) {
        return shapes.contains(shape);
    }

    /** The shape itself if the set holds it, else its basic shape. */
    public MouthShape convert(MouthShape shape) {
        return shapes.contains(shape) ? shape : shape.basicShape();
    }

    /** The extended letters in the set, e.g. {@code GHX}. */
    @Override
    public String toString() {
        StringBuilder b = new StringBuilder();
        for (MouthShape s : shapes) {
            if (!s.isBasic()) {
                b.append(s.name());
            }
        }
        return b.toString();
    }
}
