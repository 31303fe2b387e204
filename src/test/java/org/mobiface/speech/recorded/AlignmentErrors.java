package org.mobiface.speech.recorded;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;

/**
 * How far an aligned utterance is from the ground truth: word-boundary errors (starts, and ends
 * where the truth has them), phone-boundary errors (when both use the CMU phones, matched in
 * order), and the share of b/m/p whose aligned span overlaps the true one (the k-th bilabial of
 * each).
 */
final class AlignmentErrors {
    private static final Set<String> CMU_BILABIAL = Set.of("b", "m", "p");
    private static final Set<String> ESPEAK_BILABIAL = Set.of("b", "m", "p");

    final String name;
    final double[] wordErrors;
    final double[] phoneErrors;
    final int bilabials;
    final int bilabialsOverlapping;

    private AlignmentErrors(
            String name, double[] word, double[] phone, int bilabials, int overlapping) {
        this.name = name;
        this.wordErrors = word;
        this.phoneErrors = phone;
        this.bilabials = bilabials;
        this.bilabialsOverlapping = overlapping;
    }

    static AlignmentErrors of(GroundTruth truth, Utterance aligned) {
        int rate = aligned.sampleRate();
        List<TimedLabel> words = aligned.words();
        if (words.size() != truth.words.size()) {
            throw new AssertionError(
                    truth.name
                            + ": "
                            + words.size()
                            + " aligned words, "
                            + truth.words.size()
                            + " true ones: "
                            + words
                            + " vs "
                            + truth.words.stream()
                                    .map(l -> String.format(Locale.ROOT, "%.3f", l.start))
                                    .toList()
                            + " phones "
                            + truth.phones.stream()
                                    .map(
                                            l ->
                                                    l.name
                                                            + "@"
                                                            + String.format(
                                                                    Locale.ROOT, "%.3f", l.start))
                                    .toList());
        }
        List<Double> we = new ArrayList<>();
        for (int i = 0; i < words.size(); i++) {
            GroundTruth.Label t = truth.words.get(i);
            we.add(Math.abs(words.get(i).startSeconds(rate) - t.start));
            if (!Double.isNaN(t.end)) {
                we.add(Math.abs(words.get(i).endSeconds(rate) - t.end));
            }
        }
        List<Double> pe = new ArrayList<>();
        List<TimedLabel> phones = aligned.phones();
        if (truth.cmuPhones && phones.size() == truth.phones.size()) {
            for (int i = 1; i < phones.size(); i++) {
                pe.add(Math.abs(phones.get(i).startSeconds(rate) - truth.phones.get(i).start));
            }
        }
        List<TimedLabel> ab = new ArrayList<>();
        for (TimedLabel p : phones) {
            if (CMU_BILABIAL.contains(p.label())) {
                ab.add(p);
            }
        }
        List<GroundTruth.Label> tb = new ArrayList<>();
        for (GroundTruth.Label p : truth.phones) {
            if ((truth.cmuPhones ? CMU_BILABIAL : ESPEAK_BILABIAL).contains(p.name)) {
                tb.add(p);
            }
        }
        int overlapping = 0;
        int n = Math.min(ab.size(), tb.size());
        for (int i = 0; i < n; i++) {
            double s = ab.get(i).startSeconds(rate);
            double e = ab.get(i).endSeconds(rate);
            if (s < tb.get(i).end && e > tb.get(i).start) {
                overlapping++;
            }
        }
        return new AlignmentErrors(
                truth.name, toArray(we), toArray(pe), Math.max(ab.size(), tb.size()), overlapping);
    }

    private static double[] toArray(List<Double> l) {
        double[] a = new double[l.size()];
        for (int i = 0; i < a.length; i++) {
            a[i] = l.get(i);
        }
        Arrays.sort(a);
        return a;
    }

    static double quantile(double[] sorted, double q) {
        if (sorted.length == 0) {
            return Double.NaN;
        }
        double p = q * (sorted.length - 1);
        int i = (int) Math.floor(p);
        int j = Math.min(sorted.length - 1, i + 1);
        return sorted[i] + (sorted[j] - sorted[i]) * (p - i);
    }

    double wordMedianMs() {
        return 1000 * quantile(wordErrors, 0.5);
    }

    double wordP95Ms() {
        return 1000 * quantile(wordErrors, 0.95);
    }

    double bilabialShare() {
        return bilabials == 0 ? Double.NaN : bilabialsOverlapping / (double) bilabials;
    }

    /** One Markdown table row. */
    String row(double confidence) {
        return String.format(
                Locale.ROOT,
                "| %s | %.0f | %.0f | %s | %s | %d/%d (%.0f %%) | %.2f |",
                name,
                wordMedianMs(),
                wordP95Ms(),
                phoneErrors.length == 0
                        ? "n/a"
                        : String.format(Locale.ROOT, "%.0f", 1000 * quantile(phoneErrors, 0.5)),
                phoneErrors.length == 0
                        ? "n/a"
                        : String.format(Locale.ROOT, "%.0f", 1000 * quantile(phoneErrors, 0.95)),
                bilabialsOverlapping,
                bilabials,
                100 * bilabialShare(),
                confidence);
    }
}
