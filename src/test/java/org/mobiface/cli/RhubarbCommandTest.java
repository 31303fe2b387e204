package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;
import org.mobiface.export.WavFiles;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * {@code mobiface rhubarb} as Rhubarb's integrations run it, in a child process: the Blender
 * add-on's exact line (no dialog file: phones recognised by PocketSphinx), and with a dialog file
 * (aligned).
 */
class RhubarbCommandTest {
    private static final Set<String> SHAPES = Set.of("A", "B", "C", "D", "E", "F", "G", "H", "X");
    private static final ObjectMapper JSON =
            new ObjectMapper()
                    .enable(
                            com.fasterxml.jackson.databind.DeserializationFeature
                                    .FAIL_ON_TRAILING_TOKENS);

    @TempDir static Path dir;

    static Utterance truth;

    @BeforeAll
    static void record() throws Exception {
        try (FreeTTSSynthesizer kevin = new FreeTTSSynthesizer("kevin")) {
            kevin.allocate();
            truth = kevin.speak(Script.ofText("kevin", RecordedSpeechTest.TEXT), null);
        }
        WavFiles.write(truth, dir.resolve("input.wav"));
        Files.writeString(dir.resolve("dialog.txt"), RecordedSpeechTest.TEXT + "\n");
    }

    /** Valid Rhubarb JSON: metadata, then cues from 0 to the duration without gaps. */
    private static JsonNode checkRhubarbJson(byte[] out) throws Exception {
        JsonNode j = JSON.readTree(out);
        assertEquals(
                dir.resolve("input.wav").toAbsolutePath().toString(),
                j.path("metadata").path("soundFile").asText());
        double duration = j.path("metadata").path("duration").asDouble();
        assertEquals(Math.floor(truth.durationSeconds() * 100) / 100, duration, 1e-9);
        JsonNode cues = j.path("mouthCues");
        assertTrue(cues.size() > 5, "cues: " + cues);
        double at = 0;
        for (JsonNode c : cues) {
            assertEquals(at, c.path("start").asDouble(), 1e-9, "contiguous: " + c);
            assertTrue(c.path("end").asDouble() > c.path("start").asDouble(), c.toString());
            assertTrue(SHAPES.contains(c.path("value").asText()), c.toString());
            at = c.path("end").asDouble();
        }
        assertEquals(duration, at, 1e-9);
        return cues;
    }

    /** Every stderr line is a JSON status event: start, progress..., success. */
    private static void checkMachineReadable(CliProcess r) throws Exception {
        List<String> types = new ArrayList<>();
        double lastProgress = -1;
        for (String line : r.errLines()) {
            JsonNode e = JSON.readTree(line);
            String type = e.path("type").asText();
            types.add(type);
            assertTrue(e.path("log").path("message").isTextual(), line);
            if (type.equals("progress")) {
                double v = e.path("value").asDouble();
                assertTrue(v > lastProgress && v <= 1, line);
                lastProgress = v;
            }
        }
        assertEquals("start", types.get(0), types.toString());
        assertEquals("success", types.get(types.size() - 1), types.toString());
        assertTrue(types.contains("progress"), types.toString());
        assertEquals(1.0, lastProgress, 1e-9);
    }

    @Test
    void theBlenderAddOnsLineGivesRhubarbJsonAndMachineReadableStatus() throws Exception {
        CliProcess r =
                CliProcess.run(
                        dir,
                        "rhubarb",
                        "-f",
                        "json",
                        "--machineReadable",
                        "--extendedShapes",
                        "GHX",
                        "-r",
                        "pocketSphinx",
                        "input.wav");
        assertEquals(0, r.exitCode, r.stderr);
        checkRhubarbJson(r.stdout);
        checkMachineReadable(r);
        assertTrue(r.stderr.contains("recognised by PocketSphinx"), r.stderr);
    }

    @Test
    void withADialogFileTheClosedMouthIsAtTheTrueBmp() throws Exception {
        CliProcess r =
                CliProcess.run(
                        dir,
                        "rhubarb",
                        "-f",
                        "json",
                        "--machineReadable",
                        "-d",
                        "dialog.txt",
                        "-o",
                        "cues.json",
                        "input.wav");
        assertEquals(0, r.exitCode, r.stderr);
        checkMachineReadable(r);
        JsonNode cues = checkRhubarbJson(Files.readAllBytes(dir.resolve("cues.json")));
        int hit = 0;
        List<TimedLabel> bmp = RecordedSpeechTest.bilabials(truth);
        for (TimedLabel p : bmp) {
            double mid = 0.5 * (p.startSeconds(8000) + p.endSeconds(8000));
            for (JsonNode c : cues) {
                if (c.path("start").asDouble() <= mid && mid < c.path("end").asDouble()) {
                    if (c.path("value").asText().equals("A")) {
                        hit++;
                    }
                }
            }
        }
        assertEquals(bmp.size(), hit, "shape A (closed) at the middle of every true b/m/p");
    }

    @Test
    void otherFormatsAndBasicShapes() throws Exception {
        CliProcess tsv =
                CliProcess.run(
                        dir,
                        "rhubarb",
                        "-q",
                        "-d",
                        "dialog.txt",
                        "--extendedShapes",
                        "",
                        "input.wav");
        assertEquals(0, tsv.exitCode, tsv.stderr);
        assertEquals("", tsv.stderr, "quiet");
        String[] rows = tsv.out().split("\n");
        for (String row : rows) {
            assertTrue(row.matches("\\d+\\.\\d\\d\t[A-F]"), "basic shapes only: " + row);
        }
        CliProcess dat =
                CliProcess.run(
                        dir,
                        "rhubarb",
                        "-q",
                        "-d",
                        "dialog.txt",
                        "-f",
                        "dat",
                        "--datFrameRate",
                        "30",
                        "--datUsePrestonBlair",
                        "input.wav");
        assertEquals(0, dat.exitCode, dat.stderr);
        assertTrue(dat.out().startsWith("MohoSwitch1\n"), dat.out());
        assertTrue(dat.out().contains(" MBP\n"), dat.out());
        CliProcess xml =
                CliProcess.run(dir, "rhubarb", "-q", "-d", "dialog.txt", "-f", "xml", "input.wav");
        assertEquals(0, xml.exitCode, xml.stderr);
        assertTrue(xml.out().contains("<rhubarbResult>"), xml.out());
    }

    @Test
    void aFailureIsOneMachineReadableLineAndExitTwo() throws Exception {
        Files.writeString(dir.resolve("notes.wav"), "not audio at all");
        CliProcess r =
                CliProcess.run(
                        dir,
                        "rhubarb",
                        "-f",
                        "json",
                        "--machineReadable",
                        "-o",
                        "x.json",
                        "notes.wav");
        assertEquals(2, r.exitCode, r.stderr);
        List<String> lines = r.errLines();
        JsonNode last = JSON.readTree(lines.get(lines.size() - 1));
        assertEquals("failure", last.path("type").asText());
        assertTrue(last.path("reason").asText().startsWith("notes.wav: "), r.stderr);
        for (String l : lines) {
            JSON.readTree(l);
        }
        assertTrue(!Files.exists(dir.resolve("x.json")));
    }
}
