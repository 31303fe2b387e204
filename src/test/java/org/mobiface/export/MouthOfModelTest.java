package org.mobiface.export;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.mesh.FloatBlender;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mpeg4.MouthMetrics;

class MouthOfModelTest {
    @Test
    void blendingOnlyTheLipPointsMeasuresWhatTheWholeBlendedMeshMeasures() {
        MorphMesh head = DefaultHead.generate();
        List<String> names = new ArrayList<>();
        for (MorphTarget t : head.targets()) {
            names.add(t.name());
        }
        MouthOfModel probe = new MouthOfModel(head);
        FloatBlender blender = new FloatBlender(head);
        float[] positions = new float[head.base().vertexCount() * 3];
        Random random = new Random(11);
        double[] measured = new double[2];
        for (int trial = 0; trial < 50; trial++) {
            float[] w = new float[names.size()];
            for (int i = 0; i < w.length; i++) {
                w[i] = random.nextFloat() < 0.2f ? random.nextFloat() : 0f;
            }
            probe.measure(names, w, measured);
            blender.blend(w, positions, null);
            assertEquals(MouthMetrics.open(head, positions), measured[0], 1e-5);
            assertEquals(MouthMetrics.width(head, positions), measured[1], 1e-5);
        }
    }
}
