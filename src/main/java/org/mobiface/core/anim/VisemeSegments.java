package org.mobiface.core.anim;

import java.util.Arrays;
import java.util.List;
import java.util.Map;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;

/**
 * The viseme keyframes of an utterance as contiguous segments covering {@code [0, duration)} in
 * seconds, as parallel arrays: start, end, target index (or {@link #REST}) and the phone's
 * articulatory class. Both viseme tracks are built from it.
 *
 * <p>Normalisation: a zero-length phone is dropped (it has no time to be seen); a phone that starts
 * before the previous one ends starts where it ends; a gap between phones, before the first or
 * after the last, becomes a rest segment of class {@link PhoneClass#SILENCE}.
 *
 * <p>Immutable after construction; package-private arrays are read, never written, by the tracks.
 */
final class VisemeSegments {
    /** Target index of the rest (silence) viseme, which drives no target. */
    static final int REST = -1;

    final int count;
    final double[] start;
    final double[] end;
    final int[] target;
    final PhoneClass[] phoneClass;

    private VisemeSegments(int capacity) {
        start = new double[capacity];
        end = new double[capacity];
        target = new int[capacity];
        phoneClass = new PhoneClass[capacity];
        count = 0;
    }

    private VisemeSegments(VisemeSegments b, int count) {
        this.count = count;
        this.start = Arrays.copyOf(b.start, count);
        this.end = Arrays.copyOf(b.end, count);
        this.target = Arrays.copyOf(b.target, count);
        this.phoneClass = Arrays.copyOf(b.phoneClass, count);
    }

    /**
     * Segments of {@code u}'s phones with the targets of {@code visemeKeys} (one per phone, same
     * interval), {@code targetIndex} mapping a target name to its index.
     *
     * @throws IllegalArgumentException if the keys do not line up with the phones
     * @throws InvalidInputException if a key names a target that is neither in the viseme set nor
     *     the silence target
     */
    static VisemeSegments of(
            Utterance u,
            List<TimedLabel> visemeKeys,
            Map<String, Integer> targetIndex,
            String silenceTarget) {
        List<TimedLabel> phones = u.phones();
        if (visemeKeys.size() != phones.size()) {
            throw new IllegalArgumentException(
                    visemeKeys.size() + " viseme keys for " + phones.size() + " phones");
        }
        Builder b = new Builder(u, targetIndex, silenceTarget, 2 * phones.size() + 1);
        for (int i = 0; i < phones.size(); i++) {
            b.phone(i, phones.get(i), visemeKeys.get(i));
        }
        return b.build();
    }

    /**
     * The segments as they are added. Each phone's work is a method of its own: a loop that runs
     * once per utterance is compiled by HotSpot only after about a hundred utterances (its
     * thresholds count calls, and back edges only by the tens of thousands), so for the first
     * hundred lines of a session its body ran in the interpreter, the slowest part of building a
     * performance; a method called for every phone is compiled within the first utterance or two.
     */
    private static final class Builder {
        private final Utterance u;
        private final Map<String, Integer> targetIndex;
        private final String silenceTarget;
        private final double rate;
        private final VisemeSegments b;
        private int n;
        private double cursor;

        Builder(Utterance u, Map<String, Integer> targetIndex, String silenceTarget, int capacity) {
            this.u = u;
            this.targetIndex = targetIndex;
            this.silenceTarget = silenceTarget;
            this.rate = u.sampleRate();
            this.b = new VisemeSegments(capacity);
        }

        void phone(int i, TimedLabel phone, TimedLabel key) {
            if (key.start() != phone.start() || key.end() != phone.end()) {
                throw new IllegalArgumentException(
                        "viseme key " + i + " " + key + " does not cover phone " + phone);
            }
            int target;
            if (key.label().equals(silenceTarget)) {
                target = REST;
            } else {
                Integer t = targetIndex.get(key.label());
                if (t == null) {
                    throw InvalidInputException.inField(
                            "viseme keys",
                            "key " + i + " (phone " + phone.label() + ")",
                            "unknown morph target '"
                                    + key.label()
                                    + "', expected a target of the viseme set or '"
                                    + silenceTarget
                                    + "'");
                }
                target = t;
            }
            double s = Math.max(phone.start() / rate, cursor);
            double e = phone.end() / rate;
            if (e <= s) {
                return;
            }
            if (s > cursor) {
                put(cursor, s, REST, PhoneClass.SILENCE);
            }
            put(s, e, target, PhoneClass.of(phone.label(), u.alphabetAt(phone.start())));
            cursor = e;
        }

        VisemeSegments build() {
            double duration = u.durationSeconds();
            if (n > 0 && duration > cursor) {
                put(cursor, duration, REST, PhoneClass.SILENCE);
            }
            return new VisemeSegments(b, n);
        }

        private void put(double s, double e, int target, PhoneClass c) {
            b.start[n] = s;
            b.end[n] = e;
            b.target[n] = target;
            b.phoneClass[n] = c;
            n++;
        }
    }

    /**
     * Index of the segment containing {@code t} (the first below 0, the last at or past the end).
     */
    int indexAt(double t) {
        int i = Arrays.binarySearch(start, 0, count, t);
        if (i < 0) {
            i = -i - 2;
        }
        return Math.max(0, i);
    }

    double centre(int i) {
        return 0.5 * (start[i] + end[i]);
    }
}
