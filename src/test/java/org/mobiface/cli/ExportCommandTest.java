package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;
import javax.sound.sampled.AudioSystem;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code mobiface export} to animated glTF, end to end: the file's animation is the timeline's
 * weights key for key, the WAV beside it is named in its extras, sparse keys stay within their
 * stated error, and the Khronos glTF validator finds nothing wrong with the .glb or the .gltf.
 */
class ExportCommandTest {
    @TempDir static Path dir;
    private static JsonNode timeline;
    private static GltfFile glb;

    @BeforeAll
    static void export() throws IOException, InterruptedException {
        Files.copy(Path.of("examples/paper.xml"), dir.resolve("paper.xml"));
        CliProcess e = CliProcess.run(dir, "export", "paper.xml", "-o", "paper.glb", "-q");
        assertEquals(0, e.exitCode, e.stderr);
        timeline = GltfFile.defaultHeadTimeline(dir, "paper.xml");
        glb = GltfFile.read(dir.resolve("paper.glb"));
    }

    @Test
    void oneAnimationNamedAfterTheScriptWithAWeightsChannelPerMorphedNode() {
        JsonNode anims = glb.json.get("animations");
        assertEquals(1, anims.size());
        JsonNode a = anims.get(0);
        assertEquals("paper", a.get("name").asText());
        int morphed = 0;
        JsonNode nodes = glb.json.get("nodes");
        for (int n = 0; n < nodes.size(); n++) {
            JsonNode node = nodes.get(n);
            if (node.has("mesh")
                    && glb.json
                            .get("meshes")
                            .get(node.get("mesh").asInt())
                            .get("primitives")
                            .get(0)
                            .has("targets")) {
                morphed++;
                boolean channel = false;
                for (JsonNode c : a.get("channels")) {
                    channel |=
                            c.get("target").get("node").asInt() == n
                                    && c.get("target").get("path").asText().equals("weights");
                }
                assertTrue(channel, "node " + n + " is animated");
            }
        }
        assertTrue(morphed >= 1);
        assertEquals(morphed, a.get("channels").size());
        JsonNode sampler = a.get("samplers").get(0);
        assertEquals("LINEAR", sampler.get("interpolation").asText());
    }

    @Test
    void keysAreTheTimelinesFramesAndTheirWeights() {
        JsonNode sampler = glb.json.get("animations").get(0).get("samplers").get(0);
        float[] times = glb.floats(sampler.get("input").asInt());
        float[] weights = glb.floats(sampler.get("output").asInt());
        String[] names = glb.targetNames();
        assertEquals(30, names.length); // neutral, 16 visemes, 6 emotions, 3 blinks, 4 *Closed
        JsonNode frames = timeline.get("frames");
        assertEquals(frames.size(), times.length, "a key per frame at 30 fps");
        assertEquals(times.length * names.length, weights.length);
        for (int k = 0; k < times.length; k++) {
            JsonNode f = frames.get(k);
            assertEquals(f.get("time").asDouble(), times[k], 1e-6);
            for (int t = 0; t < names.length; t++) {
                JsonNode w = f.get("weights").get(names[t]);
                // The model's neutral and one-sided blinks are driven by no animation target.
                assertEquals(
                        w == null ? 0.0 : w.asDouble(),
                        weights[k * names.length + t],
                        6e-5,
                        names[t] + " at " + k);
            }
        }
    }

    @Test
    void theWavBesideItIsNamedInTheExtras() throws Exception {
        JsonNode extras = glb.json.get("animations").get(0).get("extras");
        assertEquals("paper.wav", extras.get("audio").get("uri").asText());
        Path wav = dir.resolve("paper.wav");
        assertTrue(Files.isRegularFile(wav));
        try (var in = AudioSystem.getAudioInputStream(wav.toFile())) {
            assertEquals(timeline.get("duration").asDouble(), in.getFrameLength() / 16000.0, 1e-6);
        }
        assertEquals(timeline.get("words").size(), extras.get("words").size());
        assertEquals("your", extras.get("words").get(0).get("word").asText());
        assertTrue(extras.get("expressions").size() >= 2);
    }

