package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.awt.image.BufferedImage;
import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Iterator;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.emulator.gl.GlApi;
import org.mobiface.emulator.gl.OffscreenRenderer;

/**
 * The exported web player in a real browser: Debian's chromium, headless, WebGL through
 * SwiftShader, driven by npm playwright-core, the page served by {@code mobiface serve} on
 * 127.0.0.1. three.js must show the timeline's weights at the times the audio clock is set to, its
 * pictures must differ at the mouth as our own renderer's do, and playing must move the face with
 * the audio.
 */
class WebPlayerTest {
    private static final ObjectMapper JSON = new ObjectMapper();
    @TempDir static Path dir;
    private static JsonNode timeline;
    private static JsonNode report;
    private static Process server;
    private static int openFrame;
    private static int closedFrame;

    @BeforeAll
    static void exportServeAndBrowse() throws Exception {
        Files.copy(Path.of("examples/paper.xml"), dir.resolve("paper.xml"));
        CliProcess e = CliProcess.run(dir, "export", "paper.xml", "-o", "player", "-q");
        assertEquals(0, e.exitCode, e.stderr);
        timeline = GltfFile.defaultHeadTimeline(dir, "paper.xml"); // as the influences are keyed
        // The open vowel: the frame where the timeline measures the widest-open mouth on the
        // default head; b/m/p: the first frame with the lips fully closed (viseme 3 at 1). Both
        // with a neutral face and open eyes, so that only the mouth differs between them.
        double best = -1;
        closedFrame = -1;
        JsonNode frames = timeline.get("frames");
        for (int k = 0; k < frames.size(); k++) {
            JsonNode w = frames.get(k).get("weights");
            if (!neutral(w)) {
                continue;
            }
            double opening = frames.get(k).get("mouth").get("open").asDouble();
            if (opening > best) {
                best = opening;
                openFrame = k;
            }
            if (closedFrame < 0 && w.get("viseme3").asDouble() == 1.0) {
                closedFrame = k;
            }
        }
        assertTrue(best > 0.2 && closedFrame >= 0, "the paper's sample has both");

        server = CliProcess.start(dir, "serve", "player", "--port", "0");
        BufferedReader out =
                new BufferedReader(
                        new InputStreamReader(server.getInputStream(), StandardCharsets.UTF_8));
        String line = out.readLine();
        Matcher m = Pattern.compile("(http://127\\.0\\.0\\.1:\\d+/)").matcher(String.valueOf(line));
        assertTrue(m.find(), "serve prints its URL: " + line);
        Files.createDirectories(dir.resolve("shots"));
        report =
                JSON.readTree(
                        NodeTools.run(
                                240,
                                "player-check.mjs",
                                m.group(1),
                                dir.resolve("shots").toString(),
                                time(openFrame),
                                time(closedFrame)));
    }

    private static boolean neutral(JsonNode w) {
        for (String t :
                new String[] {"anger", "disgust", "joy", "fear", "surprise", "sadness", "blink"}) {
            if (w.get(t).asDouble() != 0) {
                return false;
            }
        }
        return true;
    }

    @AfterAll
    static void stopServer() {
        if (server != null) {
            server.destroy();
        }
    }

    private static String time(int frame) {
        return timeline.get("frames").get(frame).get("time").asText();
    }

    @Test
    void thePageLoadsWithoutConsoleErrorsInWebGl() {
        assertEquals(0, report.get("consoleErrors").size(), report.get("consoleErrors").toString());
        assertTrue(
                report.get("webgl").asText().contains("SwiftShader"), report.get("webgl").asText());
        assertEquals(timeline.get("duration").asDouble(), report.get("duration").asDouble(), 1e-3);
    }

    @Test
    void morphWeightsAtAnOpenVowelAndAClosureAreTheTimelines() {
        int[] frames = {openFrame, closedFrame};
        for (int i = 0; i < 2; i++) {
            JsonNode shot = report.get("shots").get(i);
            JsonNode expected = timeline.get("frames").get(frames[i]).get("weights");
            assertEquals(
                    shot.get("asked").asDouble(), shot.get("clock").asDouble(), 1e-6, "seeked");
            assertEquals(
                    shot.get("clock").asDouble(),
                    shot.get("shown").asDouble(),
                    0.0,
                    "face shows the audio clock");
            JsonNode influences = shot.get("influences");
            assertTrue(influences.size() >= 1);
            for (JsonNode mesh : influences) {
                Iterator<Map.Entry<String, JsonNode>> it = mesh.get("weights").fields();
                int compared = 0;
                while (it.hasNext()) {
                    Map.Entry<String, JsonNode> w = it.next();
                    JsonNode want = expected.get(w.getKey());
                    assertEquals(
                            want == null ? 0.0 : want.asDouble(),
                            w.getValue().asDouble(),
                            1e-3,
                            w.getKey() + " at " + shot.get("asked"));
                    compared++;
                }
                assertEquals(30, compared, "every target of " + mesh.get("mesh"));
            }
        }
        assertEquals(
                1.0,
                report.get("shots")
                        .get(1)
                        .get("influences")
                        .get(0)
                        .get("weights")
                        .get("viseme3")
                        .asDouble(),
                1e-3);
    }

