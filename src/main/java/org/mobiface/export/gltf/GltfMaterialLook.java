package org.mobiface.export.gltf;

import com.fasterxml.jackson.databind.JsonNode;

/**
 * Material extensions avatars use, mapped approximately onto the Phong material mobiface draws
 * (diffuse, specular, shininess): {@code KHR_materials_unlit} (toon-shaded VRM skins, baked
 * lighting) loses its specular highlight; {@code KHR_materials_emissive_strength} with {@code
 * emissiveFactor} lifts the diffuse colour towards the emitted one (there is no emissive term in
 * the renderers, and a glowing eye should at least not be dark). Stateless.
 */
final class GltfMaterialLook {
    private GltfMaterialLook() {}

    static boolean unlit(GltfJson json, JsonNode material, String ptr) {
        JsonNode ext = json.object(material, "extensions", ptr);
        return ext != null && ext.get("KHR_materials_unlit") != null;
    }

    /** {@code emissiveFactor * emissiveStrength}, or null when the material emits nothing. */
    static double[] emitted(GltfJson json, JsonNode material, String ptr) {
        double[] e = json.numbers(material, "emissiveFactor", ptr, 3);
        if (e == null || (e[0] <= 0 && e[1] <= 0 && e[2] <= 0)) {
            return null;
        }
        JsonNode ext = json.object(material, "extensions", ptr);
        JsonNode s =
                ext == null
                        ? null
                        : json.object(ext, "KHR_materials_emissive_strength", ptr + "/extensions");
        double strength =
                s == null
                        ? 1
                        : json.number(
                                s,
                                "emissiveStrength",
                                ptr + "/extensions/KHR_materials_emissive_strength",
                                1);
        return new double[] {e[0] * strength, e[1] * strength, e[2] * strength};
    }

    /** Diffuse lifted by the emitted light, each channel clamped to 1. */
    static void lift(float[] diffuse, double[] emitted) {
        for (int i = 0; i < 3; i++) {
            diffuse[i] = (float) Math.min(1, diffuse[i] + Math.max(0, emitted[i]));
        }
    }
}
