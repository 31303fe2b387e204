package org.mobiface.core.render;

/**
 * The one light model both renderers implement, so the ES 1.x (per-vertex, fixed function) and ES
 * 2.0 (per-pixel, shader) frames of a pose agree: a warm key light from the upper left, a weak cool
 * fill from the right, a scene ambient term, all directional and fixed to the camera (eye space).
 * Specular is Blinn-Phong with a non-local viewer (half vector {@code normalize(L + (0,0,1))}), as
 * OpenGL ES 1.1 computes it by default, and is added before the texture modulates the colour, as
 * {@code GL_MODULATE} does with no separate specular colour in ES 1.x:
 *
 * <pre>
 *   colour = clamp(ambient·md + Σ_lights (Ld·md·max(N·L,0) + [N·L > 0]·Ls·ms·max(N·H,0)^shininess)) × texture
 * </pre>
 *
 * In the core so that every host (the desktop's JOGL renderers, the Android app's) lights a pose
 * the same way. Constants only; thread-safe (the arrays are shared: read them, never write).
 */
public final class LightRig {
    private LightRig() {}

    public static final int LIGHTS = 2;

    /** Scene ambient (GL_LIGHT_MODEL_AMBIENT), times the material's diffuse colour. */
    public static final float[] AMBIENT = {0.22f, 0.22f, 0.24f};

    /** Unit directions towards each light, eye space, 3 per light. */
    public static final float[] DIRECTIONS =
            normalizeEach(new float[] {-0.45f, 0.55f, 0.70f, 0.85f, 0.05f, 0.50f});

    /** Diffuse intensity of each light, RGB per light. */
    public static final float[] DIFFUSE = {0.80f, 0.78f, 0.74f, 0.22f, 0.24f, 0.28f};

    /** Specular intensity of each light, RGB per light: the fill makes no highlight. */
    public static final float[] SPECULAR = {0.45f, 0.45f, 0.45f, 0f, 0f, 0f};

    /**
     * Clear colour, RGBA: a muted blue, far in hue from skin in shadow, so silhouettes stay
     * readable (and measurable) where the face is lit only by the ambient term.
     */
    public static final float[] BACKGROUND = {0.30f, 0.36f, 0.46f, 1f};

    /** Half vectors for a viewer at infinity along +Z, 3 per light. */
    public static final float[] HALF_VECTORS = halfVectors();

    /**
     * Distance of the fixed-function lights, in model units (metres for the default head): a point
     * far along each direction rather than (x,y,z,0), because JOGL's fixed-function emulation
     * treats every light as a point; at this distance native ES 1.x sees the same direction to
     * within 0.01 degrees across the head (no attenuation by default).
     */
    public static final float FAR_LIGHT = 1e4f;

    /** What {@code glLightfv} takes for light {@code i}: GL_POSITION, as above. */
    public static void position(int i, float[] out) {
        copy(DIRECTIONS, i, out);
        out[0] *= FAR_LIGHT;
        out[1] *= FAR_LIGHT;
        out[2] *= FAR_LIGHT;
    }

    /** GL_DIFFUSE of light {@code i}, RGBA. */
    public static void diffuse(int i, float[] out) {
        copy(DIFFUSE, i, out);
    }

    /** GL_SPECULAR of light {@code i}, RGBA. */
    public static void specular(int i, float[] out) {
        copy(SPECULAR, i, out);
    }

    /** GL_LIGHT_MODEL_AMBIENT, RGBA. */
    public static void ambient(float[] out) {
        copy(AMBIENT, 0, out);
    }

    private static void copy(float[] table, int i, float[] out) {
        out[0] = table[i * 3];
        out[1] = table[i * 3 + 1];
        out[2] = table[i * 3 + 2];
        out[3] = 1f;
    }

    private static float[] normalizeEach(float[] v) {
        for (int i = 0; i < v.length; i += 3) {
            float l = (float) Math.sqrt(v[i] * v[i] + v[i + 1] * v[i + 1] + v[i + 2] * v[i + 2]);
            v[i] /= l;
            v[i + 1] /= l;
            v[i + 2] /= l;
        }
        return v;
    }

    private static float[] halfVectors() {
        float[] h = DIRECTIONS.clone();
        for (int i = 2; i < h.length; i += 3) {
            h[i] += 1f;
        }
        return normalizeEach(h);
    }

    /** The background as 0xAARRGGBB, for tests and image compositing. */
    public static int backgroundArgb() {
        int r = Math.round(BACKGROUND[0] * 255);
        int g = Math.round(BACKGROUND[1] * 255);
        int b = Math.round(BACKGROUND[2] * 255);
        return 0xFF000000 | r << 16 | g << 8 | b;
    }
}
