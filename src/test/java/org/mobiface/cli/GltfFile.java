package org.mobiface.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Base64;

/**
 * A written .glb or .gltf opened the plain way, for checking what the writer put in it: the JSON
 * and the float contents of dense accessors (the animation's times and weights).
 */
final class GltfFile {
    final JsonNode json;
    private final ByteBuffer bin;

    private GltfFile(JsonNode json, ByteBuffer bin) {
        this.json = json;
        this.bin = bin;
    }

    /**
     * The timeline an export of the default head equals: {@code timeline SCRIPT --model} on the
     * default head's master, so frames are keyed by its own targets as the glTF's weights are
     * (plain {@code timeline} keys them by the animation's roles, and the default head plays the
     * roles joyClosed and sadnessClosed with its joy and sadness targets).
     */
    static JsonNode defaultHeadTimeline(Path dir, String script)
            throws IOException, InterruptedException {
        CliProcess t =
                CliProcess.run(
                        dir,
                        "timeline",
                        script,
                        "--model",
                        Path.of("assets/default-head.mfm").toAbsolutePath().toString(),
                        "-q");
        if (t.exitCode != 0) {
            throw new AssertionError("timeline failed: " + t.stderr);
        }
        return new ObjectMapper().readTree(t.stdout);
    }

    static GltfFile read(Path file) throws IOException {
        byte[] all = Files.readAllBytes(file);
        ObjectMapper m = new ObjectMapper();
        if (file.toString().endsWith(".glb")) {
            ByteBuffer b = ByteBuffer.wrap(all).order(ByteOrder.LITTLE_ENDIAN);
            int jsonLength = b.getInt(12);
            JsonNode json = m.readTree(new String(all, 20, jsonLength, "UTF-8"));
            int binAt = 20 + jsonLength;
            int binLength = b.getInt(binAt);
            ByteBuffer bin =
                    ByteBuffer.wrap(all, binAt + 8, binLength)
                            .slice()
                            .order(ByteOrder.LITTLE_ENDIAN);
            return new GltfFile(json, bin);
        }
        JsonNode json = m.readTree(all);
        String uri = json.get("buffers").get(0).get("uri").asText();
        byte[] data = Base64.getDecoder().decode(uri.substring(uri.indexOf(',') + 1));
        return new GltfFile(json, ByteBuffer.wrap(data).order(ByteOrder.LITTLE_ENDIAN));
    }

    /** The floats of a dense FLOAT accessor. */
    float[] floats(int accessor) {
        JsonNode a = json.get("accessors").get(accessor);
        JsonNode v = json.get("bufferViews").get(a.get("bufferView").asInt());
        int comps =
                switch (a.get("type").asText()) {
                    case "SCALAR" -> 1;
                    case "VEC2" -> 2;
                    case "VEC3" -> 3;
                    default -> 4;
                };
        int n = a.get("count").asInt() * comps;
        int at = v.path("byteOffset").asInt(0) + a.path("byteOffset").asInt(0);
        float[] out = new float[n];
        for (int i = 0; i < n; i++) {
            out[i] = bin.getFloat(at + 4 * i);
        }
        return out;
    }

    /** The morph target names of mesh 0. */
    String[] targetNames() {
        JsonNode names = json.get("meshes").get(0).get("extras").get("targetNames");
        String[] out = new String[names.size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = names.get(i).asText();
        }
        return out;
    }
}
