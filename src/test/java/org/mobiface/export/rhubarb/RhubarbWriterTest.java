package org.mobiface.export.rhubarb;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.viseme.VisemeSets;

/**
 * The writers against the examples of Rhubarb's README ("Output formats": a person saying "Hi",
 * cues X D C B X at 0.00, 0.05, 0.27, 0.31, 0.43, end 0.47), byte for byte, and the rules of its
 * exporters' source: truncation to centiseconds, Moho frame numbers, shape-set conversion.
 */
class RhubarbWriterTest {
    private static final int RATE = 16000;

    /** Cues from (centiseconds, letter) pairs, the last boundary the end. */
    private static List<TimedLabel> cues(Object... csAndShape) {
        List<TimedLabel> out = new ArrayList<>();
        for (int i = 0; i + 2 < csAndShape.length; i += 2) {
            long start = (Integer) csAndShape[i] * (RATE / 100L);
            long end = (Integer) csAndShape[i + 2] * (RATE / 100L);
            out.add(new TimedLabel((String) csAndShape[i + 1], start, end));
        }
        return out;
    }

    private static MouthCues hi() {
        return MouthCues.of(
                cues(0, "X", 5, "D", 27, "C", 31, "B", 43, "X", 47), RATE, 47 * 160, ShapeSet.ALL);
    }

    @Test
    void jsonIsTheReadmesExample() {
        String path = "C:\\Users\\Daniel\\Desktop\\av\\hi\\hi.wav";
        assertEquals(
                "{\n"
                        + "  \"metadata\": {\n"
                        + "    \"soundFile\": \"C:\\\\Users\\\\Daniel\\\\Desktop\\\\av\\\\hi\\\\hi.wav\",\n"
                        + "    \"duration\": 0.47\n"
                        + "  },\n"
                        + "  \"mouthCues\": [\n"
                        + "    { \"start\": 0.00, \"end\": 0.05, \"value\": \"X\" },\n"
                        + "    { \"start\": 0.05, \"end\": 0.27, \"value\": \"D\" },\n"
                        + "    { \"start\": 0.27, \"end\": 0.31, \"value\": \"C\" },\n"
                        + "    { \"start\": 0.31, \"end\": 0.43, \"value\": \"B\" },\n"
                        + "    { \"start\": 0.43, \"end\": 0.47, \"value\": \"X\" }\n"
                        + "  ]\n"
                        + "}\n",
                RhubarbWriter.json(hi(), path));
    }

    @Test
    void tsvIsTheReadmesExample() {
        assertEquals(
                "0.00\tX\n0.05\tD\n0.27\tC\n0.31\tB\n0.43\tX\n0.47\tX\n", RhubarbWriter.tsv(hi()));
    }

    @Test
    void xmlIsTheReadmesExample() {
        assertEquals(
                "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
                        + "<rhubarbResult>\n"
                        + "  <metadata>\n"
                        + "    <soundFile>C:\\Users\\Daniel\\Desktop\\av\\hi\\hi.wav</soundFile>\n"
                        + "    <duration>0.47</duration>\n"
                        + "  </metadata>\n"
                        + "  <mouthCues>\n"
                        + "    <mouthCue start=\"0.00\" end=\"0.05\">X</mouthCue>\n"
                        + "    <mouthCue start=\"0.05\" end=\"0.27\">D</mouthCue>\n"
                        + "    <mouthCue start=\"0.27\" end=\"0.31\">C</mouthCue>\n"
                        + "    <mouthCue start=\"0.31\" end=\"0.43\">B</mouthCue>\n"
                        + "    <mouthCue start=\"0.43\" end=\"0.47\">X</mouthCue>\n"
                        + "  </mouthCues>\n"
                        + "</rhubarbResult>\n",
                RhubarbWriter.xml(hi(), "C:\\Users\\Daniel\\Desktop\\av\\hi\\hi.wav"));
    }

    @Test
    void withoutARecordingTheSoundFileIsEmpty() {
        assertTrue(RhubarbWriter.json(hi(), "").contains("\"soundFile\": \"\",\n"));
        assertTrue(RhubarbWriter.xml(hi(), "").contains("    <soundFile/>\n"));
    }

    @Test
    void mohoFrameNumbersAt24And30Fps() {
        // frame = 1 + floor(fps * t): at 24 fps 0.05 s is 2.2 -> 2, 0.27 s 7.48 -> 7, ...
        assertEquals(
                "MohoSwitch1\n1 X\n2 D\n7 C\n8 B\n11 X\n12 X\n",
                RhubarbWriter.dat(hi(), 24, false));
        // at 30 fps 0.27 s is 9.1 -> 9, 0.31 s 10.3 -> 10, 0.43 s 13.9 -> 13, end 0.47 s 15.1
        assertEquals(
                "MohoSwitch1\n1 X\n2 D\n9 C\n10 B\n13 X\n15 X\n",
                RhubarbWriter.dat(hi(), 30, false));
        assertEquals(
                "MohoSwitch1\n1 rest\n2 AI\n7 E\n8 etc\n11 rest\n12 rest\n",
                RhubarbWriter.dat(hi(), 24, true));
    }

    @Test
    void mohoSkipsACueThatStartsOnTheFrameOfTheOneBeforeAndNeverRepeatsTheEndFrame() {
        // 0.04 s at 24 fps is frame 1 + 0.96 -> 1, taken by the first cue; the end (0.08 s,
        // frame 2) is then taken by A, so the closing X moves to frame 3.
        MouthCues c = MouthCues.of(cues(0, "X", 4, "D", 5, "A", 8), RATE, 8 * 160, ShapeSet.ALL);
        assertEquals("MohoSwitch1\n1 X\n2 A\n3 X\n", RhubarbWriter.dat(c, 24, false));
    }

