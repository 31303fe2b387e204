package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.export.ModelFiles;

/**
 * Our glTF writer checked by the Khronos glTF validator (npm {@code gltf-validator}, pinned in
 * tools/web/package-lock.json and installed by the build), not only by our own reader: the default
 * head, one of its levels and models read from other tools' files, each written as .glb and .gltf,
 * have no error and no warning (infos, such as texture coordinates on an untextured part, are
 * allowed). A broken file shows the check can fail.
 */
class GltfValidatorTest {
    @TempDir Path dir;

    @Test
    void everyWrittenModelValidatesWithoutErrorsOrWarnings() throws Exception {
        MorphMesh head = FaceModels.defaultHead();
        check(head, "head");
        check(FaceModels.simplifiedLevel(304), "level-304");
        Path fixtures = Path.of("src/test/resources/org/mobiface/export/gltf");
        for (String f : new String[] {"arkit.gltf", "oculus.gltf", "vrm0.gltf", "vrm1.glb"}) {
            check(ModelFiles.read(fixtures.resolve(f), new ArrayList<>()), "from-" + f);
        }
    }

    private void check(MorphMesh m, String name) throws Exception {
        for (String format : new String[] {"glb", "gltf"}) {
            Path f = dir.resolve(name + "." + format);
            ModelFiles.write(m, f, format);
            JsonNode issues = NodeTools.validate(f).get("issues");
            assertEquals(0, issues.get("numErrors").asInt(), f + ": " + issues.get("messages"));
            assertEquals(0, issues.get("numWarnings").asInt(), f + ": " + issues.get("messages"));
        }
    }

    @Test
    void theValidatorRejectsABrokenFile() throws IOException, InterruptedException {
        Path f = dir.resolve("cut.glb");
        ModelFiles.write(FaceModels.simplifiedLevel(137), f, "glb");
        byte[] b = Files.readAllBytes(f);
        Files.write(f, Arrays.copyOf(b, b.length / 2));
        JsonNode issues = NodeTools.validate(f).get("issues");
        assertTrue(issues.get("numErrors").asInt() > 0, issues.toString());
    }
}
