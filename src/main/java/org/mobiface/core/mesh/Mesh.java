package org.mobiface.core.mesh;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * A triangle mesh: per-vertex positions, normals and texture coordinates in parallel arrays, and
 * parts that each draw some triangles with a material. The vertex arrays are shared by all parts.
 *
 * <p>Immutable: accessors return copies, except {@link #positionsView()} and friends for hot paths,
 * whose arrays callers must not modify.
 */
public final class Mesh {
    private final float[] positions;
    private final float[] normals;
    private final float[] texCoords;
    private final List<MeshPart> parts;
    private final Map<String, Material> materials;
    private final Map<String, TextureImage> textures;

    /**
     * @param positions x,y,z per vertex (model units; the default head uses metres)
     * @param normals x,y,z per vertex, unit length
     * @param texCoords u,v per vertex
     */
    public Mesh(
            float[] positions,
            float[] normals,
            float[] texCoords,
            List<MeshPart> parts,
            List<Material> materials,
            List<TextureImage> textures) {
        if (positions.length % 3 != 0
                || normals.length != positions.length
                || texCoords.length != positions.length / 3 * 2) {
            throw new IllegalArgumentException(
                    "vertex arrays disagree: "
                            + positions.length
                            + " position, "
                            + normals.length
                            + " normal, "
                            + texCoords.length
                            + " texcoord floats");
        }
        this.positions = positions.clone();
        this.normals = normals.clone();
        this.texCoords = texCoords.clone();
        this.parts = Collections.unmodifiableList(new ArrayList<>(parts));
        Map<String, Material> m = new LinkedHashMap<>();
        for (Material mat : materials) {
            m.put(mat.name(), mat);
        }
        Map<String, TextureImage> t = new LinkedHashMap<>();
        for (TextureImage tex : textures) {
            t.put(tex.name(), tex);
        }
        int n = vertexCount();
        for (MeshPart p : parts) {
            if (!m.containsKey(p.material())) {
                throw new IllegalArgumentException(
                        "part " + p.name() + " uses unknown material " + p.material());
            }
            for (int i = 0; i < p.indexCount(); i++) {
                int idx = p.index(i);
                if (idx < 0 || idx >= n) {
                    throw new IllegalArgumentException(
                            "part " + p.name() + " index " + idx + " outside 0.." + (n - 1));
                }
            }
        }
        this.materials = Collections.unmodifiableMap(m);
        this.textures = Collections.unmodifiableMap(t);
        Objects.requireNonNull(parts);
    }

    public int vertexCount() {
        return positions.length / 3;
    }

    public int triangleCount() {
        int n = 0;
        for (MeshPart p : parts) {
            n += p.triangleCount();
        }
        return n;
    }

    /** Positions, a copy. */
    public float[] positions() {
        return positions.clone();
    }

    /** Normals, a copy. */
    public float[] normals() {
        return normals.clone();
    }

    /** Texture coordinates, a copy. */
    public float[] texCoords() {
        return texCoords.clone();
    }

    /** The positions array itself, for blenders and renderers; do not modify. */
    public float[] positionsView() {
        return positions;
    }

    /** The normals array itself; do not modify. */
    public float[] normalsView() {
        return normals;
    }

    /** The texture coordinate array itself; do not modify. */
    public float[] texCoordsView() {
        return texCoords;
    }

    public List<MeshPart> parts() {
        return parts;
    }

    /** The part of that name, or null (the first, if several share it). */
    public MeshPart part(String name) {
        for (MeshPart p : parts) {
            if (p.name().equals(name)) {
                return p;
            }
        }
        return null;
    }

    /** Materials by name, in insertion order. */
    public Map<String, Material> materials() {
        return materials;
    }

    /** Textures by name, in insertion order. */
    public Map<String, TextureImage> textures() {
        return textures;
    }

    /** Axis-aligned bounds as {minX, minY, minZ, maxX, maxY, maxZ}. */
    public float[] bounds() {
        float[] b = {
            Float.POSITIVE_INFINITY,
            Float.POSITIVE_INFINITY,
            Float.POSITIVE_INFINITY,
            Float.NEGATIVE_INFINITY,
            Float.NEGATIVE_INFINITY,
            Float.NEGATIVE_INFINITY
        };
        for (int i = 0; i < positions.length; i += 3) {
            for (int k = 0; k < 3; k++) {
                b[k] = Math.min(b[k], positions[i + k]);
                b[k + 3] = Math.max(b[k + 3], positions[i + k]);
            }
        }
        return b;
    }

    /** Length of the bounding box diagonal. */
    public double boundsDiagonal() {
        float[] b = bounds();
        double dx = b[3] - b[0];
        double dy = b[4] - b[1];
        double dz = b[5] - b[2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }
}