    @Test
    void theValidatorFindsNoErrorsOrWarningsInTheGlbAndTheGltf() throws Exception {
        CliProcess g =
                CliProcess.run(
                        dir,
                        "export",
                        "--text",
                        "Bob met me.",
                        "-o",
                        "bob.gltf",
                        "--keys",
                        "sparse",
                        "-q");
        assertEquals(0, g.exitCode, g.stderr);
        for (String f : new String[] {"paper.glb", "bob.gltf"}) {
            JsonNode issues = NodeTools.validate(dir.resolve(f)).get("issues");
            assertEquals(0, issues.get("numErrors").asInt(), f + ": " + issues);
            assertEquals(0, issues.get("numWarnings").asInt(), f + ": " + issues);
        }
        JsonNode gltf = GltfFile.read(dir.resolve("bob.gltf")).json;
        assertEquals("text", gltf.get("animations").get(0).get("name").asText());
        assertTrue(Files.isRegularFile(dir.resolve("bob.wav")));
    }

    @Test
    void sparseKeysStayWithinTheirErrorOfTheDenseCurve() throws IOException, InterruptedException {
        CliProcess s =
                CliProcess.run(
                        dir,
                        "export",
                        "paper.xml",
                        "-o",
                        "sparse.glb",
                        "--keys",
                        "sparse",
                        "--key-error",
                        "0.002",
                        "-q");
        assertEquals(0, s.exitCode, s.stderr);
        GltfFile sparse = GltfFile.read(dir.resolve("sparse.glb"));
        JsonNode sampler = sparse.json.get("animations").get(0).get("samplers").get(0);
        float[] times = sparse.floats(sampler.get("input").asInt());
        float[] weights = sparse.floats(sampler.get("output").asInt());
        String[] names = sparse.targetNames();
        JsonNode frames = timeline.get("frames");
        assertTrue(times.length < frames.size(), times.length + " of " + frames.size() + " keys");
        Map<String, Integer> index = new HashMap<>();
        for (int t = 0; t < names.length; t++) {
            index.put(names[t], t);
        }
        int k = 0;
        for (JsonNode f : frames) {
            double time = f.get("time").asDouble();
            while (k + 1 < times.length && times[k + 1] <= time) {
                k++;
            }
            for (var w : (Iterable<Map.Entry<String, JsonNode>>) f.get("weights")::fields) {
                int t = index.get(w.getKey());
                double v;
                if (k + 1 >= times.length) {
                    v = weights[k * names.length + t];
                } else {
                    double u = (time - times[k]) / (times[k + 1] - times[k]);
                    double a = weights[k * names.length + t];
                    double b = weights[(k + 1) * names.length + t];
                    v = a + u * (b - a);
                }
                // the stated error, plus the timeline's 4-decimal rounding
                assertEquals(w.getValue().asDouble(), v, 0.002 + 6e-5, w.getKey() + " at " + time);
            }
        }
    }

    @Test
    void sparseKeysDropWhatAPauseHolds() throws IOException, InterruptedException {
        CliProcess s =
                CliProcess.run(
                        dir,
                        "export",
                        "--text",
                        "<speak>Hello. <break time=\"3s\"/> Goodbye.</speak>",
                        "--no-blink",
                        "-o",
                        "pause.glb",
                        "--keys",
                        "sparse",
                        "-q");
        assertEquals(0, s.exitCode, s.stderr);
        JsonNode a = GltfFile.read(dir.resolve("pause.glb")).json.get("animations").get(0);
        int keys =
                GltfFile.read(dir.resolve("pause.glb"))
                        .json
                        .get("accessors")
                        .get(a.get("samplers").get(0).get("input").asInt())
                        .get("count")
                        .asInt();
        double seconds = a.get("extras").get("audio").get("duration").asDouble();
        assertTrue(keys < 0.6 * Math.round(seconds * 30), keys + " keys for " + seconds + " s");
    }

    @Test
    void badOptionsAreOneLineAndWriteNothing() throws IOException, InterruptedException {
        CliProcess r = CliProcess.run(dir, "export", "paper.xml", "-o", "x.obj");
        assertEquals(2, r.exitCode);
        assertEquals(1, r.errLines().size(), r.stderr);
        CliProcess k = CliProcess.run(dir, "export", "paper.xml", "-o", "y.glb", "--keys", "some");
        assertEquals(2, k.exitCode);
        assertTrue(k.stderr.contains("--keys"), k.stderr);
        assertFalse(Files.exists(dir.resolve("y.glb")) || Files.exists(dir.resolve("y.wav")));
    }
}
