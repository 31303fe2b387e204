package org.mobiface.export;

import java.util.List;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.FloatBlender;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mpeg4.MouthMetrics;
import org.mobiface.core.rig.TargetBinding;

/**
 * Measures a timeline frame's mouth on a real face: the frame's weights are routed to the model's
 * targets ({@link TargetBinding}), the model is blended by the core's {@link FloatBlender} and
 * {@link MouthMetrics} reads the inner-lip distance over MNS0 and the lip-corner distance over MW0
 * at the MPEG-4 feature points. So lip sync can be checked by measurement, not by eye.
 *
 * <p>Only the four lip points the metrics read (2.2, 2.3, 8.3, 8.4), plus any further feature
 * points and vertices a caller asks for, are blended each frame ({@link FloatBlender#ofVertices}):
 * a frame costs a few multiply-adds per target instead of a blend of the whole mesh, with the same
 * sums and the same skip of tiny weights as the renderer's blend. The other vertices keep their
 * neutral positions, which the metrics never read. Not thread-safe (scratch arrays).
 */
public final class MouthOfModel implements TimelineWriter.MouthProbe {
    private static final String[] LIP_POINTS = {"2.2", "2.3", "8.3", "8.4"};

    private final MorphMesh model;
    private final String[] points;
    private final int[] vertices;
    private final int extra;
    private final FloatBlender lips;
    private final float[] positions;
    private final float[] modelWeights;
    private TargetBinding binding;
    private List<String> boundNames;

    /**
     * @param morePoints feature points to blend beside the four lip points (e.g. {@code 9.10})
     * @throws IllegalArgumentException if the model lacks one of the points
     */
    public MouthOfModel(MorphMesh model, String... morePoints) {
        this(model, new int[0], morePoints);
    }

    /**
     * @param moreVertices further vertices to blend (read them with {@link #nearest})
     * @param morePoints feature points to blend beside the four lip points (e.g. {@code 9.10})
     * @throws IllegalArgumentException if the model lacks one of the points
     */
    public MouthOfModel(MorphMesh model, int[] moreVertices, String... morePoints) {
        this.model = model;
        this.points = new String[LIP_POINTS.length + morePoints.length];
        System.arraycopy(LIP_POINTS, 0, points, 0, LIP_POINTS.length);
        System.arraycopy(morePoints, 0, points, LIP_POINTS.length, morePoints.length);
        this.vertices = new int[points.length + moreVertices.length];
        for (int p = 0; p < points.length; p++) {
            FeaturePoint fp = model.featurePoints().get(points[p]);
            if (fp == null) {
                throw new IllegalArgumentException("model has no feature point " + points[p]);
            }
            vertices[p] = fp.vertex();
        }
        System.arraycopy(moreVertices, 0, vertices, points.length, moreVertices.length);
        this.extra = moreVertices.length;
        this.lips = FloatBlender.ofVertices(model, vertices);
        this.positions = new float[3 * model.base().vertexCount()];
        this.modelWeights = new float[model.targets().size()];
    }

    @Override
    public void measure(List<String> targetNames, float[] weights, double[] openWidth) {
        pose(targetNames, weights);
        openWidth[0] = MouthMetrics.open(model, positions);
        openWidth[1] = MouthMetrics.width(model, positions);
    }

    /** Blends the probed points for an animation frame; read them with {@link #distance}. */
    public void pose(List<String> targetNames, float[] weights) {
        if (binding == null || !targetNames.equals(boundNames)) {
            binding = new TargetBinding(targetNames, model);
            boundNames = targetNames;
        }
        binding.apply(weights, modelWeights);
        lips.blend(modelWeights, positions, null);
    }

    /** Mouth opening of the last {@link #pose} (see {@link MouthMetrics#open}). */
    public double open() {
        return MouthMetrics.open(model, positions);
    }

    /** Distance in model units (metres) between two probed feature points in the last pose. */
    public double distance(String a, String b) {
        int i = 3 * vertex(a);
        int j = 3 * vertex(b);
        double dx = positions[i] - positions[j];
        double dy = positions[i + 1] - positions[j + 1];
        double dz = positions[i + 2] - positions[j + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /**
     * Distance in metres from the feature point to the nearest of the extra vertices given to the
     * constructor, in the last pose (infinity if there are none).
     */
    public double nearest(String point) {
        int j = 3 * vertex(point);
        double best = Double.POSITIVE_INFINITY;
        for (int p = vertices.length - extra; p < vertices.length; p++) {
            int i = 3 * vertices[p];
            double dx = positions[i] - positions[j];
            double dy = positions[i + 1] - positions[j + 1];
            double dz = positions[i + 2] - positions[j + 2];
            best = Math.min(best, dx * dx + dy * dy + dz * dz);
        }
        return Math.sqrt(best);
    }

    /** Position of a probed feature point in the last pose, one axis (0 x, 1 y, 2 z). */
    public double coordinate(String point, int axis) {
        return positions[3 * vertex(point) + axis];
    }

    private int vertex(String id) {
        for (int p = 0; p < points.length; p++) {
            if (points[p].equals(id)) {
                return vertices[p];
            }
        }
        throw new IllegalArgumentException("feature point " + id + " is not probed");
    }
}
