package org.mobiface.core.mesh;

/**
 * Every pose's position of every vertex index, in double, a vertex's poses side by side: {@code
 * (vertex * count + pose) * 3}, pose 0 the neutral and pose t + 1 target t. The simplifier's {@code
 * loadPoses} fills it once; every later stage only reads it (nothing writes {@link #xyz} after
 * that). Thread-safe once filled.
 */
final class PosePositions {
    final double[] xyz;

    /** Neutral + targets. */
    final int count;

    PosePositions(double[] xyz, int count) {
        this.xyz = xyz;
        this.count = count;
    }

    double x(int p, int i) {
        return xyz[(i * count + p) * 3];
    }

    double y(int p, int i) {
        return xyz[(i * count + p) * 3 + 1];
    }

    double z(int p, int i) {
        return xyz[(i * count + p) * 3 + 2];
    }

    /** Writes the unit normal of (a, b, c) in pose p into n and returns |cross|, or 0. */
    double normal(int p, int a, int b, int c, double[] n) {
        int ia = (a * count + p) * 3, ib = (b * count + p) * 3, ic = (c * count + p) * 3;
        double[] pos = xyz;
        double ux = pos[ib] - pos[ia], uy = pos[ib + 1] - pos[ia + 1];
        double uz = pos[ib + 2] - pos[ia + 2];
        double vx = pos[ic] - pos[ia], vy = pos[ic + 1] - pos[ia + 1];
        double vz = pos[ic + 2] - pos[ia + 2];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
        if (len == 0) {
            return 0;
        }
        n[0] = nx / len;
        n[1] = ny / len;
        n[2] = nz / len;
        return len;
    }
}
