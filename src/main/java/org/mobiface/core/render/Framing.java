package org.mobiface.core.render;

import java.util.Locale;
import org.mobiface.core.InvalidInputException;

/**
 * What the camera fits into the screen ({@code --framing}).
 *
 * <ul>
 *   <li>{@link #FACE}, the default: a talking-head shot. The face (the default head: brows to chin
 *       by its feature points; another model: the region its targets move) as large as the screen
 *       allows while every vertex of the head, in every target at weight 1, stays inside it.
 *   <li>{@link #HEAD}: the neutral mesh's bounding box with a 12 % margin, the framing before
 *       {@code face} was the default (a model with shoulders shows its shoulders).
 *   <li>{@link #FULL}: the bounding box of the neutral mesh and every target at weight 1, with the
 *       same margin, so nothing a target moves ever touches the edge.
 * </ul>
 */
public enum Framing {
    FACE,
    HEAD,
    FULL;

    /** The lower-case name used on the command line. */
    public String cliName() {
        return name().toLowerCase(Locale.ROOT);
    }

    /**
     * The framing named {@code face}, {@code head} or {@code full} (case-insensitive).
     *
     * @throws InvalidInputException naming {@code --framing} for any other name
     */
    public static Framing fromName(String name) {
        if (name != null) {
            for (Framing f : values()) {
                if (f.cliName().equalsIgnoreCase(name.trim())) {
                    return f;
                }
            }
        }
        throw InvalidInputException.inField(name, "--framing", "expected face, head or full");
    }
}
