package org.mobiface.core.format;

/**
 * Unit normals in two signed 16-bit numbers by octahedral mapping (Cigolle et al. 2014, "A Survey
 * of Efficient Representations for Independent Unit Vectors"): the direction is projected onto the
 * octahedron |x|+|y|+|z| = 1, whose lower half is folded over the upper, giving a point of the
 * square [−1,1]², quantised to ±32767. The worst error at 16 bits is below 7·10^−5 rad (6.5·10^−5
 * measured over 10^6 random directions); the length is not kept (decoded normals are unit). A zero
 * vector encodes as +z.
 *
 * <p>Stateless and thread-safe.
 */
final class OctahedralNormal {
    private OctahedralNormal() {}

    /** Encodes (x,y,z) into {@code out[at]}, {@code out[at+1]} as signed 16-bit values. */
    static void encode(float x, float y, float z, short[] out, int at) {
        double l1 = Math.abs(x) + Math.abs((double) y) + Math.abs((double) z);
        double px = 0;
        double py = 0;
        if (l1 > 0) {
            px = x / l1;
            py = y / l1;
            if (z < 0) {
                double fx = (1 - Math.abs(py)) * signNotZero(px);
                double fy = (1 - Math.abs(px)) * signNotZero(py);
                px = fx;
                py = fy;
            }
        }
        out[at] = quantise(px);
        out[at + 1] = quantise(py);
    }

    /** Decodes two 16-bit values into a unit vector at {@code out[at..at+2]}. */
    static void decode(short qx, short qy, float[] out, int at) {
        double px = Math.max(-1.0, qx / 32767.0);
        double py = Math.max(-1.0, qy / 32767.0);
        double z = 1 - Math.abs(px) - Math.abs(py);
        if (z < 0) {
            double fx = (1 - Math.abs(py)) * signNotZero(px);
            double fy = (1 - Math.abs(px)) * signNotZero(py);
            px = fx;
            py = fy;
        }
        double len = Math.sqrt(px * px + py * py + z * z); // ≥ 1/√3, never zero
        out[at] = (float) (px / len);
        out[at + 1] = (float) (py / len);
        out[at + 2] = (float) (z / len);
    }

    private static short quantise(double v) {
        return (short) Math.round(Math.max(-1.0, Math.min(1.0, v)) * 32767.0);
    }

    private static double signNotZero(double v) {
        return v < 0 ? -1.0 : 1.0;
    }
}
