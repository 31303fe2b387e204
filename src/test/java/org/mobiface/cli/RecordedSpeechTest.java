package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;
import org.mobiface.export.FfprobeReport;
import org.mobiface.export.WavFiles;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * Lip-sync of a recording through the real command line: a recording by FreeTTS's 8 kHz {@code
 * kevin} voice (phones exact, so ground truth) aligned by the default {@code kevin16} reference;
 * timeline, render and the markup's emotions on the recorded words; the channel choice of a stereo
 * 24-bit file.
 */
class RecordedSpeechTest {
    static final String TEXT = "Maybe Bob will bring bread. The map is by the pump.";

    @TempDir static Path dir;

    static Utterance truth;
    static Path wav;

    @BeforeAll
    static void record() throws Exception {
        try (FreeTTSSynthesizer kevin = new FreeTTSSynthesizer("kevin")) {
            kevin.allocate();
            truth = kevin.speak(Script.ofText("kevin", TEXT), null);
        }
        wav = dir.resolve("speech.wav");
        WavFiles.write(truth, wav);
        Files.writeString(dir.resolve("speech.txt"), TEXT + "\n");
    }

    static List<TimedLabel> bilabials(Utterance u) {
        List<TimedLabel> out = new ArrayList<>();
        for (TimedLabel p : u.phones()) {
            if (p.label().equals("b") || p.label().equals("m") || p.label().equals("p")) {
                out.add(p);
            }
        }
        return out;
    }

    @Test
    void timelineOfARecordingHasItsWordsAtTheirTrueTimes() throws Exception {
        CliProcess r =
                CliProcess.run(
                        dir,
                        "timeline",
                        "--audio",
                        "speech.wav",
                        "--transcript",
                        "speech.txt",
                        "-o",
                        "t.json");
        assertEquals(0, r.exitCode, r.stderr);
        assertTrue(r.stderr.contains("speech.wav: "), r.stderr);
        assertTrue(r.stderr.contains("at 8000 Hz, mono"), r.stderr);
        assertTrue(r.stderr.contains("speech.txt aligned to speech.wav"), r.stderr);
        JsonNode t = new ObjectMapper().readTree(dir.resolve("t.json").toFile());
        assertEquals(8000, t.path("sampleRate").asInt(), "the recording's own clock");
        assertEquals(truth.durationSeconds(), t.path("duration").asDouble(), 1e-6);
        JsonNode words = t.path("words");
        assertEquals(truth.words().size(), words.size());
        double[] err = new double[words.size()];
        for (int i = 0; i < err.length; i++) {
            TimedLabel w = truth.words().get(i);
            assertEquals(w.label(), words.get(i).path("word").asText());
            err[i] = Math.abs(words.get(i).path("start").asDouble() - w.startSeconds(8000));
        }
        Arrays.sort(err);
        assertTrue(err[err.length / 2] <= 0.05, "median word-start error " + err[err.length / 2]);
    }

    @Test
    void markupEmotionsLandOnTheRecordedWords() throws Exception {
        Files.writeString(
                dir.resolve("joy.xml"),
                "<speech>Maybe Bob will bring bread. <joy>The map is by the pump.</joy></speech>");
        CliProcess r =
                CliProcess.run(
                        dir, "timeline", "--audio", "speech.wav", "joy.xml", "-q", "-o", "j.json");
        assertEquals(0, r.exitCode, r.stderr);
        JsonNode t = new ObjectMapper().readTree(dir.resolve("j.json").toFile());
        JsonNode joy = null;
        for (JsonNode e : t.path("expressions")) {
            if (e.path("emotion").asText().equals("joy")) {
                joy = e;
            }
        }
        assertTrue(joy != null, "a joy span: " + t.path("expressions"));
        // "The" is word 5 (0-based): the span starts where it is truly spoken.
        TimedLabel the = truth.words().get(5);
        TimedLabel pump = truth.words().get(truth.words().size() - 1);
        assertEquals("the", the.label());
        assertEquals(the.startSeconds(8000), joy.path("start").asDouble(), 0.05);
        assertEquals(pump.endSeconds(8000), joy.path("end").asDouble(), 0.05);
    }

