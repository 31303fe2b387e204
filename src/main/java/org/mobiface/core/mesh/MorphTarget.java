package org.mobiface.core.mesh;

import java.util.Objects;

/**
 * A relative morph target stored sparsely: the vertices it moves and, for each, the position and
 * normal deltas {@code Mi − M0}. Vertex indices are strictly increasing. Immutable; the {@code
 * ...View()} arrays are for blenders and must not be modified.
 *
 * <p>The readers build one from a dense target shape with {@link #fromShape} or {@link
 * #fromDeltas}: only the vertices that move keep a delta. "Moves" means a position delta above
 * {@link #positionEpsilon(double)} or a normal delta above {@link #NORMAL_EPSILON} in any
 * component; below that the difference is float noise from the exporter and dropping it changes
 * nothing a viewer could see.
 */
public final class MorphTarget {
    private final String name;
    private final int[] vertices;
    private final float[] positionDeltas;
    private final float[] normalDeltas;

    /**
     * @param vertices strictly increasing vertex indices
     * @param positionDeltas 3 per listed vertex
     * @param normalDeltas 3 per listed vertex
     */
    public MorphTarget(String name, int[] vertices, float[] positionDeltas, float[] normalDeltas) {
        this.name = Objects.requireNonNull(name, "name");
        if (positionDeltas.length != vertices.length * 3
                || normalDeltas.length != vertices.length * 3) {
            throw new IllegalArgumentException("target " + name + ": delta arrays disagree");
        }
        for (int i = 1; i < vertices.length; i++) {
            if (vertices[i] <= vertices[i - 1]) {
                throw new IllegalArgumentException(
                        "target " + name + ": vertex indices must increase");
            }
        }
        this.vertices = vertices.clone();
        this.positionDeltas = positionDeltas.clone();
        this.normalDeltas = normalDeltas.clone();
    }

    public String name() {
        return name;
    }

    /** How many vertices the target moves. */
    public int size() {
        return vertices.length;
    }

    public int[] verticesView() {
        return vertices;
    }

    public float[] positionDeltasView() {
        return positionDeltas;
    }

    public float[] normalDeltasView() {
        return normalDeltas;
    }

    /** Normal components are unit scale: a change below this is rounding. */
    public static final float NORMAL_EPSILON = 1e-6f;

    /** Position tolerance: 1e-7 of the model's bounding-box diagonal (so metres and mm agree). */
    public static float positionEpsilon(double boundsDiagonal) {
        double d = boundsDiagonal > 0 && boundsDiagonal < 1e30 ? boundsDiagonal : 1.0;
        return (float) (1e-7 * d);
    }

    /**
     * @param base neutral positions, 3 per vertex
     * @param baseNormals neutral normals, 3 per vertex
     * @param shape the target's positions, 3 per vertex
     * @param shapeNormals the target's normals, 3 per vertex
     */
    public static MorphTarget fromShape(
            String name,
            float[] base,
            float[] baseNormals,
            float[] shape,
            float[] shapeNormals,
            float positionEpsilon) {
        int n = base.length / 3;
        float[] dp = new float[base.length];
        float[] dn = new float[base.length];
        for (int i = 0; i < base.length; i++) {
            dp[i] = shape[i] - base[i];
            dn[i] = shapeNormals[i] - baseNormals[i];
        }
        return fromDeltas(name, n, dp, dn, positionEpsilon);
    }

    /** A sparse target from dense deltas (3 per vertex each, for {@code vertexCount} vertices). */
    public static MorphTarget fromDeltas(
            String name, int vertexCount, float[] dp, float[] dn, float positionEpsilon) {
        int kept = 0;
        boolean[] moves = new boolean[vertexCount];
        for (int v = 0; v < vertexCount; v++) {
            boolean m = false;
            for (int k = 0; k < 3; k++) {
                m |= Math.abs(dp[3 * v + k]) > positionEpsilon;
                m |= Math.abs(dn[3 * v + k]) > NORMAL_EPSILON;
            }
            moves[v] = m;
            if (m) {
                kept++;
            }
        }
        int[] vertices = new int[kept];
        float[] p = new float[3 * kept];
        float[] nn = new float[3 * kept];
        int j = 0;
        for (int v = 0; v < vertexCount; v++) {
            if (moves[v]) {
                vertices[j] = v;
                System.arraycopy(dp, 3 * v, p, 3 * j, 3);
                System.arraycopy(dn, 3 * v, nn, 3 * j, 3);
                j++;
            }
        }
        return new MorphTarget(name, vertices, p, nn);
    }
}