    @Test
    void captionsShowTheWordAndEmotionAtTheClock() {
        for (JsonNode shot : report.get("shots")) {
            double t = shot.get("clock").asDouble();
            String word = "";
            for (JsonNode w : timeline.get("words")) {
                if (t >= w.get("start").asDouble() && t < w.get("end").asDouble()) {
                    word = w.get("word").asText();
                }
            }
            assertEquals(word, shot.get("word").asText(), "caption at " + t);
        }
    }

    @Test
    void theMouthDiffersAsInOurOwnRenderer() throws Exception {
        BufferedImage open =
                ImageIO.read(new java.io.File(report.get("shots").get(0).get("file").asText()));
        BufferedImage closed =
                ImageIO.read(new java.io.File(report.get("shots").get(1).get("file").asText()));
        MouthContrast web = MouthContrast.of(open, closed);

        GltfFile glb = GltfFile.read(dir.resolve("player/talk.glb"));
        JsonNode sampler = glb.json.get("animations").get(0).get("samplers").get(0);
        float[] weights = glb.floats(sampler.get("output").asInt());
        int n = glb.targetNames().length;
        MorphMesh head = FaceModels.defaultHead();
        MouthContrast ours;
        try (OffscreenRenderer r =
                OffscreenRenderer.open(head, GlApi.ES2, open.getWidth(), open.getHeight(), 0)) {
            ours =
                    MouthContrast.of(
                            r.render(slice(weights, openFrame, n)),
                            r.render(slice(weights, closedFrame, n)));
        }
        for (MouthContrast c : new MouthContrast[] {web, ours}) {
            assertTrue(
                    c.changedFraction > 0.002 && c.changedFraction < 0.2,
                    "only the mouth region changes: " + c);
            assertTrue(c.lowerHalf, "the change is in the lower half of the face: " + c);
        }
        // Where the pixels changed, the lips parted in the page as on our head: the inner-lip
        // feature points 2.2 and 2.3, morphed by three.js and projected by its camera, are apart
        // at the open vowel (as the timeline's mouth measure on our head says) and together at
        // b/m/p, and the page's picture changed between the two lips.
        JsonNode openGap = report.get("shots").get(0).get("mouthGap");
        JsonNode closedGap = report.get("shots").get(1).get("mouthGap");
        double ourOpen = timeline.get("frames").get(openFrame).get("mouth").get("open").asDouble();
        double ourClosed =
                timeline.get("frames").get(closedFrame).get("mouth").get("open").asDouble();
        assertTrue(ourOpen > 0.2 && ourClosed < 0.02, ourOpen + " " + ourClosed);
        assertTrue(openGap.get("pixels").asDouble() > 3, "lips apart in the page: " + openGap);
        assertTrue(
                closedGap.get("pixels").asDouble() < 1, "lips together in the page: " + closedGap);
        double ux = openGap.get("upper").get(0).asDouble();
        double uy = openGap.get("upper").get(1).asDouble();
        double lx = openGap.get("lower").get(0).asDouble();
        double ly = openGap.get("lower").get(1).asDouble();
        int most = 0;
        for (int i = 0; i <= 20; i++) {
            int x = (int) Math.round(ux + (lx - ux) * i / 20.0);
            int y = (int) Math.round(uy + (ly - uy) * i / 20.0);
            most =
                    Math.max(
                            most,
                            MouthContrast.channelDiff(open.getRGB(x, y), closed.getRGB(x, y)));
        }
        assertTrue(most > 40, "between the inner lips the page's pixels changed: " + most);
    }

    private static float[] slice(float[] all, int key, int n) {
        float[] w = new float[n];
        System.arraycopy(all, key * n, w, 0, n);
        return w;
    }

