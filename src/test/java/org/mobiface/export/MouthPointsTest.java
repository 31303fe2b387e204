package org.mobiface.export;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;

/**
 * The mouth points measure exactly what the whole head measures, survive the file they are kept in
 * bit for bit, and a file that is not theirs (another key, cut short, garbage) reads as none.
 */
class MouthPointsTest {
    private static MorphMesh head;
    private static MorphMesh points;

    @BeforeAll
    static void make() {
        head = DefaultHead.generate();
        points = MouthPoints.of(head);
    }

    @Test
    void theMouthMeasuredOnThePointsIsTheMouthMeasuredOnTheHead() {
        List<String> names = new java.util.ArrayList<>();
        for (MorphTarget t : head.targets()) {
            names.add(t.name());
        }
        MouthOfModel onHead = new MouthOfModel(head);
        MouthOfModel onPoints = new MouthOfModel(points);
        Random rnd = new Random(15);
        double[] a = new double[2];
        double[] b = new double[2];
        for (int trial = 0; trial < 500; trial++) {
            float[] w = new float[names.size()];
            for (int i = 0; i < w.length; i++) {
                w[i] = rnd.nextInt(3) == 0 ? 0f : rnd.nextFloat() * (trial % 7 == 0 ? -1 : 1);
            }
            onHead.measure(names, w, a);
            onPoints.measure(names, w, b);
            assertEquals(a[0], b[0], 0.0, "open, trial " + trial);
            assertEquals(a[1], b[1], 0.0, "width, trial " + trial);
        }
        assertEquals(5, points.base().vertexCount());
        assertEquals(head.targets().size(), points.targets().size());
    }

    @Test
    void theFileKeepsEveryFloatAndRefusesWhatIsNotIt() throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        MouthPoints.write(points, "build 1", out);
        byte[] bytes = out.toByteArray();
        MorphMesh back = MouthPoints.read(new ByteArrayInputStream(bytes), "build 1");
        assertNotNull(back);
        assertArrayEquals(points.base().positionsView(), back.base().positionsView());
        assertArrayEquals(points.base().normalsView(), back.base().normalsView());
        for (int t = 0; t < points.targets().size(); t++) {
            MorphTarget x = points.targets().get(t);
            MorphTarget y = back.targets().get(t);
            assertEquals(x.name(), y.name());
            assertArrayEquals(x.verticesView(), y.verticesView());
            assertArrayEquals(x.positionDeltasView(), y.positionDeltasView());
            assertArrayEquals(x.normalDeltasView(), y.normalDeltasView());
        }
        assertEquals(points.featurePoints().keySet(), back.featurePoints().keySet());
        assertNull(MouthPoints.read(new ByteArrayInputStream(bytes), "build 2"));
        assertNull(
                MouthPoints.read(
                        new ByteArrayInputStream(Arrays.copyOf(bytes, bytes.length - 3)),
                        "build 1"));
        byte[] longer = Arrays.copyOf(bytes, bytes.length + 1);
        assertNull(MouthPoints.read(new ByteArrayInputStream(longer), "build 1"));
        byte[] garbage = new byte[bytes.length];
        new Random(1).nextBytes(garbage);
        assertNull(MouthPoints.read(new ByteArrayInputStream(garbage), "build 1"));
        byte[] badIndex = bytes.clone();
        // The last int is feature point 9.15's vertex: out of range reads as none.
        badIndex[badIndex.length - 1] = 9;
        assertNull(MouthPoints.read(new ByteArrayInputStream(badIndex), "build 1"));
    }
}
