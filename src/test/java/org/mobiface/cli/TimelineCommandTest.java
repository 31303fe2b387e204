package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.sound.sampled.AudioFormat;
import javax.sound.sampled.AudioInputStream;
import javax.sound.sampled.AudioSystem;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code mobiface timeline} end to end through FreeTTS, as a user runs it. */
class TimelineCommandTest {
    private static final ObjectMapper JSON = new ObjectMapper();
    @TempDir static Path dir;
    private static CliProcess paper;

    @BeforeAll
    static void speakThePapersSample() throws IOException, InterruptedException {
        Files.copy(Path.of("examples/paper.xml"), dir.resolve("paper.xml"));
        paper = CliProcess.run(dir, "timeline", "paper.xml", "--wav", "paper.wav");
        assertEquals(0, paper.exitCode, paper.stderr);
    }

    @Test
    void thePapersSampleGivesTheDocumentedTimeline() throws IOException {
        JsonNode t = JSON.readTree(paper.stdout);
        for (String key :
                new String[] {
                    "sampleRate",
                    "duration",
                    "fps",
                    "visemeSet",
                    "words",
                    "phonemes",
                    "visemes",
                    "expressions",
                    "frames"
                }) {
            assertTrue(t.has(key), "has " + key);
        }
        assertEquals(16000, t.get("sampleRate").asInt());
        assertEquals(30, t.get("fps").asInt());
        assertEquals("facegen16", t.get("visemeSet").asText());
        List<String> words = new ArrayList<>();
        t.get("words").forEach(w -> words.add(w.get("word").asText()));
        assertEquals(
                List.of(
                        "your", "message", "has", "been", "sent", "thank", "you", "for", "using",
                        "our", "service"),
                words);
        JsonNode joy = null;
        for (JsonNode e : t.get("expressions")) {
            if (e.get("emotion").asText().equals("joy")) {
                joy = e;
            }
        }
        assertTrue(joy != null, "a joy span");
        double thank = t.get("words").get(5).get("start").asDouble();
        assertEquals(thank, joy.get("start").asDouble(), 0.050);
        double duration = t.get("duration").asDouble();
        assertEquals(Math.round(duration * 30), t.get("frames").size());
        JsonNode last = t.get("phonemes").get(t.get("phonemes").size() - 1);
        assertEquals(duration, last.get("end").asDouble(), 1e-3);
        for (JsonNode f : t.get("frames")) {
            f.get("weights")
                    .fields()
                    .forEachRemaining(
                            w ->
                                    assertTrue(
                                            w.getValue().asDouble() >= 0
                                                    && w.getValue().asDouble() <= 1,
                                            w.toString()));
        }
    }

    @Test
    void everyFrameMeasuresTheMouthOfTheDefaultHeadAndTheLipsCloseOnM() throws IOException {
        JsonNode t = JSON.readTree(paper.stdout);
        int closures = 0;
        double widest = 0;
        for (JsonNode f : t.get("frames")) {
            JsonNode mouth = f.get("mouth");
            assertTrue(mouth != null && mouth.has("open") && mouth.has("width"), f.toString());
            if (f.get("weights").get("viseme3").asDouble() == 1.0) {
                closures++;
                assertEquals(0.0, mouth.get("open").asDouble(), 0.01, "lips closed at " + f);
            }
            widest = Math.max(widest, mouth.get("open").asDouble());
        }
        assertTrue(closures >= 2, "'message' and 'been' have full closures: " + closures);
        assertTrue(widest > 0.2, "the mouth opens while speaking: " + widest);
    }

    @Test
    void theWavIsTheSpeechTheTimelineDescribes() throws Exception {
        JsonNode t = JSON.readTree(paper.stdout);
        try (AudioInputStream in =
                AudioSystem.getAudioInputStream(dir.resolve("paper.wav").toFile())) {
            AudioFormat f = in.getFormat();
            assertEquals(16000f, f.getSampleRate());
            assertEquals(16, f.getSampleSizeInBits());
            assertEquals(1, f.getChannels());
            assertEquals(t.get("duration").asDouble(), in.getFrameLength() / 16000.0, 1e-6);
        }
    }

    @Test
    void sameInputAndSeedGiveByteIdenticalOutput() throws IOException, InterruptedException {
        CliProcess again = CliProcess.run(dir, "timeline", "paper.xml", "--quiet");
        assertEquals(0, again.exitCode, again.stderr);
        assertArrayEquals(paper.stdout, again.stdout);
        assertEquals("", again.stderr, "--quiet prints nothing");
    }

    @Test
    void tsvHasOneRowPerVisemeCue() throws IOException, InterruptedException {
        CliProcess tsv = CliProcess.run(dir, "timeline", "paper.xml", "--format", "tsv", "-q");
        assertEquals(0, tsv.exitCode, tsv.stderr);
        String[] rows = tsv.out().split("\n");
        assertTrue(
                rows[0].startsWith("# mobiface viseme cues, set facegen16@")
                        && rows[0].contains("--format rhubarb-tsv"),
                "says what it is: " + rows[0]);
        assertEquals("start\tend\tviseme", rows[1]);
        JsonNode t = JSON.readTree(paper.stdout);
        assertEquals(t.get("visemes").size(), rows.length - 2);
        String[] first = rows[2].split("\t");
        assertEquals(3, first.length);
        assertEquals(t.get("visemes").get(0).get("viseme").asText(), first[2]);
    }

    @Test
    void rhubarbFormatUsesRhubarbsMouthShapes() throws IOException, InterruptedException {
        CliProcess r =
                CliProcess.run(
                        dir,
                        "timeline",
                        "--text",
                        "Bob met me.",
                        "--format",
                        "rhubarb",
                        "-q",
                        "-o",
                        "cues.json");
        assertEquals(0, r.exitCode, r.stderr);
        JsonNode rh = JSON.readTree(dir.resolve("cues.json").toFile());
        assertTrue(rh.get("metadata").has("duration"));
        double previousEnd = 0;
        boolean closed = false;
        for (JsonNode c : rh.get("mouthCues")) {
            String v = c.get("value").asText();
            assertTrue(v.matches("[A-HX]"), v);
            assertEquals(previousEnd, c.get("start").asDouble(), 1e-9, "cues tile the audio");
            previousEnd = c.get("end").asDouble();
            closed |= v.equals("A");
        }
        assertTrue(closed, "b and m close the lips (shape A)");
    }

    @Test
    void plainTextFromStdinIsNeutralSpeech() throws IOException, InterruptedException {
        CliProcess r =
                CliProcess.run(
                        dir, "hello world".getBytes(StandardCharsets.UTF_8), "timeline", "-", "-q");
        assertEquals(0, r.exitCode, r.stderr);
        JsonNode t = JSON.readTree(r.stdout);
        assertEquals("hello", t.get("words").get(0).get("word").asText());
        assertEquals("neutral", t.get("expressions").get(0).get("emotion").asText());
    }
}
