package org.mobiface.core.mesh;

import java.util.Objects;

/**
 * How a part of a mesh looks: a diffuse colour (RGBA in [0,1]) modulating an optional texture, a
 * specular colour and shininess, as OpenGL ES 1.1's fixed-function lighting and the ES 2.0 shader
 * both use them, and whether its back faces can be seen ({@link #doubleSided()}). Immutable.
 */
public final class Material {
    private final String name;
    private final float[] diffuse;
    private final float[] specular;
    private final float shininess;
    private final String texture;
    private final boolean doubleSided;

    /**
     * A double-sided material: what a format without a sidedness flag (OBJ/MTL, a version 1 {@code
     * .mfm}) means, so an imported open surface keeps both faces.
     *
     * @param diffuse RGBA
     * @param specular RGB
     * @param shininess OpenGL's specular exponent, 0..128
     * @param texture name of a {@link TextureImage} of the model, or null for none
     */
    public Material(
            String name, float[] diffuse, float[] specular, float shininess, String texture) {
        this(name, diffuse, specular, shininess, texture, true);
    }

    /**
     * @param doubleSided false if the surface is seen only from its front (counter-clockwise) side,
     *     so renderers may cull its back faces and light it one-sided; glTF's {@code
     *     material.doubleSided}
     */
    public Material(
            String name,
            float[] diffuse,
            float[] specular,
            float shininess,
            String texture,
            boolean doubleSided) {
        this.name = Objects.requireNonNull(name, "name");
        if (diffuse.length != 4 || specular.length != 3) {
            throw new IllegalArgumentException("diffuse is RGBA, specular RGB");
        }
        this.diffuse = diffuse.clone();
        this.specular = specular.clone();
        this.shininess = shininess;
        this.texture = texture;
        this.doubleSided = doubleSided;
    }

    public String name() {
        return name;
    }

    /** RGBA, a copy. */
    public float[] diffuse() {
        return diffuse.clone();
    }

    /** RGB, a copy. */
    public float[] specular() {
        return specular.clone();
    }

    public float shininess() {
        return shininess;
    }

    /** The texture's name, or null. */
    public String texture() {
        return texture;
    }

    /**
     * Whether both faces of the surface can be seen (glTF's {@code doubleSided}). A single-sided
     * material's back faces may be culled; a double-sided one's are drawn, with two-sided lighting,
     * unless the part is a closed surface (then they are never visible: see {@code
     * core.render.DrawList}).
     */
    public boolean doubleSided() {
        return doubleSided;
    }

    /** The same material without its texture (used when a texture file is missing). */
    public Material withoutTexture() {
        return new Material(name, diffuse, specular, shininess, null, doubleSided);
    }

    /** The same material, double-sided or not. */
    public Material withDoubleSided(boolean sides) {
        return new Material(name, diffuse, specular, shininess, texture, sides);
    }
}
