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
        for (int i = 0; i < phones.size(); i++) {
            out.add(keyframe(set, phones.get(i), alphabets));
        }
        return Collections.unmodifiableList(out);
    }

    /**
     * One phone's keyframe. Per-phone work lives in methods of its own here (and in {@link Cues}):
     * HotSpot compiles a loop that runs once per utterance only after about a hundred utterances,
     * so its body ran in the interpreter for the first hundred lines of a session; a method called
     * for every phone is compiled within the first utterance or two.
     */
    private static TimedLabel keyframe(VisemeSet set, TimedLabel phone, Utterance alphabets) {
        return new TimedLabel(viseme(set, phone, alphabets), phone.start(), phone.end());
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
        Cues cues = new Cues();
        for (int i = 0; i < phones.size(); i++) {
            TimedLabel phone = phones.get(i);
            cues.add(i, phone, viseme(set, phone, alphabets));
        }
        return cues.list();
    }

    /**
     * The cues of phones whose {@link #keyframes} were made already: the same as {@link
     * #cues(Utterance, VisemeSet)}, without looking each phone's viseme up a second time.
     *
     * @param keyframes one per phone, as {@code keyframes} made them
     * @throws IllegalArgumentException as {@code cues} does, or if the lists differ in length
     */
    public static List<TimedLabel> cues(List<TimedLabel> phones, List<TimedLabel> keyframes) {
        if (phones.size() != keyframes.size()) {
            throw new IllegalArgumentException(
                    keyframes.size() + " keyframes for " + phones.size() + " phones");
        }
        Cues cues = new Cues();
        for (int i = 0; i < phones.size(); i++) {
            cues.add(i, phones.get(i), keyframes.get(i).label());
        }
        return cues.list();
    }

    /** The cue list as phones are added in order (see {@link #cues(List, VisemeSet)}). */
    private static final class Cues {
        private final List<TimedLabel> out = new ArrayList<>();
        private String viseme;
        private long start;
        private long end;
        private long previousEnd;

        void add(int i, TimedLabel phone, String v) {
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
                return;
            }
            if (viseme != null && v.equals(viseme) && phone.start() == end) {
                end = phone.end();
                return;
            }
            if (viseme != null) {
                out.add(new TimedLabel(viseme, start, end));
            }
            viseme = v;
            start = phone.start();
            end = phone.end();
        }

        List<TimedLabel> list() {
            if (viseme != null) {
                out.add(new TimedLabel(viseme, start, end));
            }
            return Collections.unmodifiableList(out);
        }
    }
}
