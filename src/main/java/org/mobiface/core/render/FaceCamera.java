package org.mobiface.core.render;

/**
 * The camera both renderers share: a perspective view that frames a model from its bounding box,
 * from slightly above eye level, turned by a yaw angle about the vertical axis through the box
 * centre (0 = frontal, about 30-40 degrees = a 3/4 view). Matrices are column-major {@code
 * float[16]} as {@code glLoadMatrixf} and {@code glUniformMatrix4fv} take them.
 *
 * <p>Assumes the model convention of the default head: +Y up, the face looking down +Z. Framing
 * uses the whole box, so a model with shoulders is framed with its shoulders; the box is taken from
 * the neutral mesh, and targets that move vertices outside it may be cut at the margin.
 *
 * <p>Immutable and thread-safe; {@link #matrices} writes into caller-supplied arrays.
 */
public final class FaceCamera {
    /**
     * Vertical field of view: a moderate telephoto, as portraits are shot, keeps the nose small.
     */
    public static final double FIELD_OF_VIEW_DEGREES = 28.0;

    /** How far above the box centre the eye sits, as an elevation angle. */
    public static final double ELEVATION_DEGREES = 8.0;

    /** Space left around the box, as a factor on its half extents. */
    public static final double MARGIN = 1.12;

    private final double[] target = new double[3];
    private final double[] halfExtent = new double[3];
    private final double yawRadians;
    private final double radius;

    /**
     * @param bounds {minX, minY, minZ, maxX, maxY, maxZ}, as {@code Mesh.bounds()} returns
     * @param yawDegrees positive moves the camera towards the model's left (+X): its left cheek
     *     shows
     */
    public FaceCamera(float[] bounds, double yawDegrees) {
        for (int k = 0; k < 3; k++) {
            if (!(bounds[k + 3] >= bounds[k])) {
                throw new IllegalArgumentException("empty or invalid bounds");
            }
            target[k] = 0.5 * (bounds[k] + bounds[k + 3]);
            halfExtent[k] = Math.max(1e-6, 0.5 * (bounds[k + 3] - bounds[k]));
        }
        this.yawRadians = Math.toRadians(yawDegrees);
        this.radius =
                Math.sqrt(
                        halfExtent[0] * halfExtent[0]
                                + halfExtent[1] * halfExtent[1]
                                + halfExtent[2] * halfExtent[2]);
    }

    public double yawDegrees() {
        return Math.toDegrees(yawRadians);
    }

    /**
     * Writes the projection and view matrices for a viewport, and the view's rotation as the normal
     * matrix (the model matrix is the identity and the view is rigid, so no inverse transpose).
     *
     * @param projection 16 floats, column-major
     * @param view 16 floats, column-major (the model-view: the model sits at the origin of world)
     * @param normalMatrix 9 floats, column-major
     */
    public void matrices(
            int width, int height, float[] projection, float[] view, float[] normalMatrix) {
        double aspect = (double) width / Math.max(1, height);
        double tanHalf = Math.tan(Math.toRadians(FIELD_OF_VIEW_DEGREES) / 2);
        double c = Math.cos(yawRadians);
        double s = Math.sin(yawRadians);
        // The box as seen turned by the yaw: its half width across the view and half depth along
        // it.
        double across = Math.abs(halfExtent[0] * c) + Math.abs(halfExtent[2] * s);
        double depth = Math.abs(halfExtent[0] * s) + Math.abs(halfExtent[2] * c);
        double fitHeight = halfExtent[1] * MARGIN / tanHalf;
        double fitWidth = across * MARGIN / (tanHalf * aspect);
        double distance = depth + Math.max(fitHeight, fitWidth);

        double pitch = Math.toRadians(ELEVATION_DEGREES);
        double ex = target[0] + distance * Math.cos(pitch) * s;
        double ey = target[1] + distance * Math.sin(pitch);
        double ez = target[2] + distance * Math.cos(pitch) * c;
        lookAt(ex, ey, ez, target[0], target[1], target[2], view, normalMatrix);

        double near = Math.max(distance * 0.05, distance - 2 * radius);
        double far = distance + 2 * radius;
        perspective(tanHalf, aspect, near, far, projection);
    }

