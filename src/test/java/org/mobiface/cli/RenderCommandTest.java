package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import javax.sound.sampled.AudioFileFormat;
import javax.sound.sampled.AudioSystem;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.Isolated;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.FaceCamera;
import org.mobiface.core.render.Framing;
import org.mobiface.export.FfprobeReport;

/**
 * {@code mobiface render} end to end, as a user runs it: a child JVM on the paper's sample under
 * the test's Xvfb display (the suite runs under xvfb-run -a), real FreeTTS, real GLES1, real
 * ffmpeg. Checked: the MP4's streams, its frame count against the WAV's duration, audio against
 * video length, closed lips on a b/m/p frame (in the timeline and in the pixels), the fallback
 * without ffmpeg, and bad options.
 */
@Isolated
class RenderCommandTest {
    private static final int FPS = 30;
    private static final Path SAMPLE = Path.of("examples", "paper.xml").toAbsolutePath();

    @TempDir static Path dir;

    private static Path mp4;
    private static Path wav;
    private static Path frames;
    private static JsonNode timeline;

    @BeforeAll
    static void renderThePaperSample() throws Exception {
        CliProcess r =
                CliProcess.run(
                        dir,
                        "render",
                        SAMPLE.toString(),
                        "-o",
                        "paper.mp4",
                        "--frames",
                        "frames",
                        "--wav",
                        "paper.wav",
                        // the master: the N95 levels have too few teeth triangles
                        // for the interior pixel counts below
                        "--lod",
                        "18612",
                        "--gl-info");
        assertEquals(0, r.exitCode, r.stderr);
        assertTrue(r.stderr.contains("GLES1 (native ES)"), "renders on native GLES1: " + r.stderr);
        // Every GL resource closed at exit: nothing on stderr but the program's own lines (JOGL
        // reports EGL displays left open at its shutdown).
        for (String line : r.errLines()) {
            assertTrue(line.startsWith("mobiface: "), "not the program's own line: " + line);
        }
        mp4 = dir.resolve("paper.mp4");
        wav = dir.resolve("paper.wav");
        frames = dir.resolve("frames");
        // The same script and defaults through `timeline`: what the frames were sampled from.
        CliProcess t = CliProcess.run(dir, "timeline", SAMPLE.toString(), "-q", "-o", "t.json");
        assertEquals(0, t.exitCode, t.stderr);
        timeline = new ObjectMapper().readTree(dir.resolve("t.json").toFile());
    }

    private static double wavSeconds(Path file) throws Exception {
        AudioFileFormat f = AudioSystem.getAudioFileFormat(file.toFile());
        return f.getFrameLength() / (double) f.getFormat().getFrameRate();
    }

    private static long pngCount(Path folder) throws IOException {
        try (Stream<Path> s = Files.list(folder)) {
            return s.filter(p -> p.getFileName().toString().matches("frame-\\d{5}\\.png")).count();
        }
    }

    private static BufferedImage frame(int k) throws IOException {
        return ImageIO.read(
                frames.resolve(String.format(Locale.ROOT, "frame-%05d.png", k)).toFile());
    }

    @Test
    void theMp4HasOneH264AndOneAacStreamOfTheSpeechsLength() throws Exception {
        FfprobeReport probe = FfprobeReport.of(mp4);
        List<FfprobeReport.Stream> video = probe.ofType("video");
        List<FfprobeReport.Stream> audio = probe.ofType("audio");
        assertEquals(2, probe.streams.size());
        assertEquals(1, video.size());
        assertEquals(1, audio.size());
        assertEquals("h264", video.get(0).codecName);
        assertEquals("aac", audio.get(0).codecName);

        double seconds = wavSeconds(wav);
        assertEquals(timeline.path("duration").asDouble(), seconds, 1e-3, "WAV vs timeline");
        long expected = Math.round(seconds * FPS);
        assertEquals(expected, video.get(0).frames, "frames = round(duration x fps)");
        assertEquals(expected, pngCount(frames), "PNG frames kept");
        assertEquals(expected, timeline.path("frames").size(), "timeline frames");
        assertEquals(
                audio.get(0).duration,
                video.get(0).duration,
                1.0 / FPS,
                "video and audio lengths within one frame");
    }

