package org.mobiface.core.format;

import java.util.List;
import org.mobiface.core.mesh.MeshPart;

/**
 * Smooth vertex normals for a mesh that comes without them: each vertex gets the normalised sum of
 * the (area-weighted, un-normalised) cross products of the triangles around it. A vertex no
 * triangle uses gets +Z. Stateless.
 */
public final class VertexNormals {
    private VertexNormals() {}

    /** Normals (3 per vertex) of the triangles of {@code parts} over {@code positions}. */
    public static float[] compute(float[] positions, List<MeshPart> parts) {
        float[] n = new float[positions.length];
        for (MeshPart p : parts) {
            for (int t = 0; t + 2 < p.indexCount(); t += 3) {
                accumulate(positions, n, p.index(t), p.index(t + 1), p.index(t + 2));
            }
        }
        normalise(n);
        return n;
    }

    /** Normals of a flat triangle index list. */
    public static float[] compute(float[] positions, int[] indices) {
        float[] n = new float[positions.length];
        for (int t = 0; t + 2 < indices.length; t += 3) {
            accumulate(positions, n, indices[t], indices[t + 1], indices[t + 2]);
        }
        normalise(n);
        return n;
    }

    private static void accumulate(float[] p, float[] n, int a, int b, int c) {
        double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1];
        double uz = p[3 * b + 2] - p[3 * a + 2];
        double vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1];
        double vz = p[3 * c + 2] - p[3 * a + 2];
        float cx = (float) (uy * vz - uz * vy);
        float cy = (float) (uz * vx - ux * vz);
        float cz = (float) (ux * vy - uy * vx);
        add(n, a, cx, cy, cz);
        add(n, b, cx, cy, cz);
        add(n, c, cx, cy, cz);
    }

    private static void add(float[] n, int v, float x, float y, float z) {
        n[3 * v] += x;
        n[3 * v + 1] += y;
        n[3 * v + 2] += z;
    }

    /** Scales every xyz triple to unit length; a zero vector becomes +Z. */
    public static void normalise(float[] n) {
        for (int i = 0; i < n.length; i += 3) {
            double len = Math.sqrt(n[i] * n[i] + n[i + 1] * n[i + 1] + n[i + 2] * n[i + 2]);
            if (len > 1e-30 && !Double.isNaN(len) && !Double.isInfinite(len)) {
                n[i] = (float) (n[i] / len);
                n[i + 1] = (float) (n[i + 1] / len);
                n[i + 2] = (float) (n[i + 2] / len);
            } else {
                n[i] = 0;
                n[i + 1] = 0;
                n[i + 2] = 1;
            }
        }
    }
}
