package org.mobiface.core.viseme;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;

/**
 * The paper's phoneme-to-viseme step: each phone the speech engine timed becomes the viseme of its
 * row in a {@link VisemeSet}, keyed at the phone's start (PAPER.md: "the viseme keyframe is placed
 * at the phoneme's start"). Interpolating between keyframes is the animation stage's job.
 *
 * <p>Stateless and thread-safe. Runs once per utterance, not per frame, so it may allocate.
 */
public final class PhonemeToViseme {
    private PhonemeToViseme() {}

    /**
     * One keyframe per phone, with the phone's start and end and the viseme's name as label.
     *
     * @throws IllegalArgumentException if the set has no row for a phone (check a user's table up
     *     front with {@link VisemeSet#uncovered})
     */
    public static List<TimedLabel> keyframes(List<TimedLabel> phones, VisemeSet set) {
        return keyframes(phones, set, null);
    }

    /**
     * The keyframes of an utterance's phones, each read in the alphabet of the voice that spoke it
     * (FreeTTS's CMU phones by the set's map rows, espeak-ng's IPA phones by its ipa rows).
     */
    public static List<TimedLabel> keyframes(Utterance utterance, VisemeSet set) {
        return keyframes(utterance.phones(), set, utterance);
    }

    private static List<TimedLabel> keyframes(
            List<TimedLabel> phones, VisemeSet set, Utterance alphabets) {
        List<TimedLabel> out = new ArrayList<>(phones.size());
        for (TimedLabel phone : phones) {
            out.add(new TimedLabel(viseme(set, phone, alphabets), phone.start(), phone.end()));
        }
        return Collections.unmodifiableList(out);
    }

    private static String viseme(VisemeSet set, TimedLabel phone, Utterance alphabets) {
        return alphabets == null
                ? set.visemeOf(phone.label())
                : set.visemeOf(phone.label(), alphabets.alphabetAt(phone.start()));
    }

    /** The cues of an utterance's phones, each read in its voice's alphabet (see keyframes). */
    public static List<TimedLabel> cues(Utterance utterance, VisemeSet set) {
        return cues(utterance.phones(), set, utterance);
    }

    /**
     * A cue list: the keyframes with each run of equal visemes that touch (one ends where the next
     * starts) merged into one cue from the run's first start to its last end. Phones of zero length
     * show nothing and are dropped. A gap between phones is kept as a gap (the face shows silence
     * there; cues do not invent a silence cue for it).
     *
     * @throws IllegalArgumentException if the set has no row for a phone, or a phone starts before
     *     the previous one ends (cues need phones in time order, not overlapping)
     */
    public static List<TimedLabel> cues(List<TimedLabel> phones, VisemeSet set) {
        return cues(phones, set, null);
    }

    private static List<TimedLabel> cues(
            List<TimedLabel> phones, VisemeSet set, Utterance alphabets) {
        List<TimedLabel> out = new ArrayList<>();
        String viseme = null;
        long start = 0;
        long end = 0;
        long previousEnd = 0;
        for (int i = 0; i < phones.size(); i++) {
            TimedLabel phone = phones.get(i);
            String v = viseme(set, phone, alphabets);
            if (phone.start() < previousEnd) {
                throw new IllegalArgumentException(
                        "phone "
                                + i
                                + " "
                                + phone
                                + " starts before the previous phone ends ("
                                + previousEnd
                                + ")");
            }
            previousEnd = phone.end();
            if (phone.length() == 0) {
                continue;
            }
            if (viseme != null && v.equals(viseme) && phone.start() == end) {
                end = phone.end();
                continue;
            }
            if (viseme != null) {
                out.add(new TimedLabel(viseme, start, end));
            }
            viseme = v;
            start = phone.start();
            end = phone.end();
        }
        if (viseme != null) {
            out.add(new TimedLabel(viseme, start, end));
        }
        return Collections.unmodifiableList(out);
    }
}
