package org.mobiface.core.head;

import org.mobiface.core.mesh.MeshPart;

/**
 * Whether a point is inside a surface by the parity of a ray's crossings with it (Möller-Trumbore
 * ray-triangle test). The ray leaves backwards and a little askew (-0.0131, 0.0217, -1), so it
 * rarely grazes an edge of a head's regular grid and leaves through the back of the head, away from
 * the openings at the mouth and the eyes; a surface with a hole where the ray leaves would answer
 * wrongly. Stateless and thread-safe.
 */
final class InsideTest {
    private static final double DX = -0.0131, DY = 0.0217, DZ = -1;

    private InsideTest() {}

    /** True when vertex v of {@code pos} is inside the surface of {@code part}'s triangles. */
    static boolean inside(float[] pos, MeshPart part, int v) {
        double ox = pos[3 * v], oy = pos[3 * v + 1], oz = pos[3 * v + 2];
        int hits = 0;
        for (int t = 0; t < part.triangleCount(); t++) {
            int i = part.index(3 * t), j = part.index(3 * t + 1), k = part.index(3 * t + 2);
            if (i == v || j == v || k == v) {
                continue;
            }
            double e1x = pos[3 * j] - pos[3 * i], e1y = pos[3 * j + 1] - pos[3 * i + 1];
            double e1z = pos[3 * j + 2] - pos[3 * i + 2];
            double e2x = pos[3 * k] - pos[3 * i], e2y = pos[3 * k + 1] - pos[3 * i + 1];
            double e2z = pos[3 * k + 2] - pos[3 * i + 2];
            double px = DY * e2z - DZ * e2y, py = DZ * e2x - DX * e2z, pz = DX * e2y - DY * e2x;
            double det = e1x * px + e1y * py + e1z * pz;
            if (Math.abs(det) < 1e-20) {
                continue;
            }
            double inv = 1 / det;
            double tx = ox - pos[3 * i], ty = oy - pos[3 * i + 1], tz = oz - pos[3 * i + 2];
            double u = (tx * px + ty * py + tz * pz) * inv;
            if (u < 0 || u > 1) {
                continue;
            }
            double qx = ty * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - ty * e1x;
            double w = (DX * qx + DY * qy + DZ * qz) * inv;
            if (w < 0 || u + w > 1) {
                continue;
            }
            if ((e2x * qx + e2y * qy + e2z * qz) * inv > 0) {
                hits++;
            }
        }
        return hits % 2 == 1;
    }
}
