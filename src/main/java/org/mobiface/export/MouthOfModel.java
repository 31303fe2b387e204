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
 * <p>Only the four lip points the metrics read (2.2, 2.3, 8.3, 8.4) are blended each frame ({@link
 * FloatBlender#ofVertices}): a frame costs a few multiply-adds per target instead of a blend of the
 * whole mesh, with the same sums and the same skip of tiny weights as the renderer's blend. The
 * other vertices keep their neutral positions, which the metrics never read. Not thread-safe
 * (scratch arrays).
 */
public final class MouthOfModel implements TimelineWriter.MouthProbe {
    private static final String[] LIP_POINTS = {"2.2", "2.3", "8.3", "8.4"};

    private final MorphMesh model;
    private final FloatBlender lips;
    private final float[] positions;
    private final float[] modelWeights;
    private TargetBinding binding;
    private List<String> boundNames;

    public MouthOfModel(MorphMesh model) {
        this.model = model;
        int[] vertices = new int[LIP_POINTS.length];
        for (int p = 0; p < LIP_POINTS.length; p++) {
            FeaturePoint fp = model.featurePoints().get(LIP_POINTS[p]);
            if (fp == null) {
                throw new IllegalArgumentException("model has no feature point " + LIP_POINTS[p]);
            }
            vertices[p] = fp.vertex();
        }
        this.lips = FloatBlender.ofVertices(model, vertices);
        this.positions = new float[3 * model.base().vertexCount()];
        this.modelWeights = new float[model.targets().size()];
    }

    @Override
    public void measure(List<String> targetNames, float[] weights, double[] openWidth) {
        if (binding == null || !targetNames.equals(boundNames)) {
            binding = new TargetBinding(targetNames, model);
            boundNames = targetNames;
        }
        binding.apply(weights, modelWeights);
        lips.blend(modelWeights, positions, null);
        openWidth[0] = MouthMetrics.open(model, positions);
        openWidth[1] = MouthMetrics.width(model, positions);
    }
}