    /**
     * Where a model-space point lands in a frame of the given size, as pixel coordinates of the
     * read-back image (x to the right, y down from the top row, pixel centres at +0.5), through the
     * same matrices the renderers use. For tests and measurements that look at a feature in a
     * rendered frame (the mouth box around feature points 2.2 and 2.3, say); allocates a few small
     * arrays per call, so it is not for the per-frame path.
     *
     * @param out receives {x, y}; NaN for a point behind the eye
     */
    public void project(double x, double y, double z, int width, int height, double[] out) {
        float[] p = new float[16];
        float[] v = new float[16];
        matrices(width, height, p, v, new float[9]);
        double[] eye = new double[4];
        for (int row = 0; row < 4; row++) {
            eye[row] = v[row] * x + v[4 + row] * y + v[8 + row] * z + v[12 + row];
        }
        double[] clip = new double[4];
        for (int row = 0; row < 4; row++) {
            clip[row] =
                    p[row] * eye[0]
                            + p[4 + row] * eye[1]
                            + p[8 + row] * eye[2]
                            + p[12 + row] * eye[3];
        }
        if (!(clip[3] > 0)) {
            out[0] = Double.NaN;
            out[1] = Double.NaN;
            return;
        }
        out[0] = (clip[0] / clip[3] + 1) * 0.5 * width;
        out[1] = (1 - clip[1] / clip[3]) * 0.5 * height;
    }

    /**
     * For fixed-function ES 1.x: moves the view's translation onto the projection (projection :=
     * projection · T(view's translation)) and leaves the view its rotation alone. Clip coordinates
     * are unchanged, and for directional light without a local viewer so is the lighting; but
     * normals stay unit length where the model-view has no translation (JOGL's fixed-function
     * emulation normalizes the normal as a 4-vector after the inverse-transposed model-view). Both
     * hosts' ES 1.1 renderers load these matrices.
     */
    public static void moveTranslationToProjection(float[] projection, float[] view) {
        float tx = view[12];
        float ty = view[13];
        float tz = view[14];
        for (int row = 0; row < 4; row++) {
            projection[12 + row] +=
                    projection[row] * tx + projection[4 + row] * ty + projection[8 + row] * tz;
        }
        view[12] = 0f;
        view[13] = 0f;
        view[14] = 0f;
    }

    private static void perspective(
            double tanHalf, double aspect, double near, double far, float[] m) {
        java.util.Arrays.fill(m, 0f);
        m[0] = (float) (1 / (tanHalf * aspect));
        m[5] = (float) (1 / tanHalf);
        m[10] = (float) ((far + near) / (near - far));
        m[11] = -1f;
        m[14] = (float) (2 * far * near / (near - far));
    }

    private static void lookAt(
            double ex,
            double ey,
            double ez,
            double tx,
            double ty,
            double tz,
            float[] m,
            float[] normalMatrix) {
        // Forward f, right r = f × up, true up u = r × f; the view's rows are r, u, -f.
        double fx = tx - ex;
        double fy = ty - ey;
        double fz = tz - ez;
        double fl = Math.sqrt(fx * fx + fy * fy + fz * fz);
        fx /= fl;
        fy /= fl;
        fz /= fl;
        double rx = -fz;
        double ry = 0;
        double rz = fx;
        double rl = Math.sqrt(rx * rx + rz * rz);
        rx /= rl;
        rz /= rl;
        double ux = ry * fz - rz * fy;
        double uy = rz * fx - rx * fz;
        double uz = rx * fy - ry * fx;
        double[] rows = {rx, ry, rz, ux, uy, uz, -fx, -fy, -fz};
        java.util.Arrays.fill(m, 0f);
        for (int row = 0; row < 3; row++) {
            for (int col = 0; col < 3; col++) {
                m[col * 4 + row] = (float) rows[row * 3 + col];
                normalMatrix[col * 3 + row] = (float) rows[row * 3 + col];
            }
            m[12 + row] =
                    (float) -(rows[row * 3] * ex + rows[row * 3 + 1] * ey + rows[row * 3 + 2] * ez);
        }
        m[15] = 1f;
    }
}
