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
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Languages through the real command line: espeak-ng for --lang and xml:lang, FreeTTS for English,
 * one clock for both, and the refusals of text that cannot be spoken.
 */
class LanguagesCommandTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir Path dir;

    private JsonNode timeline(String... args) throws IOException, InterruptedException {
        List<String> all = new ArrayList<>(List.of("timeline", "--fps", "120", "-q"));
        all.addAll(Arrays.asList(args));
        CliProcess p = CliProcess.run(dir, all.toArray(new String[0]));
        assertEquals(0, p.exitCode, p.stderr);
        return JSON.readTree(p.stdout);
    }

    private static List<String> words(JsonNode t) {
        List<String> out = new ArrayList<>();
        t.get("words").forEach(w -> out.add(w.get("word").asText()));
        return out;
    }

    /**
     * Every frame in the middle half of a p, b or m has closed lips on the default head
     * (mouth.open, FAPU-normalised; 0 is closed), and the mouth opens elsewhere.
     */
    private static int assertBilabialsClose(JsonNode t) {
        int checked = 0;
        double widest = 0;
        for (JsonNode f : t.get("frames")) {
            double time = f.get("time").asDouble();
            double open = f.get("mouth").get("open").asDouble();
            widest = Math.max(widest, open);
            for (JsonNode p : t.get("phonemes")) {
                String phone = p.get("phone").asText();
                if (!phone.equals("p") && !phone.equals("b") && !phone.equals("m")) {
                    continue;
                }
                double s = p.get("start").asDouble();
                double e = p.get("end").asDouble();
                double quarter = (e - s) / 4;
                if (time >= s + quarter && time <= e - quarter) {
                    checked++;
                    assertEquals(0.0, open, 0.01, "lips closed in " + p + " at " + time);
                }
            }
        }
        assertTrue(widest > 0.2, "the mouth opens while speaking: " + widest);
        return checked;
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(
            delimiter = '|',
            value = {
                "de|Papa bleibt immer hier, aber Mama kommt morgen.|Papa bleibt immer hier aber"
                        + " Mama kommt morgen",
                "fr|Bonjour Pierre, le beau bateau part demain.|Bonjour Pierre le beau bateau part"
                        + " demain",
                "es|Hola Pablo, mi madre come pan bueno.|Hola Pablo mi madre come pan bueno",
                "cmn|你好，妈妈。爸爸买面包。|你 好 妈 妈 爸 爸 买 面 包"
            })
    void aSentenceInEachLanguage(String lang, String sentence, String expectedWords)
            throws IOException, InterruptedException {
        JsonNode t = timeline("--lang", lang, "--text", sentence);
        assertEquals("espeak-ng", t.get("engine").asText());
        assertEquals(22050, t.get("sampleRate").asInt());
        double duration = t.get("duration").asDouble();
        assertTrue(duration > 1.0, "duration " + duration);
        assertEquals(Arrays.asList(expectedWords.split(" ")), words(t));
        JsonNode phones = t.get("phonemes");
        assertEquals(duration, phones.get(phones.size() - 1).get("end").asDouble(), 1e-6);
        assertTrue(assertBilabialsClose(t) >= 3, "frames inside p, b, m were checked");
    }

    @Test
    void englishThenGermanOnOneClock() throws IOException, InterruptedException {
        Files.writeString(
                dir.resolve("mixed.xml"),
                "<speech>Good morning, my friend.\n"
                        + "  <lang xml:lang=\"de\">Guten Morgen, mein Freund!</lang>\n"
                        + "  <joy>Thank you.</joy></speech>");
        JsonNode t = timeline("mixed.xml");
        assertEquals("freetts+espeak-ng", t.get("engine").asText());
        assertEquals("kevin16+de", t.get("voice").asText());
        assertEquals(22050, t.get("sampleRate").asInt(), "the higher of 16 kHz and 22,050 Hz");
        JsonNode voices = t.get("voices");
        assertEquals(3, voices.size(), voices.toString());
        assertEquals("kevin16", voices.get(0).get("voice").asText());
        assertEquals("de", voices.get(1).get("voice").asText());
        assertEquals("kevin16", voices.get(2).get("voice").asText());
        assertEquals(0.0, voices.get(0).get("start").asDouble());
        for (int i = 1; i < 3; i++) {
            assertEquals(
                    voices.get(i - 1).get("end").asDouble(),
                    voices.get(i).get("start").asDouble(),
                    "each voice starts on the sample where the one before ends");
        }
        assertEquals(t.get("duration").asDouble(), voices.get(2).get("end").asDouble(), 1e-6);
        assertEquals(
                List.of(
                        "good", "morning", "my", "friend", "Guten", "Morgen", "mein", "Freund",
                        "thank", "you"),
                words(t));
        // Phones tile the clock across the switch.
        double at = 0;
        for (JsonNode p : t.get("phonemes")) {
            assertEquals(at, p.get("start").asDouble(), 1e-6, p.toString());
            at = p.get("end").asDouble();
        }
        assertEquals(t.get("duration").asDouble(), at, 1e-6);
        JsonNode joy = t.get("expressions").get(2);
        assertEquals("joy", joy.get("emotion").asText());
        assertTrue(joy.get("start").asDouble() >= voices.get(2).get("start").asDouble());
        assertTrue(assertBilabialsClose(t) >= 3);
    }

    @Test
    void langEnKeepsFreettsAndEspeakVoicesAreAskedByName()
            throws IOException, InterruptedException {
        JsonNode en = timeline("--lang", "en", "--text", "Hello there.");
        assertEquals("freetts", en.get("engine").asText());
        assertEquals("kevin16", en.get("voice").asText());
        assertEquals(16000, en.get("sampleRate").asInt());
        JsonNode de = timeline("--voice", "espeak:de", "--text", "Guten Tag.");
        assertEquals("espeak-ng", de.get("engine").asText());
        assertEquals("de", de.get("voices").get(0).get("language").asText());
        assertEquals(List.of("Guten", "Tag"), words(de));
    }

    @Test
    void aCommandRunTwiceIsByteIdentical() throws IOException, InterruptedException {
        String[] args = {"timeline", "--lang", "fr", "--text", "Le petit bateau part demain."};
        CliProcess a = CliProcess.run(dir, args);
        CliProcess b = CliProcess.run(dir, args);
        assertEquals(0, a.exitCode, a.stderr);
        assertArrayEquals(a.stdout, b.stdout);
    }

    /** A refusal: exit 2, one line, and neither the output nor the WAV (nor an MP4) exists. */
    private String refused(Map<String, String> env, String... args)
            throws IOException, InterruptedException {
        CliProcess p = CliProcess.run(dir, null, env, args);
        assertEquals(2, p.exitCode, p.stderr);
        assertEquals(1, p.errLines().size(), p.stderr);
        assertEquals(0, p.stdout.length);
        try (var files = Files.list(dir)) {
            List<Path> left =
                    files.filter(f -> !f.getFileName().toString().endsWith(".xml")).toList();
            assertEquals(List.of(), left, "nothing written");
        }
        return p.errLines().get(0);
    }

    @Test
    void freettsRefusesLettersItCannotPronounceWithWhereAndWhichLang()
            throws IOException, InterruptedException {
        String line =
                refused(
                        Map.of(),
                        "timeline",
                        "--text",
                        "Grüß Gott, ça va?",
                        "-o",
                        "t.json",
                        "--wav",
                        "t.wav");
        assertTrue(line.contains("<text>:1:3:") && line.contains("'ü' (U+00FC)"), line);
        assertTrue(line.contains("--lang de"), line);
        Files.writeString(
                dir.resolve("zh.xml"),
                "<speech>\n  Hello <joy>and  你好</joy></speech>",
                StandardCharsets.UTF_8);
        line = refused(Map.of(), "timeline", "zh.xml", "-o", "t.json");
        assertTrue(line.contains("zh.xml:2:19:") && line.contains("--lang cmn"), line);
        line = refused(Map.of(), "timeline", "--text", "Привет", "--wav", "t.wav");
        assertTrue(line.contains("1:1") && line.contains("--lang ru"), line);
    }

    @Test
    void noSpeechAtAllIsRefusedEvenForAVideo() throws IOException, InterruptedException {
        String line =
                refused(
                        Map.of(),
                        "timeline",
                        "--text",
                        "... !!! ---",
                        "-o",
                        "t.json",
                        "--wav",
                        "t.wav");
        assertTrue(line.contains("nothing to say"), line);
        line = refused(Map.of(), "render", "--text", "你好", "-o", "zh.mp4");
        assertTrue(line.contains("--lang cmn"), line);
        line =
                refused(
                        Map.of(),
                        "render",
                        "--text",
                        "<speak><break time=\"1s\"/></speak>",
                        "-o",
                        "quiet.mp4");
        assertTrue(line.contains("nothing to say"), line);
    }

    @Test
    void anAbsurdlyLongWordIsRefusedWhereItStarts() throws IOException, InterruptedException {
        String line =
                refused(Map.of(), "timeline", "--text", "Hi " + "a".repeat(3000), "-o", "t.json");
        assertTrue(line.contains("<text>:1:4:") && line.contains("more than 100 letters"), line);
    }

    @Test
    void theEngineMissingIsOneLineNamingThePackage() throws IOException, InterruptedException {
        String line =
                refused(
                        Map.of(
                                "MOBIFACE_ESPEAK_LIBRARY",
                                dir.resolve("none/libespeak-ng.so.1").toString()),
                        "timeline",
                        "--lang",
                        "de",
                        "--text",
                        "Guten Tag",
                        "-o",
                        "t.json");
        assertTrue(line.contains("libespeak-ng1"), line);
        // English never needs it.
        CliProcess p =
                CliProcess.run(
                        dir,
                        null,
                        Map.of("MOBIFACE_ESPEAK_LIBRARY", "/nonexistent/libespeak-ng.so.1"),
                        "timeline",
                        "-q",
                        "--text",
                        "Hello there.");
        assertEquals(0, p.exitCode, p.stderr);
    }

    @Test
    void unknownLanguagesAndContradictionsAreOneLine() throws IOException, InterruptedException {
        String line = refused(Map.of(), "timeline", "--lang", "xx-nope", "--text", "a");
        assertTrue(line.contains("xx-nope") && line.contains("espeak-ng --voices"), line);
        line = refused(Map.of(), "timeline", "--lang", "de", "--voice", "kevin16", "--text", "a");
        assertTrue(line.contains("English only"), line);
    }
}
