package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.sound.sampled.AudioInputStream;
import javax.sound.sampled.AudioSystem;
import javax.xml.parsers.DocumentBuilderFactory;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;

/**
 * {@code mobiface timeline} in Rhubarb Lip Sync's formats, end to end through FreeTTS: each file
 * checked field by field against the format as Rhubarb's README gives it, and the formats against
 * each other (one animation, four spellings).
 */
class TimelineRhubarbFormatsTest {
    private static final ObjectMapper JSON = new ObjectMapper();
    private static final String TEXT = "Five brave men fly home.";
    @TempDir static Path dir;
    private static CliProcess json;
    private static JsonNode cues;

    /** {@code mobiface timeline --text TEXT OPTIONS...} in the test's folder. */
    private static CliProcess timeline(String... options) throws IOException, InterruptedException {
        String[] args = new String[options.length + 3];
        args[0] = "timeline";
        args[1] = "--text";
        args[2] = TEXT;
        System.arraycopy(options, 0, args, 3, options.length);
        return CliProcess.run(dir, args);
    }

    @BeforeAll
    static void speak() throws IOException, InterruptedException {
        json = timeline("--format", "rhubarb", "--wav", "five.wav", "-q");
        assertEquals(0, json.exitCode, json.stderr);
        cues = JSON.readTree(json.stdout);
    }

    @Test
    void jsonMetadataNamesTheWavAbsolutelyAndItsTruncatedDuration() throws Exception {
        JsonNode meta = cues.get("metadata");
        assertEquals(
                dir.resolve("five.wav").toAbsolutePath().toString(),
                meta.get("soundFile").asText());
        long frames;
        float rate;
        try (AudioInputStream in =
                AudioSystem.getAudioInputStream(dir.resolve("five.wav").toFile())) {
            frames = in.getFrameLength();
            rate = in.getFormat().getSampleRate();
        }
        long centiseconds = (long) (frames * 100 / rate);
        String text = json.out();
        assertTrue(
                text.contains(
                        String.format(
                                "\"duration\": %d.%02d\n", centiseconds / 100, centiseconds % 100)),
                "duration truncated to centiseconds, two decimals: " + text);
        assertEquals(2, cues.size(), "metadata and mouthCues only");
    }

    @Test
    void jsonCuesAreContiguousFromZeroToTheDurationInRhubarbLetters() {
        double duration = cues.get("metadata").get("duration").asDouble();
        double at = 0;
        String previous = null;
        boolean closed = false;
        boolean fv = false;
        for (JsonNode c : cues.get("mouthCues")) {
            assertEquals(3, c.size(), c.toString());
            String v = c.get("value").asText();
            assertTrue(v.matches("[A-HX]"), v);
            assertEquals(at, c.get("start").asDouble(), 1e-9, "contiguous at " + c);
            assertTrue(c.get("end").asDouble() > at, "non-empty " + c);
            assertFalse(v.equals(previous), "neighbours differ (Rhubarb joins them): " + c);
            at = c.get("end").asDouble();
            previous = v;
            closed |= v.equals("A");
            fv |= v.equals("G");
        }
        assertEquals(duration, at, 1e-9, "the last cue ends at the duration");
        assertTrue(closed && fv, "b, m close the lips (A); f, v are G");
        assertTrue(
                json.out().matches("(?s).*\"start\": 0\\.00, \"end\": \\d+\\.\\d\\d, .*"),
                "two decimals");
    }

    @Test
    void withoutWavTheSoundFileIsEmpty() throws IOException, InterruptedException {
        CliProcess r = timeline("--format", "rhubarb", "-q");
        assertEquals(0, r.exitCode, r.stderr);
        assertEquals("", JSON.readTree(r.stdout).get("metadata").get("soundFile").asText());
        assertEquals(cues.get("mouthCues"), JSON.readTree(r.stdout).get("mouthCues"));
    }