    /**
     * A frame in the middle of each b, m or p shows closed lips: the timeline drives viseme3 (Table
     * 1's b/m/p) there and measures the inner lips shut on the blended head ({@code mouth.open}),
     * and in the PNG frame the mouth box (around feature points 2.2/2.3, projected through the
     * renderer's camera) shows no mouth interior, against the frame where the timeline opens the
     * jaw most (viseme1 a/h plus viseme2 aa/ai/ay).
     *
     * <p>The interior is what only an open mouth shows: teeth (bright, grey) and the cavity (luma
     * under 35). Dark pixels alone do not tell on this head: the seam between closed lips and the
     * shadow under the lower lip are dark too (about 45 pixels of the box in every frame,
     * measured); the teeth tell (3 pixels at m and b, 45-70 in open frames).
     */
    @Test
    void aBmpFrameShowsClosedLips() throws Exception {
        JsonNode tf = timeline.path("frames");
        int open = 0;
        double openWeight = -1;
        for (int k = 0; k < tf.size(); k++) {
            JsonNode w = tf.get(k).path("weights");
            double jaw = w.path("viseme1").asDouble() + w.path("viseme2").asDouble();
            if (jaw > openWeight) {
                openWeight = jaw;
                open = k;
            }
        }
        double openLips = tf.get(open).path("mouth").path("open").asDouble();
        assertTrue(openLips > 0.2, "the open-jaw frame's mouth.open: " + openLips);
        int[] box = mouthBox();
        int[] openInterior = interior(frame(open), box);
        assertTrue(openWeight > 0.5, "an open-jaw frame in the sample: " + openWeight);
        assertTrue(
                openInterior[0] > 20,
                "open frame " + open + " shows " + openInterior[0] + " teeth pixels");

        int checked = 0;
        StringBuilder seen = new StringBuilder();
        for (JsonNode ph : timeline.path("phonemes")) {
            String phone = ph.path("phone").asText();
            if (!phone.equals("b") && !phone.equals("m") && !phone.equals("p")) {
                continue;
            }
            double mid = 0.5 * (ph.path("start").asDouble() + ph.path("end").asDouble());
            int k = (int) Math.round(mid * FPS);
            double viseme3 = tf.get(k).path("weights").path("viseme3").asDouble();
            double lipsApart = tf.get(k).path("mouth").path("open").asDouble(-1);
            int[] in = interior(frame(k), box);
            seen.append(
                    String.format(
                            Locale.ROOT,
                            "%s@frame %d: viseme3 %.2f, mouth.open %.3f, teeth %d, interior %d; ",
                            phone,
                            k,
                            viseme3,
                            lipsApart,
                            in[0],
                            in[0] + in[1]));
            String why =
                    seen
                            + "open frame "
                            + open
                            + ": mouth.open "
                            + openLips
                            + ", teeth "
                            + openInterior[0]
                            + ", interior "
                            + (openInterior[0] + openInterior[1]);
            assertTrue(viseme3 >= 0.8, "viseme3 at " + phone + ": " + why);
            assertTrue(
                    lipsApart >= 0 && lipsApart < 0.1 * openLips,
                    "timeline lips apart at " + phone + ": " + why);
            assertTrue(in[0] * 5 < openInterior[0], "teeth show at " + phone + ": " + why);
            assertTrue(
                    (in[0] + in[1]) * 2 < openInterior[0] + openInterior[1],
                    "mouth interior shows at " + phone + ": " + why);
            checked++;
        }
        // "Your message has been sent": the m of message, the b of been.
        assertTrue(checked >= 2, "b/m/p phones in the sample: " + checked + " " + seen);
    }

