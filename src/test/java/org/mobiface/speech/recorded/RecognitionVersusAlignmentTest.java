package org.mobiface.speech.recorded;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSet;
import org.mobiface.core.viseme.VisemeSets;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * How much worse lip-sync is without a transcript: the same recordings lip-synced by alignment
 * (with the transcript) and by PocketSphinx phone recognition (without), scored on what a face
 * shows: the share of the time the Rhubarb mouth shape (preston-blair table) is the true one (kevin
 * recordings, whose true phones are CMU phones), and for b/m/p the recall (true ones whose middle
 * falls in a b/m/p of the result) and precision (result b/m/p whose middle falls in a true one).
 * Figures are printed as a Markdown table (BENCHMARKS.md); the asserts only say that alignment is
 * the better one and that recognition finds some closures.
 */
class RecognitionVersusAlignmentTest {
    private static final Set<String> BMP = Set.of("b", "m", "p");
    private static FreeTTSSynthesizer reference;
    private static final List<String> rows = new ArrayList<>();

    @TempDir Path dir;

    @BeforeAll
    static void allocate() {
        reference = new FreeTTSSynthesizer("kevin16");
        reference.allocate();
    }

    @AfterAll
    static void report() {
        reference.deallocate();
        System.out.println(
                "| recording | method | shape agreement | b/m/p recall | b/m/p precision |");
        System.out.println("|---|---|---|---|---|");
        rows.forEach(System.out::println);
    }

    /** Share of 10 ms steps where the result's shape equals the truth's (CMU phones both). */
    static double shapeAgreement(List<GroundTruth.Label> truth, Utterance u) {
        VisemeSet set = VisemeSets.builtin("preston-blair");
        double end = u.durationSeconds();
        int same = 0;
        int all = 0;
        int ti = 0;
        int ui = 0;
        List<TimedLabel> phones = u.phones();
        for (double t = 0.005; t < end; t += 0.01) {
            while (ti + 1 < truth.size() && truth.get(ti).end <= t) {
                ti++;
            }
            while (ui + 1 < phones.size() && phones.get(ui).endSeconds(u.sampleRate()) <= t) {
                ui++;
            }
            String a = set.visemeOf(truth.get(ti).name);
            String b = set.visemeOf(phones.get(ui).label());
            all++;
            if (a.equals(b)) {
                same++;
            }
        }
        return same / (double) all;
    }

    private static boolean inside(double t, List<double[]> spans) {
        for (double[] s : spans) {
            if (s[0] <= t && t < s[1]) {
                return true;
            }
        }
        return false;
    }

    /** {recall, precision} of b/m/p by middles. */
    static double[] bilabials(GroundTruth truth, Utterance u) {
        List<double[]> t = new ArrayList<>();
        for (GroundTruth.Label l : truth.phones) {
            if (BMP.contains(l.name)) {
                t.add(new double[] {l.start, l.end});
            }
        }
        List<double[]> r = new ArrayList<>();
        for (TimedLabel p : u.phones()) {
            if (BMP.contains(p.label())) {
                r.add(new double[] {p.startSeconds(u.sampleRate()), p.endSeconds(u.sampleRate())});
            }
        }
        int found = 0;
        for (double[] s : t) {
            found += inside(0.5 * (s[0] + s[1]), r) ? 1 : 0;
        }
        int right = 0;
        for (double[] s : r) {
            right += inside(0.5 * (s[0] + s[1]), t) ? 1 : 0;
        }
        return new double[] {
            t.isEmpty() ? Double.NaN : found / (double) t.size(),
            r.isEmpty() ? 0 : right / (double) r.size()
        };
    }

    private void compare(GroundTruth truth, double[] alignedOut, double[] recognisedOut) {
        Utterance aligned =
                new TranscriptAligner(reference)
                        .align(
                                Script.ofText("t", TranscriptAlignerAccuracyTest.TEXT),
                                "t",
                                truth.recording,
                                w -> {})
                        .utterance();
        Utterance recognised = PhoneRecognizer.recognise(truth.recording, m -> {});
        Object[][] results = {
            {"aligned with transcript", aligned}, {"PocketSphinx phone loop", recognised}
        };
        for (int k = 0; k < 2; k++) {
            Utterance u = (Utterance) results[k][1];
            double shapes = truth.cmuPhones ? shapeAgreement(truth.phones, u) : Double.NaN;
            double[] bmp = bilabials(truth, u);
            double[] out = k == 0 ? alignedOut : recognisedOut;
            out[0] = shapes;
            out[1] = bmp[0];
            out[2] = bmp[1];
            rows.add(
                    String.format(
                            Locale.ROOT,
                            "| %s | %s | %s | %.0f %% | %.0f %% |",
                            truth.name,
                            results[k][0],
                            Double.isNaN(shapes)
                                    ? "n/a"
                                    : String.format(Locale.ROOT, "%.0f %%", 100 * shapes),
                            100 * bmp[0],
                            100 * bmp[1]));
        }
    }

    @Test
    void withoutATranscriptLipSyncIsWorseButFindsClosures() throws Exception {
        assertTrue(
                PhoneRecognizer.available(), "PocketSphinx (libpocketsphinx3, pocketsphinx-en-us)");
        GroundTruth kevin = GroundTruth.kevin(TranscriptAlignerAccuracyTest.TEXT);
        GroundTruth es = GroundTruth.espeak(TranscriptAlignerAccuracyTest.TEXT);
        for (GroundTruth t : List.of(kevin, kevin.noisy(20, 1), es, es.stretched(0.85, dir))) {
            double[] a = new double[3];
            double[] r = new double[3];
            compare(t, a, r);
            assertTrue(a[1] > r[1], t.name + ": alignment finds more b/m/p than recognition");
            assertTrue(r[1] >= 0.1, t.name + ": recognition finds some b/m/p: " + r[1]);
            if (t.cmuPhones) {
                assertTrue(a[0] > r[0], t.name + ": alignment agrees more on shapes");
            }
        }
    }
}
