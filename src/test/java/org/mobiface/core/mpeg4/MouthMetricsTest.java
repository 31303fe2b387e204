package org.mobiface.core.mpeg4;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.mesh.MorphMesh;

class MouthMetricsTest {
    static MorphMesh head;

    @BeforeAll
    static void generate() {
        head = DefaultHead.generate();
    }

    @Test
    void neutralIsClosedAndOfUnitWidth() {
        float[] p = head.base().positions();
        assertEquals(0, MouthMetrics.open(head, p), 0);
        assertEquals(1, MouthMetrics.width(head, p), 1e-12);
    }

    @Test
    void openIsTheInnerLipGapOverMns() {
        float[] p = head.base().positions();
        int low = head.featurePoints().get("2.3").vertex();
        double mns = Fapu.of(head).mns0();
        p[3 * low + 1] -= (float) (mns / 2);
        assertEquals(0.5, MouthMetrics.open(head, p), 1e-5);
        p[3 * low + 1] += (float) mns; // lower lip above the upper: crossing
        assertTrue(MouthMetrics.open(head, p) < 0);
    }

    @Test
    void widthIsTheCornerDistanceOverMw() {
        float[] p = head.base().positions();
        int l = head.featurePoints().get("8.3").vertex();
        int r = head.featurePoints().get("8.4").vertex();
        double mw = Fapu.of(head).mw0();
        p[3 * l] += (float) (mw * 0.05);
        p[3 * r] -= (float) (mw * 0.05);
        assertEquals(1.1, MouthMetrics.width(head, p), 1e-5);
    }

    @Test
    void measuresEveryTargetAtWeightOne() {
        Map<String, MouthMetrics.Shape> all = MouthMetrics.measureAll(head);
        assertEquals(head.targets().size(), all.size());
        assertEquals(MouthMetrics.measure(head, "viseme2").open(), all.get("viseme2").open(), 0);
        assertTrue(all.get("viseme1").open() > all.get("viseme9").open(), "a opens more than i");
        assertTrue(
                all.get("blink").open() == 0 && all.get("blink").width() == 1,
                "blink leaves the mouth");
        assertThrows(IllegalArgumentException.class, () -> MouthMetrics.measure(head, "nope"));
    }
}
