package org.mobiface.export.gltf;

/**
 * A glTF node transform as a column-major 4x4 matrix of doubles, with the matrix for normals (the
 * inverse transpose of the linear part). Package-private; immutable.
 */
final class Transform {
    static final Transform IDENTITY =
            new Transform(new double[] {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});

    /** Column-major, as glTF writes {@code node.matrix}. */
    final double[] m;

    Transform(double[] m) {
        this.m = m;
    }

    /** T * R * S, the order glTF composes a node's translation, rotation and scale in. */
    static Transform trs(double[] t, double[] q, double[] s) {
        double x = q[0], y = q[1], z = q[2], w = q[3];
        double[] r = {
            1 - 2 * (y * y + z * z),
            2 * (x * y + z * w),
            2 * (x * z - y * w),
            0,
            2 * (x * y - z * w),
            1 - 2 * (x * x + z * z),
            2 * (y * z + x * w),
            0,
            2 * (x * z + y * w),
            2 * (y * z - x * w),
            1 - 2 * (x * x + y * y),
            0,
            0,
            0,
            0,
            1
        };
        double[] out = new double[16];
        for (int c = 0; c < 3; c++) {
            for (int row = 0; row < 3; row++) {
                out[4 * c + row] = r[4 * c + row] * s[c];
            }
        }
        out[12] = t[0];
        out[13] = t[1];
        out[14] = t[2];
        out[15] = 1;
        return new Transform(out);
    }

    Transform times(Transform o) {
        double[] r = new double[16];
        for (int c = 0; c < 4; c++) {
            for (int row = 0; row < 4; row++) {
                double sum = 0;
                for (int k = 0; k < 4; k++) {
                    sum += m[4 * k + row] * o.m[4 * c + k];
                }
                r[4 * c + row] = sum;
            }
        }
        return new Transform(r);
    }

    boolean isIdentity() {
        for (int i = 0; i < 16; i++) {
            if (m[i] != IDENTITY.m[i]) {
                return false;
            }
        }
        return true;
    }

    /** Determinant of the linear 3x3 part: negative means the transform mirrors. */
    double determinant() {
        return m[0] * (m[5] * m[10] - m[9] * m[6])
                - m[4] * (m[1] * m[10] - m[9] * m[2])
                + m[8] * (m[1] * m[6] - m[5] * m[2]);
    }

    boolean isFinite() {
        for (double d : m) {
            if (Double.isNaN(d) || Double.isInfinite(d)) {
                return false;
            }
        }
        return true;
    }

    /** Applies the full transform to points (translation included), in place. */
    void points(float[] p) {
        for (int i = 0; i + 2 < p.length; i += 3) {
            double x = p[i], y = p[i + 1], z = p[i + 2];
            p[i] = (float) (m[0] * x + m[4] * y + m[8] * z + m[12]);
            p[i + 1] = (float) (m[1] * x + m[5] * y + m[9] * z + m[13]);
            p[i + 2] = (float) (m[2] * x + m[6] * y + m[10] * z + m[14]);
        }
    }

    /** Applies the linear part only (for position deltas), in place. */
    void vectors(float[] p) {
        for (int i = 0; i + 2 < p.length; i += 3) {
            double x = p[i], y = p[i + 1], z = p[i + 2];
            p[i] = (float) (m[0] * x + m[4] * y + m[8] * z);
            p[i + 1] = (float) (m[1] * x + m[5] * y + m[9] * z);
            p[i + 2] = (float) (m[2] * x + m[6] * y + m[10] * z);
        }
    }

    /**
     * Applies the inverse transpose of the linear part (for normals and their deltas), in place.
     */
    void normals(float[] n) {
        double det = determinant();
        // Cofactor matrix / det = inverse transpose.
        double a = m[0], b = m[4], c = m[8];
        double d = m[1], e = m[5], f = m[9];
        double g = m[2], h = m[6], k = m[10];
        double[] it = {
            (e * k - f * h) / det, -(d * k - f * g) / det, (d * h - e * g) / det,
            -(b * k - c * h) / det, (a * k - c * g) / det, -(a * h - b * g) / det,
            (b * f - c * e) / det, -(a * f - c * d) / det, (a * e - b * d) / det
        };
        for (int i = 0; i + 2 < n.length; i += 3) {
            double x = n[i], y = n[i + 1], z = n[i + 2];
            n[i] = (float) (it[0] * x + it[1] * y + it[2] * z);
            n[i + 1] = (float) (it[3] * x + it[4] * y + it[5] * z);
            n[i + 2] = (float) (it[6] * x + it[7] * y + it[8] * z);
        }
    }

    /**
     * Normal deltas of morph targets: the inverse transpose as for normals, times the transform's
     * mean scale, so a delta keeps the size it had against a unit normal. Base normals are
     * renormalised after {@link #normals}; deltas cannot be, and a quantised mesh's dequantising
     * scale (gltfpack's 1e-5) would otherwise blow them up by its inverse. Exact for rotations with
     * uniform scale, an approximation under shear or non-uniform scale.
     */
    void normalDeltas(float[] n) {
        normals(n);
        double s = Math.cbrt(Math.abs(determinant()));
        for (int i = 0; i < n.length; i++) {
            n[i] = (float) (n[i] * s);
        }
    }
}
