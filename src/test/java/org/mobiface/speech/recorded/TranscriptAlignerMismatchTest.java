package org.mobiface.speech.recorded;

import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.align.ForcedAligner;
import org.mobiface.core.audio.PcmRecording;
import org.mobiface.core.script.Script;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/** A transcript that is not what the recording says is refused; a right one is not. */
class TranscriptAlignerMismatchTest {
    static final String OTHER =
            "Seven tired sailors quietly fixed the long rope. Three cats sat in the sun near the"
                    + " door. Nobody could guess the right answer to that question at all. The"
                    + " train left the station later than usual.";

    private static FreeTTSSynthesizer reference;
    private static final List<String> seen = new ArrayList<>();

    @BeforeAll
    static void allocate() {
        reference = new FreeTTSSynthesizer("kevin16");
        reference.allocate();
    }

    @AfterAll
    static void free() {
        reference.deallocate();
        seen.forEach(System.out::println);
    }

    private static void refused(String text, PcmRecording rec) {
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () ->
                                new TranscriptAligner(reference)
                                        .align(Script.ofText("t", text), "t.txt", rec, w -> {}));
        assertTrue(e.getMessage().startsWith("t.txt: does not match"), e.getMessage());
        seen.add("refused: " + e.getMessage());
    }

    private static void accepted(String text, PcmRecording rec) {
        List<String> warnings = new ArrayList<>();
        ForcedAligner.Result r =
                new TranscriptAligner(reference)
                        .align(Script.ofText("t", text), "t.txt", rec, warnings::add);
        assertTrue(warnings.isEmpty(), warnings.toString());
        seen.add("accepted: confidence " + r.confidence());
    }

    @Test
    void otherWordsAreRefusedTheRightOnesAccepted() {
        String text = TranscriptAlignerAccuracyTest.TEXT;
        GroundTruth kevin = GroundTruth.kevin(text);
        GroundTruth es = GroundTruth.espeak(text);
        GroundTruth esOther = GroundTruth.espeak(OTHER);
        accepted(text, kevin.recording);
        accepted(text, es.recording);
        accepted(OTHER, esOther.recording);
        refused(OTHER, kevin.recording);
        refused(OTHER, es.recording);
        refused(text, esOther.recording);
    }

    @Test
    void noiseIsRefused() {
        short[] noise = new short[16000 * 11];
        Random r = new Random(3);
        for (int i = 0; i < noise.length; i++) {
            noise[i] = (short) (3000 * r.nextGaussian());
        }
        refused(
                TranscriptAlignerAccuracyTest.TEXT,
                new PcmRecording("noise", 16000, noise, 1, "mono"));
    }

    @Test
    void aTranscriptFarTooLongIsRefusedBeforeAligning() {
        short[] second = new short[16000];
        refused(
                TranscriptAlignerAccuracyTest.TEXT,
                new PcmRecording("short", 16000, second, 1, "mono"));
    }
}
