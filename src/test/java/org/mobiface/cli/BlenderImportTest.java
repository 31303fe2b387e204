package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The exported .glb in Blender (Debian's blender, headless, its own glTF importer): the default
 * head's 26 morph targets become shape keys with an action whose fcurves, at three frames, hold the
 * timeline's weights at those times.
 */
class BlenderImportTest {
    private static final ObjectMapper JSON = new ObjectMapper();
    @TempDir Path dir;

    @Test
    void shapeKeysAndAnActionWithTheTimelinesWeights() throws Exception {
        Files.copy(Path.of("examples/paper.xml"), dir.resolve("paper.xml"));
        CliProcess e = CliProcess.run(dir, "export", "paper.xml", "-o", "paper.glb", "-q");
        assertEquals(0, e.exitCode, e.stderr);
        JsonNode frames = GltfFile.defaultHeadTimeline(dir, "paper.xml").get("frames");

        // A closure (b of "been"), an open vowel, and a frame under joy; Blender keys the
        // animation at t x scene fps (24), so timeline frame k (t = k/30) is scene frame 0.8 k.
        int[] keys = {12, 20, 75};
        List<String> cmd =
                new ArrayList<>(
                        List.of(
                                "blender",
                                "-b",
                                "--factory-startup",
                                "--python",
                                Path.of("tools/blender/import_check.py")
                                        .toAbsolutePath()
                                        .toString(),
                                "--",
                                dir.resolve("paper.glb").toString(),
                                dir.resolve("blender.json").toString()));
        for (int k : keys) {
            cmd.add(Double.toString(k * 0.8));
        }
        Process p =
                new ProcessBuilder(cmd)
                        .redirectErrorStream(true)
                        .redirectOutput(dir.resolve("blender.log").toFile())
                        .start();
        assertTrue(p.waitFor(180, TimeUnit.SECONDS), "blender finished");
        assertEquals(
                0,
                p.exitValue(),
                Files.readString(dir.resolve("blender.log"), StandardCharsets.UTF_8));
        JsonNode report = JSON.readTree(dir.resolve("blender.json").toFile());
        assertEquals(24, report.get("fps").asInt());
        JsonNode objects = report.get("objects");
        assertEquals(1, objects.size(), objects.toString());
        JsonNode face = objects.get(0);
        assertEquals(30, face.get("shapeKeys").size(), face.get("shapeKeys").toString());
        assertTrue(face.get("action").asText().startsWith("paper"), face.get("action").asText());
        for (int k : keys) {
            JsonNode values = face.get("values").get(Double.toString(k * 0.8));
            JsonNode expected = frames.get(k).get("weights");
            assertEquals(30, values.size(), "an fcurve per shape key");
            values.fields()
                    .forEachRemaining(
                            v -> {
                                JsonNode want = expected.get(v.getKey());
                                assertEquals(
                                        want == null ? 0.0 : want.asDouble(),
                                        v.getValue().asDouble(),
                                        1e-3,
                                        v.getKey() + " at timeline frame " + k);
                            });
        }
        assertEquals(
                1.0,
                face.get("values").get(Double.toString(12 * 0.8)).get("viseme3").asDouble(),
                1e-3);
        assertTrue(
                frames.get(75).get("weights").get("joy").asDouble() > 0.3, "frame 75 is under joy");
    }
}
