package org.mobiface.export.rhubarb;

import java.util.List;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.viseme.PhonemeToViseme;
import org.mobiface.core.viseme.VisemeSet;
import org.mobiface.core.viseme.VisemeSets;

/**
 * Gets Rhubarb's mouth-shape letters for a viseme set. A set whose visemes are all Rhubarb letters
 * (the builtin {@code preston-blair}, or a user's own table of A-H/X shapes) is used as it is. Any
 * other set (facegen16, mpeg4, oculus15, ...) has no letters of its own: from the phones, the
 * builtin preston-blair table gives them ({@link #fromPhones}); from viseme cues alone there is no
 * faithful way back to phones, so such a set is refused ({@link #fromVisemeCues}). Either way no
 * {@code sil}, {@code kk} or other foreign name reaches a Rhubarb file. Stateless, thread-safe.
 */
public final class RhubarbShapes {
    /** The builtin set of Rhubarb's shapes. */
    public static final String PRESTON_BLAIR = "preston-blair";

    private RhubarbShapes() {}

    /** Whether every viseme of the set is a Rhubarb shape letter. */
    public static boolean hasRhubarbShapes(VisemeSet set) {
        for (String v : set.visemes()) {
            if (MouthShape.ofLabel(v) == null) {
                return false;
            }
        }
        return true;
    }

    /**
     * The set the phones are mapped through: {@code set} itself if its visemes are Rhubarb letters,
     * else the builtin preston-blair table.
     */
    public static VisemeSet letterSet(VisemeSet set) {
        return set != null && hasRhubarbShapes(set) ? set : VisemeSets.builtin(PRESTON_BLAIR);
    }

    /** Cues labelled with Rhubarb letters from the phones, through {@link #letterSet}. */
    public static List<TimedLabel> fromPhones(List<TimedLabel> phones, VisemeSet set) {
        return PhonemeToViseme.cues(phones, letterSet(set));
    }

    /**
     * The cues themselves if their set's visemes are Rhubarb letters.
     *
     * @throws InvalidInputException (field {@code --visemes}) otherwise: one line naming the set
     */
    public static List<TimedLabel> fromVisemeCues(List<TimedLabel> cues, VisemeSet set) {
        if (!hasRhubarbShapes(set)) {
            throw InvalidInputException.inField(
                    set.name(),
                    "--visemes",
                    "its visemes ("
                            + String.join(" ", set.visemes())
                            + ") are not Rhubarb's mouth shapes A-H and X; use --visemes "
                            + PRESTON_BLAIR
                            + " or a table of those shapes");
        }
        return cues;
    }
}
