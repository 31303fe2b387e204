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
import java.util.Iterator;
import java.util.Map;
import java.util.Random;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code mobiface model ...} as a user runs it, on the default head. */
class ModelCommandTest {
    private static final ObjectMapper JSON = new ObjectMapper();
    @TempDir Path dir;

    private JsonNode json(String... args) throws IOException, InterruptedException {
        CliProcess r = CliProcess.run(dir, args);
        assertEquals(0, r.exitCode, r.stderr);
        return JSON.readTree(r.stdout);
    }

    @Test
    void mouthMeasurementsOfTheDefaultHeadHoldTheFaceIssuesPattern()
            throws IOException, InterruptedException {
        JsonNode t = json("model", "mouth", "--json").get("targets");
        double neutralWidth = t.get("neutral").get("width").asDouble();
        assertEquals(0.0, t.get("neutral").get("open").asDouble(), 0.005, "lips touch at rest");
        assertEquals(0.0, t.get("viseme3").get("open").asDouble(), 0.005, "b m p: lips closed");
        double widest = t.get("viseme2").get("open").asDouble();
        for (Iterator<Map.Entry<String, JsonNode>> it = t.fields(); it.hasNext(); ) {
            Map.Entry<String, JsonNode> e = it.next();
            // viseme8 (f, v) sets the lower lip behind the upper one, on the upper incisors'
            // edge: its inner midpoint rises above the upper lip's by design (docs/animation.md).
            assertTrue(
                    e.getKey().equals("viseme8") || e.getValue().get("open").asDouble() >= -0.005,
                    e.getKey() + ": lips never cross");
            if (!e.getKey().equals("viseme2")) {
                assertTrue(e.getValue().get("open").asDouble() < widest, e.getKey());
            }
        }
        for (String rounded : new String[] {"viseme13", "viseme16"}) {
            assertTrue(t.get(rounded).get("width").asDouble() <= 0.8 * neutralWidth, rounded);
        }
        for (String spread : new String[] {"viseme7", "viseme9"}) {
            assertTrue(t.get(spread).get("width").asDouble() >= 1.05 * neutralWidth, spread);
        }
    }

    @Test
    void infoReportsTheModelAndItsMemoryAgainstDenseFloatMeshes()
            throws IOException, InterruptedException {
        JsonNode info = json("model", "info", "--json");
        int triangles = info.get("triangles").asInt();
        assertTrue(triangles >= 5000 && triangles <= 20000, "master size " + triangles);
        assertEquals(30, info.get("targets").size()); // 26 and four lips-together variants
        assertTrue(info.get("featurePoints").size() >= 20);
        assertEquals(0, info.get("missingRoles").size(), info.get("missingRoles").toString());
        JsonNode mem = info.get("memory");
        assertTrue(
                mem.get("compactBytes").asLong() < mem.get("denseFloatBytes").asLong(),
                mem.toString());
        CliProcess text = CliProcess.run(dir, "model", "info");
        assertEquals(0, text.exitCode, text.stderr);
        assertTrue(text.out().contains("landmarks"), text.out());
    }

    @Test
    void convertRoundTripsThroughEveryFormat() throws IOException, InterruptedException {
        JsonNode master = json("model", "info", "--json");
        for (String out : new String[] {"head.glb", "head.gltf", "head.mfm", "headset"}) {
            CliProcess c = CliProcess.run(dir, "model", "convert", "default", out);
            assertEquals(0, c.exitCode, out + ": " + c.stderr);
            JsonNode back = json("model", "info", out, "--json");
            assertEquals(master.get("triangles"), back.get("triangles"), out);
            assertEquals(master.get("targets").size(), back.get("targets").size(), out);
            assertEquals(master.get("featurePoints"), back.get("featurePoints"), out);
        }
        assertTrue(Files.isRegularFile(dir.resolve("headset/neutral.obj")));
    }

    @Test
    void badModelsExitTwoWithOneLineAndNoStackTrace() throws IOException, InterruptedException {
        byte[] garbage = new byte[2048];
        new Random(3).nextBytes(garbage);
        Files.write(dir.resolve("garbage.glb"), garbage);
        Files.write(dir.resolve("garbage.mfm"), garbage);
        Files.writeString(
                dir.resolve("bad.gltf"), "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [");
        String[][] cases = {
            {"model", "info", "missing.glb"},
            {"model", "info", "garbage.glb"},
            {"model", "info", "garbage.mfm"},
            {"model", "mouth", "bad.gltf"},
            {"model", "convert", "default", "out.xyz"},
        };
        for (String[] args : cases) {
            CliProcess r = CliProcess.run(dir, args);
            assertEquals(2, r.exitCode, String.join(" ", args) + ": " + r.stderr);
            assertEquals(1, r.errLines().size(), r.stderr);
            assertFalse(r.stderr.contains("\tat "), r.stderr);
        }
        assertFalse(Files.exists(dir.resolve("out.xyz")));
    }

    @Test
    void sheetHasACellForEveryTarget() throws IOException, InterruptedException {
        CliProcess r =
                CliProcess.run(dir, "model", "sheet", "-o", "sheet.png", "--cell", "100x120");
        assertEquals(0, r.exitCode, r.stderr);
        BufferedImage sheet = ImageIO.read(dir.resolve("sheet.png").toFile());
        // 30 cells (neutral and 29 targets) in rows of six: five rows.
        assertEquals(5, Math.round(sheet.getHeight() / (float) (120 + 20)), sheet.getHeight() + "");
        assertTrue(sheet.getWidth() >= 6 * 100, sheet.getWidth() + "");
    }
}
