package org.mobiface.core.render;

import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.HeadBounds;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;

/**
 * The camera both renderers share: a perspective view from slightly above eye level, turned by a
 * yaw angle about the vertical axis (0 = frontal, about 30-40 degrees = a 3/4 view), framing the
 * model as a {@link Framing} says. Matrices are column-major {@code float[16]} as {@code
 * glLoadMatrixf} and {@code glUniformMatrix4fv} take them.
 *
 * <p>Assumes the model convention of the default head: +Y up, the face looking down +Z.
 *
 * <ul>
 *   <li><b>head</b> and <b>full</b> ({@link #FaceCamera(float[], double)}): look at the centre of a
 *       box from the distance that fits it, with a 12 % margin, in the viewport's height and width
 *       as seen at the yaw. Head uses the head a skinned avatar names ({@link
 *       MorphMesh#headBounds()}), else the neutral mesh's box, so targets that move vertices
 *       outside it (a wide-open jaw) can touch the margin; full adds every target at weight 1.
 *   <li><b>face</b> ({@link #of}): the face box (brows to chin from the default head's feature
 *       points 4.1-4.6 and 2.1) is aimed at and brought as close as the <i>head points</i> allow:
 *       every vertex within 1.5 face heights of the face's centre, neutral and in every target at
 *       weight 1, must stay inside the viewport with a {@link #FACE_MARGIN} border. The closest
 *       such distance is found by bisection (the constraint is monotone in the distance), the aim
 *       then slides across the view so the head sits in the middle of what is free. Solved once per
 *       viewport size. A model without those points (an imported avatar) is framed as a box on its
 *       head as {@link HeadBounds#of} finds it: the head joint, else the region its face targets
 *       move.
 * </ul>
 *
 * <p>Immutable and thread-safe (the per-size solution is an immutable value in a volatile field);
 * {@link #matrices} writes into caller-supplied arrays.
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

    /**
     * Face framing's vertical field of view: wider than the portrait lens, as a handset's front
     * camera at video-call distance sees a face, so the near face grows against the crown and the
     * neck behind it and brows to chin take at least half the screen with the whole head in view.
     */
    public static final double FACE_FIELD_OF_VIEW_DEGREES = 48.0;

    /** Face framing: border kept free around the head, as a share of the half viewport. */
    public static final double FACE_MARGIN = 0.02;

    /** Face framing: vertices this many face heights from the face's centre count as the head. */
    static final double HEAD_REACH = 1.5;

    private final double[] target = new double[3];
    private final double[] halfExtent = new double[3];
    private final double yawRadians;
    private final double radius;

    /** Face framing only: the head points (x, y, z each), else null. */
    private final float[] headPoints;

    /** Face framing only: the face box {minX, minY, minZ, maxX, maxY, maxZ}. */
    private final float[] faceBox;

    private volatile Solved solved;

    /** The face framing's solution for one viewport size. */
    private static final class Solved {
        final int width;
        final int height;
        final double[] target;
        final double distance;
        final double near;
        final double far;

        Solved(int width, int height, double[] target, double distance, double near, double far) {
            this.width = width;
            this.height = height;
            this.target = target;
            this.distance = distance;
            this.near = near;
            this.far = far;
        }
    }

    /**
     * @param bounds {minX, minY, minZ, maxX, maxY, maxZ}, as {@code Mesh.bounds()} returns
     * @param yawDegrees positive moves the camera towards the model's left (+X): its left cheek
     *     shows
     */
    public FaceCamera(float[] bounds, double yawDegrees) {
        this(checked(bounds), yawDegrees, null, null);
    }

    private static float[] checked(float[] bounds) {
        for (int k = 0; k < 3; k++) {
            if (!(bounds[k + 3] >= bounds[k])) {
                throw new IllegalArgumentException("empty or invalid bounds");
            }
        }
        return bounds;
    }

    private FaceCamera(float[] faceBox, float[] headPoints, double yawDegrees) {
        this(boundsOf(headPoints), yawDegrees, faceBox, headPoints);
    }

    private FaceCamera(float[] bounds, double yawDegrees, float[] faceBox, float[] headPoints) {
        for (int k = 0; k < 3; k++) {
            target[k] = 0.5 * (bounds[k] + bounds[k + 3]);
            halfExtent[k] = Math.max(1e-6, 0.5 * (bounds[k + 3] - bounds[k]));
        }
        this.yawRadians = Math.toRadians(yawDegrees);
        this.radius =
                Math.sqrt(
                        halfExtent[0] * halfExtent[0]
                                + halfExtent[1] * halfExtent[1]
                                + halfExtent[2] * halfExtent[2]);
        this.faceBox = faceBox;
        this.headPoints = headPoints;
    }

    /** The camera that frames a model as {@code framing} says (see the class comment). */
    public static FaceCamera of(MorphMesh model, Framing framing, double yawDegrees) {
        switch (framing) {
            case HEAD:
                float[] head = model.headBounds();
                return new FaceCamera(head != null ? head : model.base().bounds(), yawDegrees);
            case FULL:
                return new FaceCamera(boundsOf(posedPoints(model)), yawDegrees);
            default:
                float[] face = faceBox(model);
                if (face == null) {
                    // No brows and chin to frame on (an imported avatar): its head, as found.
                    return new FaceCamera(HeadBounds.of(model), yawDegrees);
                }
                float[] all = posedPoints(model);
                double cx = 0.5 * (face[0] + face[3]);
                double cy = 0.5 * (face[1] + face[4]);
                double cz = 0.5 * (face[2] + face[5]);
                double reach = HEAD_REACH * Math.max(face[4] - face[1], face[3] - face[0]);
                int n = 0;
                float[] near = new float[all.length];
                for (int i = 0; i < all.length; i += 3) {
                    double dx = all[i] - cx;
                    double dy = all[i + 1] - cy;
                    double dz = all[i + 2] - cz;
                    if (dx * dx + dy * dy + dz * dz <= reach * reach) {
                        System.arraycopy(all, i, near, n, 3);
                        n += 3;
                    }
                }
                return new FaceCamera(face, java.util.Arrays.copyOf(near, n), yawDegrees);
        }
    }

    /**
     * The face box of a model with the MPEG-4 brow points (4.1-4.6) and the chin (2.1): from the
     * chin to the highest brow point and across the outer brows, at the depth of those points; null
     * for a model without them.
     */
    static float[] faceBox(MorphMesh model) {
        float[] p = model.base().positionsView();
        java.util.Map<String, FeaturePoint> fp = model.featurePoints();
        String[] ids = {"4.1", "4.2", "4.3", "4.4", "4.5", "4.6", "2.1"};
        for (String id : ids) {
            if (!fp.containsKey(id)) {
                return null;
            }
        }
        float[] box = {
            Float.MAX_VALUE, Float.MAX_VALUE, Float.MAX_VALUE,
            -Float.MAX_VALUE, -Float.MAX_VALUE, -Float.MAX_VALUE
        };
        for (String id : ids) {
            grow(box, p, fp.get(id).vertex());
        }
        return box;
    }

    private static void grow(float[] box, float[] p, int v) {
        for (int k = 0; k < 3; k++) {
            box[k] = Math.min(box[k], p[3 * v + k]);
            box[k + 3] = Math.max(box[k + 3], p[3 * v + k]);
        }
    }

    /** The neutral positions, then every target's moved vertices at weight 1. */
    private static float[] posedPoints(MorphMesh model) {
        float[] base = model.base().positionsView();
        int n = base.length;
        for (MorphTarget t : model.targets()) {
            n += 3 * t.verticesView().length;
        }
        float[] out = java.util.Arrays.copyOf(base, n);
        int at = base.length;
        for (MorphTarget t : model.targets()) {
            int[] v = t.verticesView();
            float[] d = t.positionDeltasView();
            for (int i = 0; i < v.length; i++) {
                for (int k = 0; k < 3; k++) {
                    out[at++] = base[3 * v[i] + k] + d[3 * i + k];
                }
            }
        }
        return out;
    }

    private static float[] boundsOf(float[] points) {
        float[] box = {
            Float.MAX_VALUE, Float.MAX_VALUE, Float.MAX_VALUE,
            -Float.MAX_VALUE, -Float.MAX_VALUE, -Float.MAX_VALUE
        };
        for (int i = 0; i < points.length; i += 3) {
            for (int k = 0; k < 3; k++) {
                box[k] = Math.min(box[k], points[i + k]);
                box[k + 3] = Math.max(box[k + 3], points[i + k]);
            }
        }
        return box;
    }

    /** The vertical field of view of this framing. */
    public double fieldOfViewDegrees() {
        return headPoints != null ? FACE_FIELD_OF_VIEW_DEGREES : FIELD_OF_VIEW_DEGREES;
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
        double tanHalf = Math.tan(Math.toRadians(fieldOfViewDegrees()) / 2);
        double c = Math.cos(yawRadians);
        double s = Math.sin(yawRadians);
        if (headPoints != null) {
            Solved f = solved;
            if (f == null || f.width != width || f.height != height) {
                solved = f = solveFace(width, height);
            }
            double pitch = Math.toRadians(ELEVATION_DEGREES);
            double[] t = f.target;
            lookAt(
                    t[0] + f.distance * Math.cos(pitch) * s,
                    t[1] + f.distance * Math.sin(pitch),
                    t[2] + f.distance * Math.cos(pitch) * c,
                    t[0],
                    t[1],
                    t[2],
                    view,
                    normalMatrix);
            perspective(tanHalf, aspect, f.near, f.far, projection);
            return;
        }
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
     * The face framing for one viewport: the closest distance from the face box's centre, along the
     * view direction, at which the head points fit inside the viewport less its border, for some
     * aim slid across the view (right and up); then the aim in the middle of the free range.
     */
    private Solved solveFace(int width, int height) {
        double aspect = (double) width / Math.max(1, height);
        double tanHalf = Math.tan(Math.toRadians(FACE_FIELD_OF_VIEW_DEGREES) / 2);
        double pitch = Math.toRadians(ELEVATION_DEGREES);
        double c = Math.cos(yawRadians);
        double s = Math.sin(yawRadians);
        // back: from the aim towards the eye; right and up: the view's axes (as lookAt makes them)
        double[] back = {Math.cos(pitch) * s, Math.sin(pitch), Math.cos(pitch) * c};
        double[] right = {c, 0, -s};
        double[] up = {
            back[1] * right[2] - back[2] * right[1],
            back[2] * right[0] - back[0] * right[2],
            back[0] * right[1] - back[1] * right[0]
        };
        double[] centre = new double[3];
        for (int k = 0; k < 3; k++) {
            centre[k] = 0.5 * (faceBox[k] + faceBox[k + 3]);
        }
        int n = headPoints.length / 3;
        double[] px = new double[n];
        double[] py = new double[n];
        double[] pz = new double[n];
        double nearest = 0;
        for (int i = 0; i < n; i++) {
            double rx = headPoints[3 * i] - centre[0];
            double ry = headPoints[3 * i + 1] - centre[1];
            double rz = headPoints[3 * i + 2] - centre[2];
            px[i] = rx * right[0] + ry * right[1] + rz * right[2];
            py[i] = rx * up[0] + ry * up[1] + rz * up[2];
            pz[i] = rx * back[0] + ry * back[1] + rz * back[2];
            nearest = Math.max(nearest, pz[i]);
        }
        double kx = (1 - FACE_MARGIN) * tanHalf * aspect;
        double ky = (1 - FACE_MARGIN) * tanHalf;
        double lo = nearest;
        double hi = nearest + 10 * Math.max(1e-3, radius) / tanHalf;
        double[] shift = new double[2];
        for (int iter = 0; iter < 60; iter++) {
            double d = 0.5 * (lo + hi);
            if (fits(d, px, py, pz, kx, ky, shift)) {
                hi = d;
            } else {
                lo = d;
            }
        }
        fits(hi, px, py, pz, kx, ky, shift);
        double[] aim = new double[3];
        for (int k = 0; k < 3; k++) {
            aim[k] = centre[k] + shift[0] * right[k] + shift[1] * up[k];
        }
        double far = hi + 2 * radius;
        double near = Math.max(hi * 0.05, (hi - nearest) * 0.5);
        return new Solved(width, height, aim, hi, near, far);
    }

    /**
     * Whether every head point fits at distance d for some aim shifted by (sx, sy) across the view:
     * a point at depth z = d − pz projects inside when |p − shift| ≤ k·z on each axis, an interval
     * of shifts per point; the intersection, if not empty, gives shift its middle.
     */
    private static boolean fits(
            double d, double[] px, double[] py, double[] pz, double kx, double ky, double[] shift) {
        double xLo = -Double.MAX_VALUE;
        double xHi = Double.MAX_VALUE;
        double yLo = -Double.MAX_VALUE;
        double yHi = Double.MAX_VALUE;
        for (int i = 0; i < px.length; i++) {
            double z = d - pz[i];
            if (z <= 0) {
                return false;
            }
            xLo = Math.max(xLo, px[i] - kx * z);
            xHi = Math.min(xHi, px[i] + kx * z);
            yLo = Math.max(yLo, py[i] - ky * z);
            yHi = Math.min(yHi, py[i] + ky * z);
        }
        if (xLo > xHi || yLo > yHi) {
            return false;
        }
        shift[0] = 0.5 * (xLo + xHi);
        shift[1] = 0.5 * (yLo + yHi);
        return true;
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