    /**
     * The MP4's audio is the recording (decoded back, it correlates with it at lag 0), and the
     * frames sampled at the true middle of every b, m and p show closed lips on the blended head.
     */
    @Test
    void renderOfARecordingCarriesItsAudioAndClosesTheLipsOnBmp() throws Exception {
        CliProcess r =
                CliProcess.run(
                        dir,
                        "render",
                        "--audio",
                        "speech.wav",
                        "--transcript",
                        "speech.txt",
                        "-o",
                        "speech.mp4",
                        "-q");
        assertEquals(0, r.exitCode, r.stderr);
        Path mp4 = dir.resolve("speech.mp4");
        List<FfprobeReport.Stream> audio = FfprobeReport.of(mp4).ofType("audio");
        assertEquals(1, audio.size());
        assertEquals(truth.durationSeconds(), audio.get(0).duration, 0.1);
        short[] decoded = decode(mp4);
        short[] original = truth.samples();
        double best = -1;
        int bestLag = 0;
        for (int lag = -400; lag <= 400; lag += 1) {
            double c = correlation(original, decoded, lag);
            if (c > best) {
                best = c;
                bestLag = lag;
            }
        }
        assertTrue(best > 0.9, "correlation of the MP4's audio with the recording: " + best);
        assertTrue(Math.abs(bestLag) <= 160, "AAC delay " + bestLag + " samples at 8 kHz");

        // The frames the video was rendered from: same recording, transcript and defaults.
        CliProcess t =
                CliProcess.run(
                        dir,
                        "timeline",
                        "--audio",
                        "speech.wav",
                        "speech.txt",
                        "-q",
                        "-o",
                        "r.json");
        assertEquals(0, t.exitCode, t.stderr);
        JsonNode frames =
                new ObjectMapper().readTree(dir.resolve("r.json").toFile()).path("frames");
        double maxOpen = 0;
        for (JsonNode f : frames) {
            maxOpen = Math.max(maxOpen, f.path("mouth").path("open").asDouble());
        }
        List<TimedLabel> bmp = bilabials(truth);
        assertTrue(bmp.size() >= 6, "b/m/p in the text: " + bmp);
        StringBuilder seen = new StringBuilder();
        int closed = 0;
        for (TimedLabel p : bmp) {
            double mid = 0.5 * (p.startSeconds(8000) + p.endSeconds(8000));
            int k = (int) Math.round(mid * 30);
            double open = frames.get(k).path("mouth").path("open").asDouble();
            seen.append(p.label()).append('@').append(k).append(": ").append(open).append("; ");
            if (open < 0.15 * maxOpen) {
                closed++;
            }
        }
        assertEquals(
                bmp.size(),
                closed,
                "lips closed at the true b/m/p (max open " + maxOpen + "): " + seen);
    }

    @Test
    void aStereoFileIsMixedDownOrOneChannelChosenAndTheChoiceIsSaid() throws Exception {
        // Left: the speech; right: silence. 24-bit, 8 kHz.
        short[] s = truth.samples();
        ByteBuffer data = ByteBuffer.allocate(s.length * 6).order(ByteOrder.LITTLE_ENDIAN);
        for (short v : s) {
            int left = v << 8;
            data.put((byte) left).put((byte) (left >> 8)).put((byte) (left >> 16));
            data.put((byte) 0).put((byte) 0).put((byte) 0);
        }
        Files.write(dir.resolve("stereo.wav"), wav(1, 2, 8000, 24, data.array()));
        CliProcess mixed =
                CliProcess.run(
                        dir, "timeline", "--audio", "stereo.wav", "speech.txt", "-o", "m.json");
        assertEquals(0, mixed.exitCode, mixed.stderr);
        assertTrue(mixed.stderr.contains("2 channels mixed down to mono"), mixed.stderr);
        CliProcess left =
                CliProcess.run(
                        dir,
                        "timeline",
                        "--audio",
                        "stereo.wav",
                        "speech.txt",
                        "--channel",
                        "1",
                        "-o",
                        "l.json");
        assertEquals(0, left.exitCode, left.stderr);
        assertTrue(left.stderr.contains("channel 1 of 2"), left.stderr);
        CliProcess right =
                CliProcess.run(
                        dir,
                        "timeline",
                        "--audio",
                        "stereo.wav",
                        "speech.txt",
                        "--channel",
                        "2",
                        "-o",
                        "r2.json");
        assertEquals(
                2, right.exitCode, "the silent channel matches no transcript: " + right.stderr);
        assertTrue(right.stderr.contains("does not match"), right.stderr);
        assertTrue(!Files.exists(dir.resolve("r2.json")));
    }

    /** A WAV file: RIFF header, fmt chunk, data chunk. */
    static byte[] wav(int tag, int channels, int rate, int bits, byte[] data) {
        ByteBuffer b = ByteBuffer.allocate(44 + data.length).order(ByteOrder.LITTLE_ENDIAN);
        b.put("RIFF".getBytes()).putInt(36 + data.length).put("WAVE".getBytes());
        b.put("fmt ".getBytes()).putInt(16).putShort((short) tag).putShort((short) channels);
        b.putInt(rate).putInt(rate * channels * bits / 8).putShort((short) (channels * bits / 8));
        b.putShort((short) bits);
        b.put("data".getBytes()).putInt(data.length).put(data);
        return b.array();
    }

    private static short[] decode(Path mp4) throws Exception {
        Process p =
                new ProcessBuilder(
                                "ffmpeg",
                                "-nostdin",
                                "-v",
                                "error",
                                "-i",
                                mp4.toString(),
                                "-f",
                                "s16le",
                                "-ac",
                                "1",
                                "-ar",
                                "8000",
                                "-")
                        .redirectError(ProcessBuilder.Redirect.DISCARD)
                        .start();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        p.getInputStream().transferTo(out);
        assertEquals(0, p.waitFor());
        ByteBuffer b = ByteBuffer.wrap(out.toByteArray()).order(ByteOrder.LITTLE_ENDIAN);
        short[] s = new short[out.size() / 2];
        b.asShortBuffer().get(s);
        return s;
    }

    private static double correlation(short[] a, short[] b, int lag) {
        double ab = 0;
        double aa = 0;
        double bb = 0;
        for (int i = 0; i < a.length; i++) {
            int j = i + lag;
            if (j < 0 || j >= b.length) {
                continue;
            }
            ab += (double) a[i] * b[j];
            aa += (double) a[i] * a[i];
            bb += (double) b[j] * b[j];
        }
        return aa == 0 || bb == 0 ? 0 : ab / Math.sqrt(aa * bb);
    }
}