    /**
     * Under surprise, whose jaw drop used to hold the lips 7 mm apart at every b/m/p, a sentence
     * dense in lip contacts through {@code render}: no frame inside a b, m or p phone shows more
     * mouth interior (teeth, cavity) in the mouth box than the closed mouth of the first frame, and
     * the open vowels still show it.
     */
    @Test
    void underSurpriseEveryBmpFrameShowsClosedLipsAndOpenVowelsShowTheInterior(@TempDir Path work)
            throws Exception {
        String text = "<speech><surprise>Bob's big map of five vivid fjords.</surprise></speech>";
        CliProcess r =
                CliProcess.run(
                        work,
                        "render",
                        "--text",
                        text,
                        "-o",
                        "s.mp4",
                        "--frames",
                        "f",
                        "--lod",
                        "18612",
                        "-q");
        assertEquals(0, r.exitCode, r.stderr);
        CliProcess t = CliProcess.run(work, "timeline", "--text", text, "-q", "-o", "s.json");
        assertEquals(0, t.exitCode, t.stderr);
        JsonNode tl = new ObjectMapper().readTree(work.resolve("s.json").toFile());
        int[] box = mouthBox();
        int[] rest = interior(ImageIO.read(work.resolve("f/frame-00000.png").toFile()), box);
        int closures = 0;
        int vowels = 0;
        StringBuilder seen = new StringBuilder("rest " + rest[0] + "+" + rest[1] + "; ");
        for (JsonNode ph : tl.path("phonemes")) {
            String phone = ph.path("phone").asText();
            boolean closure = phone.equals("b") || phone.equals("m") || phone.equals("p");
            boolean vowel = phone.equals("aa") || phone.equals("ay") || phone.equals("ae");
            if (!closure && !vowel) {
                continue;
            }
            double start = ph.path("start").asDouble();
            double end = ph.path("end").asDouble();
            for (int k = (int) Math.ceil(start * FPS); k < end * FPS; k++) {
                int[] in =
                        interior(
                                ImageIO.read(
                                        work.resolve(
                                                        String.format(
                                                                Locale.ROOT, "f/frame-%05d.png", k))
                                                .toFile()),
                                box);
                seen.append(phone).append('@').append(k).append(' ');
                seen.append(in[0]).append('+').append(in[1]).append("; ");
                if (closure) {
                    assertTrue(
                            in[0] <= rest[0] + 2 && in[1] <= rest[1] + 8,
                            "mouth interior at " + phone + " frame " + k + ": " + seen);
                    closures++;
                } else if (Math.abs(k / (double) FPS - 0.5 * (start + end)) < (end - start) / 6) {
                    // the middle third of the vowel: the jaw is down (its edges ease into the
                    // neighbouring closures)
                    assertTrue(
                            in[0] + in[1] > rest[0] + rest[1] + 30,
                            "no interior at " + phone + " frame " + k + ": " + seen);
                    vowels++;
                }
            }
        }
        assertTrue(closures >= 6 && vowels >= 2, closures + " closure frames: " + seen);
    }

    /**
     * {x0, y0, x1, y1}: the mouth of the default head in a 240x320 frontal frame, from the neutral
     * positions of the inner lip midpoints (2.2, 2.3) and the lip corners (8.3, 8.4).
     */
    private static int[] mouthBox() {
        MorphMesh head = DefaultHead.generate();
        return mouthBox(head, FaceCamera.of(head, Framing.FACE, 0));
    }

    /** The mouth box of the default head seen through any camera (avatars made from it). */
    static int[] mouthBox(MorphMesh head, FaceCamera camera) {
        double[] up = project(head, camera, "2.2");
        double[] low = project(head, camera, "2.3");
        double[] left = project(head, camera, "8.3");
        double[] right = project(head, camera, "8.4");
        double cx = 0.5 * (up[0] + low[0]);
        double cy = 0.5 * (up[1] + low[1]);
        double halfWidth = 0.4 * Math.abs(right[0] - left[0]);
        double halfHeight = 0.5 * halfWidth;
        return new int[] {
            (int) Math.floor(cx - halfWidth),
            (int) Math.floor(cy - halfHeight),
            (int) Math.ceil(cx + halfWidth),
            (int) Math.ceil(cy + halfHeight)
        };
    }

