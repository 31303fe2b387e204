package org.mobiface.cli;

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
import java.util.concurrent.TimeUnit;

/**
 * Runs the scripts of tools/web under Node with the npm packages the build installed from
 * tools/web/package-lock.json (the Khronos glTF validator, playwright-core). A missing Node or
 * package fails the test: these are real clients, not optional extras.
 */
final class NodeTools {
    static final Path DIR = Path.of("tools/web").toAbsolutePath();

    private NodeTools() {}

    /** Runs {@code node tools/web/SCRIPT args...}; returns stdout, failing on a non-zero exit. */
    static String run(long timeoutSeconds, String script, String... args)
            throws IOException, InterruptedException {
        assertTrue(
                Files.isDirectory(DIR.resolve("node_modules")),
                "tools/web/node_modules is missing: the build installs it (mvn generate-resources)");
        List<String> cmd = new ArrayList<>();
        cmd.add("node");
        cmd.add(DIR.resolve(script).toString());
        cmd.addAll(Arrays.asList(args));
        Path out = Files.createTempFile("node-out", ".txt");
        Path err = Files.createTempFile("node-err", ".txt");
        try {
            Process p =
                    new ProcessBuilder(cmd)
                            .redirectOutput(out.toFile())
                            .redirectError(err.toFile())
                            .start();
            if (!p.waitFor(timeoutSeconds, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                throw new AssertionError(script + " did not finish in " + timeoutSeconds + " s");
            }
            String stderr = Files.readString(err, StandardCharsets.UTF_8);
            assertEquals(0, p.exitValue(), script + " failed: " + stderr);
            return Files.readString(out, StandardCharsets.UTF_8);
        } finally {
            Files.deleteIfExists(out);
            Files.deleteIfExists(err);
        }
    }

    /** The Khronos validator's report on a file. */
    static JsonNode validate(Path gltf) throws IOException, InterruptedException {
        return new ObjectMapper().readTree(run(120, "validate.mjs", gltf.toString()));
    }
}