    @Test
    void mohoRefusesFrameRatesRhubarbRefuses() {
        assertThrows(InvalidInputException.class, () -> RhubarbWriter.dat(hi(), 23.9, false));
        assertThrows(InvalidInputException.class, () -> RhubarbWriter.dat(hi(), 101, false));
    }

    @Test
    void timesAreTruncatedToCentiseconds() {
        // 7519 samples at 16 kHz are 0.469 94 s: Rhubarb's "truncated to a multiple of 0.01s".
        MouthCues c =
                MouthCues.of(
                        List.of(new TimedLabel("X", 0, 159), new TimedLabel("D", 159, 7519)),
                        RATE,
                        7519,
                        ShapeSet.ALL);
        assertEquals(46, c.duration());
        assertEquals(1, c.size(), "the 9.9 ms X vanishes and D starts at 0");
        assertEquals(MouthShape.D, c.shape(0));
        assertEquals("0.00\tD\n0.46\tX\n", RhubarbWriter.tsv(c));
    }

    @Test
    void cuesAreContiguousFromZeroToTheDurationWithGapsIdle() {
        List<TimedLabel> gappy =
                List.of(new TimedLabel("B", 800, 1600), new TimedLabel("B", 1600, 3200));
        MouthCues c = MouthCues.of(gappy, RATE, 4800, ShapeSet.ALL);
        assertEquals(3, c.size());
        assertEquals(0, c.start(0));
        assertEquals(MouthShape.X, c.shape(0));
        assertEquals(MouthShape.B, c.shape(1), "neighbours alike join");
        assertEquals(20, c.end(1));
        for (int i = 1; i < c.size(); i++) {
            assertEquals(c.end(i - 1), c.start(i));
        }
        assertEquals(c.duration(), c.end(c.size() - 1));
    }

    @Test
    void extendedShapesLeftOutBecomeTheirBasicShapes() {
        List<TimedLabel> all = cues(0, "X", 5, "G", 10, "H", 15, "A", 20, "X", 25);
        MouthCues basic = MouthCues.of(all, RATE, 25 * 160, ShapeSet.parseExtended(""));
        // X -> A, G -> A, H -> C, A, X -> A: A then C then A.
        assertEquals("0.00\tA\n0.10\tC\n0.15\tA\n0.25\tA\n", RhubarbWriter.tsv(basic));
        MouthCues onlyX = MouthCues.of(all, RATE, 25 * 160, ShapeSet.parseExtended("X"));
        assertEquals(
                "0.00\tX\n0.05\tA\n0.10\tC\n0.15\tA\n0.20\tX\n0.25\tX\n", RhubarbWriter.tsv(onlyX));
        assertEquals("GH", ShapeSet.parseExtended("HG").toString());
        InvalidInputException bad =
                assertThrows(InvalidInputException.class, () -> ShapeSet.parseExtended("GQ"));
        assertTrue(bad.getMessage().contains("--extended-shapes"), bad.getMessage());
    }

    @Test
    void anEmptyAnimationGetsRhubarbsDummyCue() {
        MouthCues none = MouthCues.of(List.of(), RATE, 0, ShapeSet.ALL);
        assertTrue(
                RhubarbWriter.json(none, "")
                        .contains("    { \"start\": 0.00, \"end\": 0.00, \"value\": \"X\" }\n"));
        assertEquals("0.00\tX\n", RhubarbWriter.tsv(none));
    }

    @Test
    void onlyRhubarbLettersCanBeWritten() {
        assertThrows(
                IllegalArgumentException.class,
                () -> MouthCues.of(cues(0, "sil", 5), RATE, 800, ShapeSet.ALL));
    }

    @Test
    void otherSetsMapThroughThePrestonBlairTableFromPhonesAndAreRefusedFromCuesAlone() {
        List<TimedLabel> phones =
                List.of(
                        new TimedLabel("pau", 0, 800),
                        new TimedLabel("k", 800, 1600),
                        new TimedLabel("aa", 1600, 3200),
                        new TimedLabel("m", 3200, 4000));
        List<TimedLabel> viaOculus =
                RhubarbShapes.fromPhones(phones, VisemeSets.builtin("oculus15"));
        assertEquals(
                RhubarbShapes.fromPhones(phones, VisemeSets.builtin("preston-blair")), viaOculus);
        List<String> labels = new ArrayList<>();
        viaOculus.forEach(c -> labels.add(c.label()));
        assertEquals(List.of("X", "B", "D", "A"), labels, "k is B, never kk; pau is X, never sil");
        InvalidInputException refused =
                assertThrows(
                        InvalidInputException.class,
                        () ->
                                RhubarbShapes.fromVisemeCues(
                                        List.of(new TimedLabel("kk", 0, 10)),
                                        VisemeSets.builtin("oculus15")));
        assertTrue(refused.getMessage().contains("oculus15"), refused.getMessage());
        assertTrue(!refused.getMessage().contains("\n"));
    }

    @Test
    void jsonEscapesAsRhubarbDoes() {
        assertEquals("a\\\"b\\\\c\\u00e9\\n", RhubarbWriter.escapeJson("a\"b\\cé\n"));
    }
}
