package org.mobiface.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/**
 * The licence line a model file states, for the web page: a glTF's {@code asset.copyright}, a VRM
 * 0.x {@code extensions.VRM.meta.licenseName} / 1.0 {@code extensions.VRMC_vrm.meta.licenseUrl}, or
 * the first line of a {@code LICENSE}/{@code LICENCE}/{@code COPYING} file in an OBJ-set folder.
 * Null when the model states none. Reads at most the glTF's JSON (bounded).
 */
final class ModelLicence {
    private static final int MAX_JSON = 64 * 1024 * 1024;

    private ModelLicence() {}

    static String of(Path model) throws IOException {
        if (Files.isDirectory(model)) {
            for (String n : new String[] {"LICENSE", "LICENCE", "COPYING", "LICENSE.txt"}) {
                Path f = model.resolve(n);
                if (Files.isRegularFile(f)) {
                    for (String line : Files.readAllLines(f, StandardCharsets.UTF_8)) {
                        if (!line.isBlank()) {
                            return line.trim();
                        }
                    }
                }
            }
            return null;
        }
        String name = model.getFileName().toString().toLowerCase(Locale.ROOT);
        JsonNode root;
        if (name.endsWith(".gltf")) {
            root = new ObjectMapper().readTree(model.toFile());
        } else if (name.endsWith(".glb") || name.endsWith(".vrm")) {
            root = glbJson(model);
        } else {
            return null;
        }
        if (root == null) {
            return null;
        }
        String copyright = root.path("asset").path("copyright").asText("");
        if (!copyright.isBlank()) {
            return copyright.trim();
        }
        String vrm0 =
                root.path("extensions").path("VRM").path("meta").path("licenseName").asText("");
        if (!vrm0.isBlank()) {
            return "VRM licence " + vrm0.trim();
        }
        String vrm1 =
                root.path("extensions").path("VRMC_vrm").path("meta").path("licenseUrl").asText("");
        return vrm1.isBlank() ? null : "VRM licence " + vrm1.trim();
    }

    /** The JSON chunk of a .glb, or null if the file is not one (the model reader says why). */
    private static JsonNode glbJson(Path glb) throws IOException {
        try (InputStream in = Files.newInputStream(glb)) {
            byte[] head = in.readNBytes(20);
            if (head.length < 20) {
                return null;
            }
            ByteBuffer b = ByteBuffer.wrap(head).order(ByteOrder.LITTLE_ENDIAN);
            int magic = b.getInt(0);
            int length = b.getInt(12);
            int type = b.getInt(16);
            if (magic != 0x46546C67 || type != 0x4E4F534A || length <= 0 || length > MAX_JSON) {
                return null;
            }
            return new ObjectMapper().readTree(in.readNBytes(length));
        }
    }
}
