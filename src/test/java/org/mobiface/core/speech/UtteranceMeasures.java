package org.mobiface.core.speech;

import java.util.ArrayList;
import java.util.List;

/** What the engine tests read off an utterance: labels and loudness. */
public final class UtteranceMeasures {
    private UtteranceMeasures() {}

    /** The labels, in order. */
    public static List<String> labels(List<TimedLabel> list) {
        List<String> out = new ArrayList<>();
        for (TimedLabel t : list) {
            out.add(t.label());
        }
        return out;
    }

    /** Root mean square of the samples in {@code [start, end)}; 0 when empty. */
    public static double rms(Utterance u, long start, long end) {
        double sum = 0;
        for (long i = start; i < end; i++) {
            double s = u.sample((int) i);
            sum += s * s;
        }
        return end > start ? Math.sqrt(sum / (end - start)) : 0;
    }
}