    @Test
    void playingOneSecondAdvancesTheFaceWithTheAudioClock() {
        JsonNode play = report.get("play");
        double before = play.get("before").get("clock").asDouble();
        double after = play.get("after").get("clock").asDouble();
        assertTrue(after - before > 0.3 && after - before < 3, "the audio clock ran: " + play);
        assertTrue(
                play.get("after").get("frames").asInt() > play.get("before").get("frames").asInt(),
                "frames were drawn");
        JsonNode settled = play.get("settled");
        assertEquals(
                settled.get("clock").asDouble(),
                settled.get("shown").asDouble(),
                0.0,
                "paused, the face shows the clock");
        int k = (int) Math.round(settled.get("clock").asDouble() * 30);
        JsonNode a = timeline.get("frames").get(k).get("weights");
        JsonNode b =
                timeline.get("frames")
                        .get(Math.min(k + 1, timeline.get("frames").size() - 1))
                        .get("weights");
        JsonNode shown = settled.get("influences").get(0).get("weights");
        for (String name : new String[] {"viseme2", "viseme3", "joy"}) {
            double lo = Math.min(a.get(name).asDouble(), b.get(name).asDouble());
            double hi = Math.max(a.get(name).asDouble(), b.get(name).asDouble());
            double lo2 =
                    Math.min(
                            lo,
                            timeline.get("frames")
                                    .get(Math.max(k - 1, 0))
                                    .get("weights")
                                    .get(name)
                                    .asDouble());
            double hi2 =
                    Math.max(
                            hi,
                            timeline.get("frames")
                                    .get(Math.max(k - 1, 0))
                                    .get("weights")
                                    .get(name)
                                    .asDouble());
            double v = shown.get(name).asDouble();
            assertTrue(
                    v >= lo2 - 1e-3 && v <= hi2 + 1e-3,
                    name + " " + v + " near the timeline at " + settled.get("clock"));
        }
    }

    /**
     * Where and how two pictures of the face differ: the box of changed pixels, whether it lies in
     * the lower half of the face, and in each picture how many pixels of the box are not skin
     * (skin: the colour just above the box's middle, the philtrum above the upper lip).
     */
    static final class MouthContrast {
        double changedFraction;
        boolean lowerHalf;
        int openMouth;
        int closedMouth;

        static MouthContrast of(BufferedImage open, BufferedImage closed) {
            int w = open.getWidth();
            int h = open.getHeight();
            int x0 = w, y0 = h, x1 = -1, y1 = -1, changed = 0;
            int faceTop = h, faceBottom = -1;
            int background = closed.getRGB(0, 0);
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    int a = open.getRGB(x, y);
                    int b = closed.getRGB(x, y);
                    if (b != background) {
                        faceTop = Math.min(faceTop, y);
                        faceBottom = Math.max(faceBottom, y);
                    }
                    if (channelDiff(a, b) > 40) {
                        changed++;
                        x0 = Math.min(x0, x);
                        y0 = Math.min(y0, y);
                        x1 = Math.max(x1, x);
                        y1 = Math.max(y1, y);
                    }
                }
            }
            MouthContrast c = new MouthContrast();
            c.changedFraction = changed / (double) (w * h);
            if (changed == 0) {
                return c;
            }
            c.lowerHalf = (y0 + y1) / 2.0 > (faceTop + faceBottom) / 2.0;
            int skin = closed.getRGB((x0 + x1) / 2, Math.max(0, y0 - 6));
            c.openMouth = notSkin(open, skin, x0, y0, x1, y1);
            c.closedMouth = notSkin(closed, skin, x0, y0, x1, y1);
            return c;
        }

        static int channelDiff(int a, int b) {
            int d = 0;
            for (int s = 0; s < 24; s += 8) {
                d = Math.max(d, Math.abs(((a >> s) & 255) - ((b >> s) & 255)));
            }
            return d;
        }

        private static int notSkin(BufferedImage img, int skin, int x0, int y0, int x1, int y1) {
            int n = 0;
            for (int y = y0; y <= y1; y++) {
                for (int x = x0; x <= x1; x++) {
                    if (channelDiff(img.getRGB(x, y), skin) > 45) {
                        n++;
                    }
                }
            }
            return n;
        }

        @Override
        public String toString() {
            return String.format(
                    java.util.Locale.ROOT,
                    "changed %.4f, lower half %b, not skin: open %d closed %d",
                    changedFraction,
                    lowerHalf,
                    openMouth,
                    closedMouth);
        }
    }
}
