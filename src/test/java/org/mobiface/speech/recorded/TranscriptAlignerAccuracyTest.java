package org.mobiface.speech.recorded;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mobiface.core.align.ForcedAligner;
import org.mobiface.core.script.Script;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * Forced alignment against exact ground truth from other voices and engines (see {@link
 * GroundTruth}), clean, time-stretched by 0.85 and 1.15, and with 20 dB SNR noise. The bounds are
 * generous (the issue's: median word-boundary error at most 50 ms); the real figures are printed as
 * a Markdown table on stdout and copied into BENCHMARKS.md.
 */
class TranscriptAlignerAccuracyTest {
    static final String TEXT =
            "Bob met a bright young poet by the harbor. Maybe the people will bring ample bread"
                    + " and plums. My mother baked a pumpkin pie before the storm began. We"
                    + " watched the boats come home at dusk.";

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
                "| recording | word median ms | word p95 ms | phone median ms | phone p95 ms |"
                        + " b/m/p overlapping | confidence |");
        System.out.println("|---|---|---|---|---|---|---|");
        rows.forEach(System.out::println);
    }

    private AlignmentErrors check(GroundTruth truth) throws java.io.IOException {
        long t0 = System.nanoTime();
        ForcedAligner.Result r =
                new TranscriptAligner(reference)
                        .align(Script.ofText("<text>", TEXT), "<text>", truth.recording, w -> {});
        double seconds = (System.nanoTime() - t0) / 1e9;
        AlignmentErrors e = AlignmentErrors.of(truth, r.utterance());
        rows.add(e.row(r.confidence()));
        String corpus = System.getProperty("mobiface.alignCorpus");
        if (corpus != null) {
            AlignmentCorpus.write(Path.of(corpus), truth, TEXT, r.utterance(), seconds);
        }
        return e;
    }

    @Test
    void kevinAtEightKilohertz() throws Exception {
        GroundTruth kevin = GroundTruth.kevin(TEXT);
        for (GroundTruth t :
                List.of(
                        kevin,
                        kevin.stretched(0.85, dir),
                        kevin.stretched(1.15, dir),
                        kevin.noisy(20, 1))) {
            AlignmentErrors e = check(t);
            assertTrue(e.wordMedianMs() <= 50, t.name + ": median " + e.wordMedianMs());
            assertTrue(e.bilabialShare() >= 0.8, t.name + ": b/m/p " + e.bilabialShare());
        }
    }

    @Test
    void espeak() throws Exception {
        GroundTruth es = GroundTruth.espeak(TEXT);
        for (GroundTruth t :
                List.of(es, es.stretched(0.85, dir), es.stretched(1.15, dir), es.noisy(20, 1))) {
            AlignmentErrors e = check(t);
            assertTrue(e.wordMedianMs() <= 50, t.name + ": median " + e.wordMedianMs());
            assertTrue(e.bilabialShare() >= 0.6, t.name + ": b/m/p " + e.bilabialShare());
        }
    }
}