    @Test
    void tsvIsTimeTabShapeWithoutHeaderEndingWithTheClosedMouth()
            throws IOException, InterruptedException {
        CliProcess r = timeline("--format", "rhubarb-tsv", "-q");
        assertEquals(0, r.exitCode, r.stderr);
        String[] rows = r.out().split("\n");
        JsonNode mc = cues.get("mouthCues");
        assertEquals(mc.size() + 1, rows.length);
        for (int i = 0; i < mc.size(); i++) {
            assertEquals(
                    String.format(
                            "%.2f\t%s",
                            mc.get(i).get("start").asDouble(), mc.get(i).get("value").asText()),
                    rows[i]);
        }
        assertEquals(
                String.format(
                        Locale.ROOT, "%.2f\tX", cues.get("metadata").get("duration").asDouble()),
                rows[rows.length - 1]);
    }

    @Test
    void xmlHoldsTheSameCues() throws Exception {
        CliProcess r = timeline("-o", "five.xml", "--wav", "five.wav", "-q");
        assertEquals(0, r.exitCode, r.stderr);
        byte[] bytes = Files.readAllBytes(dir.resolve("five.xml"));
        assertTrue(
                new String(bytes, StandardCharsets.UTF_8)
                        .startsWith(
                                "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<rhubarbResult>\n"));
        DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
        f.setFeature("http://apache.org/xml/features/disallow-doctype-decl", true);
        Document doc = f.newDocumentBuilder().parse(new ByteArrayInputStream(bytes));
        Element meta = (Element) doc.getDocumentElement().getElementsByTagName("metadata").item(0);
        assertEquals(
                cues.get("metadata").get("soundFile").asText(),
                meta.getElementsByTagName("soundFile").item(0).getTextContent());
        assertEquals(
                String.format(Locale.ROOT, "%.2f", cues.get("metadata").get("duration").asDouble()),
                meta.getElementsByTagName("duration").item(0).getTextContent());
        NodeList mouth = doc.getElementsByTagName("mouthCue");
        JsonNode mc = cues.get("mouthCues");
        assertEquals(mc.size(), mouth.getLength());
        for (int i = 0; i < mc.size(); i++) {
            Element e = (Element) mouth.item(i);
            assertEquals(
                    String.format(Locale.ROOT, "%.2f", mc.get(i).get("start").asDouble()),
                    e.getAttribute("start"));
            assertEquals(
                    String.format(Locale.ROOT, "%.2f", mc.get(i).get("end").asDouble()),
                    e.getAttribute("end"));
            assertEquals(mc.get(i).get("value").asText(), e.getTextContent());
        }
    }

    @Test
    void mohoFrameNumbersAt24And30Fps() throws IOException, InterruptedException {
        for (int fps : new int[] {24, 30}) {
            CliProcess r = timeline("--format", "moho", "--dat-frame-rate", "" + fps, "-q");
            assertEquals(0, r.exitCode, r.stderr);
            List<String> expected = new ArrayList<>();
            expected.add("MohoSwitch1");
            int last = 0;
            for (JsonNode c : cues.get("mouthCues")) {
                int cs = (int) Math.round(c.get("start").asDouble() * 100);
                int frame = 1 + cs * fps / 100;
                if (frame != last) {
                    expected.add(frame + " " + c.get("value").asText());
                    last = frame;
                }
            }
            int end =
                    1
                            + (int)
                                            Math.round(
                                                    cues.get("metadata").get("duration").asDouble()
                                                            * 100)
                                    * fps
                                    / 100;
            expected.add((end == last ? end + 1 : end) + " X");
            assertEquals(String.join("\n", expected) + "\n", r.out(), fps + " fps");
        }
        CliProcess pb = timeline("-o", "five.dat", "--dat-use-preston-blair", "-q");
        assertEquals(0, pb.exitCode, pb.stderr);
        String dat = Files.readString(dir.resolve("five.dat"));
        assertTrue(
                dat.startsWith("MohoSwitch1\n1 rest\n")
                        && dat.contains(" MBP\n")
                        && dat.endsWith(" rest\n"),
                dat);
        CliProcess slow = timeline("--format", "moho", "--dat-frame-rate", "12");
        assertEquals(2, slow.exitCode);
        assertEquals(1, slow.errLines().size(), slow.stderr);
        assertTrue(slow.stderr.contains("--dat-frame-rate"), slow.stderr);
    }

