package org.mobiface.core.mesh;

import java.util.Collections;
import java.util.List;

/**
 * Smooth vertex normals: each vertex gets the normalised sum of the (area-weighted, un-normalised)
 * cross products of the triangles around it, optionally averaged over weld groups (vertices that
 * are one surface point split only for texture coordinates). Parts that do not share vertices keep
 * a crease where they meet, which is what we want between skin and teeth, say. A vertex no triangle
 * uses (or whose sum is zero or not finite) gets +Z. The readers use it for meshes that come
 * without normals, the default head's generator for every pose.
 *
 * <p>The sums are in float, in triangle order: the shipped assets' normals are defined by exactly
 * this arithmetic. Stateless and thread-safe.
 */
public final class VertexNormals {
    private VertexNormals() {}

    /** Normals (3 per vertex) of the triangles of {@code parts} over {@code positions}. */
    public static float[] compute(float[] positions, List<MeshPart> parts) {
        float[] n = new float[positions.length];
        for (MeshPart p : parts) {
            accumulate(positions, p.indices(), n);
        }
        normalise(n);
        return n;
    }

    /** Normals of a flat triangle index list. */
    public static float[] compute(float[] positions, int[] indices) {
        return compute(positions, Collections.singletonList(indices), Collections.emptyList());
    }

    /**
     * Normals of triangle index lists, each weld group's vertices given their group's sum.
     *
     * @param out receives 3 per vertex (as long as {@code positions})
     */
    public static void compute(
            float[] positions, List<int[]> triangles, List<int[]> weldGroups, float[] out) {
        java.util.Arrays.fill(out, 0f);
        for (int[] idx : triangles) {
            accumulate(positions, idx, out);
        }
        for (int[] g : weldGroups) {
            float sx = 0;
            float sy = 0;
            float sz = 0;
            for (int v : g) {
                sx += out[3 * v];
                sy += out[3 * v + 1];
                sz += out[3 * v + 2];
            }
            for (int v : g) {
                out[3 * v] = sx;
                out[3 * v + 1] = sy;
                out[3 * v + 2] = sz;
            }
        }
        normalise(out);
    }

    private static float[] compute(float[] positions, List<int[]> triangles, List<int[]> welds) {
        float[] n = new float[positions.length];
        compute(positions, triangles, welds, n);
        return n;
    }

    /** Adds each triangle's cross product to its three corners. */
    private static void accumulate(float[] pos, int[] idx, float[] out) {
        for (int t = 0; t + 2 < idx.length; t += 3) {
            int a = 3 * idx[t];
            int b = 3 * idx[t + 1];
            int c = 3 * idx[t + 2];
            float ux = pos[b] - pos[a];
            float uy = pos[b + 1] - pos[a + 1];
            float uz = pos[b + 2] - pos[a + 2];
            float vx = pos[c] - pos[a];
            float vy = pos[c + 1] - pos[a + 1];
            float vz = pos[c + 2] - pos[a + 2];
            float nx = uy * vz - uz * vy;
            float ny = uz * vx - ux * vz;
            float nz = ux * vy - uy * vx;
            for (int k = 0; k < 3; k++) {
                int v = 3 * idx[t + k];
                out[v] += nx;
                out[v + 1] += ny;
                out[v + 2] += nz;
            }
        }
    }

    /**
     * The cross product (b - a) × (c - a) of triangle abc of {@code p} (3 floats per vertex), in
     * double: twice its area along its normal.
     */
    public static double[] cross(float[] p, int a, int b, int c) {
        double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1];
        double uz = p[3 * b + 2] - p[3 * a + 2];
        double vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1];
        double vz = p[3 * c + 2] - p[3 * a + 2];
        return new double[] {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
    }

    /** Scales every xyz triple to unit length; a zero or non-finite vector becomes +Z. */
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
