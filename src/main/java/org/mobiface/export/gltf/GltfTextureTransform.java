package org.mobiface.export.gltf;

import com.fasterxml.jackson.databind.JsonNode;

/**
 * {@code KHR_texture_transform} on a texture reference: offset, rotation and scale applied to the
 * texture coordinates, {@code uv' = T * R * S * uv} in glTF's UV space (v down), as the extension
 * specifies. gltfpack quantises UVs to integers and puts the dequantising scale and offset here, so
 * a reader that ignores it draws the texture wrong. Immutable.
 */
final class GltfTextureTransform {
    static final String NAME = "KHR_texture_transform";

    // u' = a*u + b*v + c, v' = d*u + e*v + f
    private final double a, b, c, d, e, f;

    private GltfTextureTransform(double a, double b, double c, double d, double e, double f) {
        this.a = a;
        this.b = b;
        this.c = c;
        this.d = d;
        this.e = e;
        this.f = f;
    }

    /** The transform of a textureInfo object, or null when it has none. */
    static GltfTextureTransform of(GltfJson json, JsonNode textureInfo, String ptr) {
        JsonNode ext = json.object(textureInfo, "extensions", ptr);
        JsonNode t = ext == null ? null : json.object(ext, NAME, ptr + "/extensions");
        if (t == null) {
            return null;
        }
        String tptr = ptr + "/extensions/" + NAME;
        double[] off = json.numbers(t, "offset", tptr, 2);
        double[] scale = json.numbers(t, "scale", tptr, 2);
        double rot = json.number(t, "rotation", tptr, 0);
        double ox = off == null ? 0 : off[0], oy = off == null ? 0 : off[1];
        double sx = scale == null ? 1 : scale[0], sy = scale == null ? 1 : scale[1];
        double cos = Math.cos(rot), sin = Math.sin(rot);
        // T * R * S with R = [cos sin; -sin cos] (the extension's matrix).
        return new GltfTextureTransform(cos * sx, sin * sy, ox, -sin * sx, cos * sy, oy);
    }

    /** Transforms interleaved (u, v) pairs in place. */
    void apply(float[] uv) {
        for (int i = 0; i + 1 < uv.length; i += 2) {
            double u = uv[i], v = uv[i + 1];
            uv[i] = (float) (a * u + b * v + c);
            uv[i + 1] = (float) (d * u + e * v + f);
        }
    }

    /** A key that is equal for equal transforms (blocks under different transforms differ). */
    String key() {
        return a + "," + b + "," + c + "," + d + "," + e + "," + f;
    }
}
