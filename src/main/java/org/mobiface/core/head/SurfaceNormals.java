package org.mobiface.core.head;

import java.util.List;

/**
 * Smooth vertex normals: the area-weighted sum of the normals of the triangles around each vertex,
 * then averaged over weld groups (vertices that are one surface point split only for texture
 * coordinates). Parts that do not share vertices keep a crease where they meet, which is what we
 * want between skin and teeth, say. Stateless and thread-safe.
 */
final class SurfaceNormals {
    private SurfaceNormals() {}

    static void compute(float[] pos, List<int[]> triangles, List<int[]> weldGroups, float[] out) {
        java.util.Arrays.fill(out, 0f);
        for (int[] idx : triangles) {
            for (int t = 0; t < idx.length; t += 3) {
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
        for (int v = 0; v < out.length; v += 3) {
            double len =
                    StrictMath.sqrt(
                            out[v] * out[v] + out[v + 1] * out[v + 1] + out[v + 2] * out[v + 2]);
            if (len > 0) {
                out[v] /= len;
                out[v + 1] /= len;
                out[v + 2] /= len;
            } else {
                out[v + 1] = 1; // an unused vertex: any unit vector
            }
        }
    }
}
