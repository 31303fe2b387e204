package org.mobiface.core.mesh;

/**
 * Every pose's position of every vertex index, in double, a vertex's poses side by side: {@code
 * (vertex * count + pose) * 3}, pose 0 the neutral and pose t + 1 target t; and which poses move
 * each vertex ({@link #moved}). The simplifier's {@code loadPoses} fills it once; after that only
 * {@code collapseEdges} writes {@link #xyz}, where it places a vertex that no target moves (the
 * same new position in every pose, so {@link #moved} stays right); nothing writes {@link #moved}
 * after the constructor. Not thread-safe: one per simplification.
 */
final class PosePositions {
    final double[] xyz;

    /** Neutral + targets. */
    final int count;

    /** Longs per vertex in {@link #moved}: one bit per pose. */
    final int words;

    /**
     * By vertex index, {@link #words} longs: bit p (of word p / 64) is set where the vertex's
     * position in pose p differs from its neutral one, bit for bit (never for pose 0). In a pose
     * where none of its corners move, anything computed from a triangle's positions is what the
     * neutral gives.
     */
    final long[] moved;

    /** Takes {@code xyz} over and finds the poses that move each vertex. */
    PosePositions(double[] xyz, int count) {
        this.xyz = xyz;
        this.count = count;
        this.words = (count + 63) >>> 6;
        int nv = xyz.length / (3 * count);
        this.moved = new long[nv * words];
        for (int i = 0; i < nv; i++) {
            int o0 = i * count * 3;
            for (int p = 1; p < count; p++) {
                int o = o0 + p * 3;
                for (int k = 0; k < 3; k++) {
                    if (Double.doubleToRawLongBits(xyz[o + k])
                            != Double.doubleToRawLongBits(xyz[o0 + k])) {
                        moved[i * words + (p >>> 6)] |= 1L << p;
                    }
                }
            }
        }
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

    /** Whether vertex i's position in pose p differs from its neutral one ({@link #moved}). */
    boolean moves(int i, int p) {
        return (moved[i * words + (p >>> 6)] & (1L << p)) != 0;
    }

    /**
     * Whether any corner of (a, b, c) moves in pose p: if none does, the triangle is the neutral's.
     */
    boolean moves(int p, int a, int b, int c) {
        int w = p >>> 6;
        return ((moved[a * words + w] | moved[b * words + w] | moved[c * words + w]) & (1L << p))
                != 0;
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