    private static double[] project(MorphMesh head, FaceCamera camera, String point) {
        int v = head.featurePoints().get(point).vertex();
        float[] p = head.base().positionsView();
        double[] px = new double[2];
        camera.project(p[3 * v], p[3 * v + 1], p[3 * v + 2], 240, 320, px);
        return px;
    }

    /** {teeth, cavity} pixels of the box: bright and grey (luma over 150), or luma under 35. */
    static int[] interior(BufferedImage img, int[] box) {
        int teeth = 0;
        int cavity = 0;
        for (int y = box[1]; y < box[3]; y++) {
            for (int x = box[0]; x < box[2]; x++) {
                int p = img.getRGB(x, y);
                int r = p >> 16 & 255;
                int g = p >> 8 & 255;
                int b = p & 255;
                double luma = 0.299 * r + 0.587 * g + 0.114 * b;
                int chroma = Math.max(r, Math.max(g, b)) - Math.min(r, Math.min(g, b));
                if (luma > 150 && chroma < 60) {
                    teeth++;
                } else if (luma < 35) {
                    cavity++;
                }
            }
        }
        return new int[] {teeth, cavity};
    }

    /** Without ffmpeg: PNG frames and the WAV, one message saying how to get the MP4, exit 0. */
    @ParameterizedTest
    @ValueSource(strings = {"MOBIFACE_FFMPEG", "PATH"})
    void withoutFfmpegItLeavesFramesAndTheWav(String how, @TempDir Path work) throws Exception {
        Map<String, String> env = new HashMap<>();
        if (how.equals("PATH")) {
            env.put("PATH", work.resolve("no-tools").toString());
            env.put("MOBIFACE_FFMPEG", null);
        } else {
            env.put("MOBIFACE_FFMPEG", "/nonexistent/ffmpeg");
        }
        CliProcess r =
                CliProcess.run(work, null, env, "render", "--text", "Hello there.", "-o", "hi.mp4");
        assertEquals(0, r.exitCode, r.stderr);
        assertFalse(Files.exists(work.resolve("hi.mp4")), "no MP4 without ffmpeg");
        Path wavOut = work.resolve("hi.wav");
        assertTrue(Files.isRegularFile(wavOut), r.stderr);
        long expected = Math.round(wavSeconds(wavOut) * FPS);
        assertEquals(expected, pngCount(work.resolve("hi-frames")), r.stderr);
        String last = r.errLines().get(r.errLines().size() - 1);
        assertTrue(
                last.contains("ffmpeg not found") && last.contains("install ffmpeg"),
                "says how to get the MP4: " + r.stderr);
    }

    /** Without a display: one line that says how to get one, no stack trace, no output left. */
    @Test
    void withoutADisplayItSaysSoInOneLine(@TempDir Path work) throws Exception {
        Map<String, String> env = new HashMap<>();
        env.put("DISPLAY", null);
        env.put("WAYLAND_DISPLAY", null);
        CliProcess r =
                CliProcess.run(work, null, env, "render", "--text", "Hi.", "-q", "-o", "hi.mp4");
        assertEquals(1, r.exitCode, r.stderr);
        assertEquals(1, r.errLines().size(), r.stderr);
        assertTrue(r.errLines().get(0).contains("xvfb-run -a"), r.stderr);
        assertFalse(r.stderr.contains("internal error"), r.stderr);
        try (Stream<Path> left = Files.list(work)) {
            assertEquals(0, left.count(), "files left behind");
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"-o=out.avi", "--size=241x320", "--gl=es3"})
    void badOptionsExit2WithOneLine(String option, @TempDir Path work) throws Exception {
        String[] kv = option.split("=", 2);
        String[] args =
                kv[0].equals("-o")
                        ? new String[] {"render", "--text", "Hi.", "-o", kv[1]}
                        : new String[] {"render", "--text", "Hi.", "-o", "out.mp4", kv[0], kv[1]};
        CliProcess r = CliProcess.run(work, args);
        assertEquals(2, r.exitCode, r.stderr);
        assertEquals(1, r.errLines().size(), r.stderr);
        assertTrue(r.errLines().get(0).contains(kv[0]), "names the option: " + r.stderr);
        assertFalse(Files.exists(work.resolve("out.mp4")));
    }
}