    @Test
    void oculus15MapsThroughThePrestonBlairTable() throws IOException, InterruptedException {
        CliProcess r =
                timeline("--format", "rhubarb", "--wav", "five.wav", "--visemes", "oculus15");
        assertEquals(0, r.exitCode, r.stderr);
        assertArrayEquals(json.stdout, r.stdout, "the same shapes as preston-blair");
        assertTrue(r.stderr.contains("oculus15 has no Rhubarb shapes"), r.stderr);
        assertFalse(r.out().contains("sil") || r.out().contains("kk"));
    }

    @Test
    void extendedShapesSubsetReplacesTheRest() throws IOException, InterruptedException {
        CliProcess r = timeline("--format", "rhubarb-tsv", "--extended-shapes", "", "-q");
        assertEquals(0, r.exitCode, r.stderr);
        assertTrue(r.out().matches("(?s)([0-9.]+\t[A-F]\n)+"), r.out());
        assertTrue(r.out().endsWith("\tA\n"), "without X the closed mouth is A");
        CliProcess g = timeline("--format", "rhubarb-tsv", "--extended-shapes", "G", "-q");
        assertTrue(
                g.out().contains("\tG\n")
                        && !g.out().contains("\tX\n")
                        && !g.out().contains("\tH\n"),
                g.out());
    }

    @Test
    void machineReadableStatusIsOneJsonObjectPerLine() throws IOException, InterruptedException {
        CliProcess r = timeline("--format", "rhubarb", "--machine-readable");
        assertEquals(0, r.exitCode, r.stderr);
        List<JsonNode> events = new ArrayList<>();
        for (String line : r.errLines()) {
            events.add(JSON.readTree(line));
        }
        assertEquals("start", events.get(0).get("type").asText());
        assertEquals("<text>", events.get(0).get("file").asText());
        assertEquals("success", events.get(events.size() - 1).get("type").asText());
        double progress = -1;
        int progressEvents = 0;
        for (JsonNode e : events) {
            assertTrue(e.get("log").has("level") && e.get("log").has("message"), e.toString());
            if (e.get("type").asText().equals("progress")) {
                assertTrue(e.get("value").asDouble() > progress, "progress grows: " + e);
                progress = e.get("value").asDouble();
                progressEvents++;
            }
        }
        assertTrue(progressEvents >= 3, r.stderr);
        assertEquals(1.0, progress);
        assertEquals(cues.get("mouthCues"), JSON.readTree(r.stdout).get("mouthCues"));

        CliProcess bad =
                timeline("--format", "rhubarb", "--machine-readable", "--extended-shapes", "Q");
        assertEquals(2, bad.exitCode);
        List<String> lines = bad.errLines();
        JsonNode last = JSON.readTree(lines.get(lines.size() - 1));
        assertEquals("failure", last.get("type").asText());
        assertTrue(last.get("reason").asText().contains("--extended-shapes"), last.toString());
        assertEquals("Fatal", last.get("log").get("level").asText());
    }

    @Test
    void theFormatFollowsTheOutputExtension() throws IOException, InterruptedException {
        CliProcess r = timeline("-o", "five.tsv", "-q");
        assertEquals(0, r.exitCode, r.stderr);
        assertTrue(Files.readString(dir.resolve("five.tsv")).startsWith("# mobiface viseme cues"));
        CliProcess glb = timeline("-o", "five.glb");
        assertEquals(2, glb.exitCode);
        assertTrue(glb.stderr.contains("mobiface export"), glb.stderr);
        assertFalse(Files.exists(dir.resolve("five.glb")));
    }
}
