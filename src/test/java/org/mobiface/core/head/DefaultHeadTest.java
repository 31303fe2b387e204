package org.mobiface.core.head;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.TextureImage;
import org.mobiface.core.mpeg4.Fapu;
import org.mobiface.core.mpeg4.MouthMetrics;

class DefaultHeadTest {
    static final String[] TARGETS = {
        "neutral",
        "viseme1",
        "viseme2",
        "viseme3",
        "viseme4",
        "viseme5",
        "viseme6",
        "viseme7",
        "viseme8",
        "viseme9",
        "viseme10",
        "viseme11",
        "viseme12",
        "viseme13",
        "viseme14",
        "viseme15",
        "viseme16",
        "anger",
        "disgust",
        "joy",
        "fear",
        "surprise",
        "sadness",
        "blink",
        "blinkLeft",
        "blinkRight",
        "angerClosed",
        "disgustClosed",
        "fearClosed",
        "surpriseClosed"
    };

    static MorphMesh head;
    static boolean[] skin;

    @BeforeAll
    static void generate() {
        head = DefaultHead.generate();
        skin = skinMask();
    }

    static float[] posed(String target, double w) {
        float[] p = head.base().positions();
        MorphTarget t = head.target(target);
        int[] v = t.verticesView();
        float[] d = t.positionDeltasView();
        for (int i = 0; i < v.length; i++) {
            for (int k = 0; k < 3; k++) {
                p[3 * v[i] + k] += (float) (w * d[3 * i + k]);
            }
        }
        return p;
    }

    @Test
    void triangleCountIsInTheMasterMeshRange() {
        int n = head.base().triangleCount();
        assertTrue(n >= 5000 && n <= 20000, "triangles " + n);
    }

    @Test
    void everyTargetNameIsPresent() {
        for (String t : TARGETS) {
            assertNotNull(head.target(t), t);
        }
        assertEquals(0, head.target("neutral").size(), "neutral is the base");
    }

    @Test
    void isAboutTwentyThreeCentimetresTallFacingPlusZ() {
        float[] p = head.base().positionsView();
        int chin = head.featurePoints().get("2.1").vertex();
        float top = head.base().bounds()[4];
        double height = top - p[3 * chin + 1];
        assertTrue(height > 0.21 && height < 0.25, "chin to crown " + height);
        int nose = head.featurePoints().get("9.3").vertex();
        assertEquals(head.base().bounds()[5], p[3 * nose + 2], 0.002, "nose tip is the front");
        assertEquals(0, p[3 * nose], 1e-6, "nose tip on the midline");
    }

    @Test
    void hasThePartsAndMaterialsOfAHead() {
        List<String> parts = new ArrayList<>();
        for (MeshPart p : head.base().parts()) {
            parts.add(p.name());
            assertTrue(p.triangleCount() > 0, p.name());
        }
        for (String p : new String[] {"skin", "mouth", "teeth", "tongue", "eyes"}) {
            assertTrue(parts.contains(p), "part " + p + " in " + parts);
        }
        Mesh m = head.base();
        assertEquals("skin", m.materials().get("skin").texture());
        assertNotNull(m.textures().get("skin"));
        assertNotNull(m.textures().get("eye"));
        assertNotNull(m.textures().get("teeth"));
    }

    @Test
    void eyeTextureHasPupilIrisAndWhiteSclera() {
        TextureImage eye = head.base().textures().get("eye");
        int pupil = eye.pixel(0, 0);
        int iris = eye.pixel(0, eye.height() / 9);
        int sclera = eye.pixel(0, eye.height() / 4);
        assertTrue(brightness(pupil) < 30, "pupil dark");
        assertTrue(brightness(sclera) > 220, "sclera white");
        int b = iris & 0xFF;
        int r = (iris >> 16) & 0xFF;
        assertTrue(b > r && brightness(iris) > 40 && brightness(iris) < 200, "coloured iris");
    }

    private static int brightness(int argb) {
        return (((argb >> 16) & 0xFF) + ((argb >> 8) & 0xFF) + (argb & 0xFF)) / 3;
    }

    @Test
    void noNanAndNoDegenerateTriangleInAnyPose() {
        List<int[]> parts = new ArrayList<>();
        for (MeshPart p : head.base().parts()) {
            parts.add(p.indices());
        }
        for (String t : TARGETS) {
            for (double w : new double[] {0.5, 1.0}) {
                float[] p = posed(t, w);
                for (float f : p) {
                    assertFalse(Float.isNaN(f) || Float.isInfinite(f), t);
                }
                double min = Double.MAX_VALUE;
                for (int[] idx : parts) {
                    for (int i = 0; i < idx.length; i += 3) {
                        min = Math.min(min, area(p, idx[i], idx[i + 1], idx[i + 2]));
                    }
                }
                assertTrue(min > 1e-10, t + "@" + w + " smallest triangle " + min + " m^2");
            }
        }
        for (MorphTarget t : head.targets()) {
            for (float f : t.normalDeltasView()) {
                assertFalse(Float.isNaN(f), t.name());
            }
        }
    }

    static double area(float[] p, int a, int b, int c) {
        double ux = p[3 * b] - p[3 * a];
        double uy = p[3 * b + 1] - p[3 * a + 1];
        double uz = p[3 * b + 2] - p[3 * a + 2];
        double vx = p[3 * c] - p[3 * a];
        double vy = p[3 * c + 1] - p[3 * a + 1];
        double vz = p[3 * c + 2] - p[3 * a + 2];
        double nx = uy * vz - uz * vy;
        double ny = uz * vx - ux * vz;
        double nz = ux * vy - uy * vx;
        return 0.5 * Math.sqrt(nx * nx + ny * ny + nz * nz);
    }

    @Test
    void neutralAndBilabialKeepTheLipsTouching() {
        assertEquals(0, MouthMetrics.measure(head, "neutral").open(), 0.005);
        assertEquals(0, MouthMetrics.measure(head, "viseme3").open(), 0.005);
        assertEquals(1, MouthMetrics.measure(head, "neutral").width(), 1e-9);
    }

    @Test
    void visemeTwoIsTheWidestOpen() {
        double v2 = MouthMetrics.measure(head, "viseme2").open();
        for (String t : TARGETS) {
            if (!t.equals("viseme2")) {
                assertTrue(
                        MouthMetrics.measure(head, t).open() < v2, t + " opens more than viseme2");
            }
        }
        assertTrue(v2 > 0.8, "viseme2 open " + v2);
    }

    @Test
    void roundedVisemesAreNarrowAndSpreadOnesWide() {
        double neutral = MouthMetrics.measure(head, "neutral").width();
        assertTrue(MouthMetrics.measure(head, "viseme13").width() <= 0.8 * neutral);
        assertTrue(MouthMetrics.measure(head, "viseme16").width() <= 0.8 * neutral);
        assertTrue(MouthMetrics.measure(head, "viseme7").width() >= 1.05 * neutral);
        assertTrue(MouthMetrics.measure(head, "viseme9").width() >= 1.05 * neutral);
    }

    @Test
    void lipsPartAtTheMouthLineWhenTheJawOpens() {
        float[] p = posed("viseme1", 1);
        int up = head.featurePoints().get("2.2").vertex();
        int low = head.featurePoints().get("2.3").vertex();
        float[] base = head.base().positionsView();
        assertEquals(base[3 * up + 1], base[3 * low + 1], 0f, "one point in the neutral face");
        assertTrue(p[3 * up + 1] - p[3 * low + 1] > 0.008, "apart by more than 8 mm");
    }

    @Test
    void upperTeethStayOnTheSkullAndLowerTeethRideTheJaw() {
        int upper = head.featurePoints().get("9.10").vertex();
        int lower = head.featurePoints().get("9.11").vertex();
        for (MorphTarget t : head.targets()) {
            for (int v : t.verticesView()) {
                if (v == upper) {
                    float[] d = deltaOf(t, v);
                    assertEquals(0, Math.abs(d[0]) + Math.abs(d[1]) + Math.abs(d[2]), 0, t.name());
                }
            }
        }
        float[] d = deltaOf(head.target("viseme2"), lower);
        assertTrue(d[1] < -0.01, "lower incisors drop with the jaw: " + d[1]);
    }

    private static float[] deltaOf(MorphTarget t, int v) {
        int[] vs = t.verticesView();
        for (int i = 0; i < vs.length; i++) {
            if (vs[i] == v) {
                float[] d = t.positionDeltasView();
                return new float[] {d[3 * i], d[3 * i + 1], d[3 * i + 2]};
            }
        }
        return new float[3];
    }

    @Test
    void blinkShutsBothEyesWithoutCuttingThroughThem() {
        float[] p = posed("blink", 1);
        assertEquals(0, Fapu.distance(p, fp("3.1"), fp("3.3")), 1e-4);
        assertEquals(0, Fapu.distance(p, fp("3.2"), fp("3.4")), 1e-4);
        float[] base = head.base().positionsView();
        assertTrue(Fapu.distance(base, fp("3.1"), fp("3.3")) > 0.006, "open in the neutral face");
        double[][] centres = eyeCentres();
        for (String t :
                new String[] {
                    "blink",
                    "blinkLeft",
                    "blinkRight",
                    "surprise",
                    "joy",
                    "anger",
                    "fear",
                    "sadness",
                    "disgust"
                }) {
            for (int s = 0; s <= 20; s++) {
                float[] q = posed(t, s / 20.0);
                for (int v = 0; v < q.length / 3; v++) {
                    if (!isSkin(v)) {
                        continue;
                    }
                    for (double[] c : centres) {
                        double dx = q[3 * v] - c[0];
                        double dy = q[3 * v + 1] - c[1];
                        double dz = q[3 * v + 2] - c[2];
                        double d = Math.sqrt(dx * dx + dy * dy + dz * dz);
                        assertTrue(
                                d > FaceLayout.EYE_RADIUS + 0.0002,
                                t + "@" + s / 20.0 + " vertex " + v + " inside an eye: " + d);
                    }
                }
            }
        }
    }

    @Test
    void oneSidedBlinksCloseOneEye() {
        float[] l = posed("blinkLeft", 1);
        assertEquals(0, Fapu.distance(l, fp("3.1"), fp("3.3")), 1e-4);
        assertTrue(Fapu.distance(l, fp("3.2"), fp("3.4")) > 0.006);
        float[] r = posed("blinkRight", 1);
        assertEquals(0, Fapu.distance(r, fp("3.2"), fp("3.4")), 1e-4);
        assertTrue(Fapu.distance(r, fp("3.1"), fp("3.3")) > 0.006);
    }

    @Test
    void featurePointsOfTheIssueArePlaced() {
        String[] ids = {
            "2.1", "2.2", "2.3", "2.4", "2.5", "2.10", "8.1", "8.2", "8.3", "8.4", "3.1", "3.2",
            "3.3", "3.4", "3.5", "3.6", "3.7", "3.8", "3.9", "3.10", "3.11", "3.12", "3.13", "3.14",
            "4.1", "4.2", "4.3", "4.4", "4.5", "4.6", "9.1", "9.2", "9.3", "9.15"
        };
        for (String id : ids) {
            assertNotNull(head.featurePoints().get(id), id);
        }
        float[] p = head.base().positionsView();
        assertTrue(p[3 * fp("3.5")] > 0, "3.5 is the face's left eye, +X");
        assertTrue(p[3 * fp("8.3")] > 0 && p[3 * fp("8.4")] < 0, "8.3 left corner, 8.4 right");
        assertTrue(p[3 * fp("8.1") + 1] > p[3 * fp("2.2") + 1], "outer upper lip above inner");
        assertTrue(p[3 * fp("8.2") + 1] < p[3 * fp("2.3") + 1], "outer lower lip below inner");
        assertTrue(p[3 * fp("4.3") + 1] > p[3 * fp("3.1") + 1], "brow above the eye");
    }

    private static int fp(String id) {
        return head.featurePoints().get(id).vertex();
    }

    private static boolean isSkin(int v) {
        // skin and inner-lip vertices are those drawn by the "skin" part
        return skin[v];
    }

    private static boolean[] skinMask() {
        MorphMesh m = head;
        boolean[] s = new boolean[m.base().vertexCount()];
        for (MeshPart p : m.base().parts()) {
            if (p.name().equals("skin")) {
                for (int i = 0; i < p.indexCount(); i++) {
                    s[p.index(i)] = true;
                }
            }
        }
        return s;
    }

    private static double[][] eyeCentres() {
        double[][] c = new double[2][3];
        int[] n = new int[2];
        float[] p = head.base().positionsView();
        for (MeshPart part : head.base().parts()) {
            if (!part.name().equals("eyes")) {
                continue;
            }
            boolean[] seen = new boolean[p.length / 3];
            for (int i = 0; i < part.indexCount(); i++) {
                int v = part.index(i);
                if (seen[v]) {
                    continue;
                }
                seen[v] = true;
                int e = p[3 * v] > 0 ? 0 : 1;
                for (int k = 0; k < 3; k++) {
                    c[e][k] += p[3 * v + k];
                }
                n[e]++;
            }
        }
        for (int e = 0; e < 2; e++) {
            for (int k = 0; k < 3; k++) {
                c[e][k] /= n[e];
            }
        }
        return c;
    }

    @Test
    void generationIsDeterministic() {
        MorphMesh again = DefaultHead.generate();
        assertArrayEquals(head.base().positionsView(), again.base().positionsView());
        assertArrayEquals(head.base().normalsView(), again.base().normalsView());
        assertArrayEquals(head.base().texCoordsView(), again.base().texCoordsView());
        assertEquals(hash(head), hash(again));
    }

    /**
     * Golden hash of the whole model (geometry, targets, feature points, textures). StrictMath
     * makes it the same on every JVM; when the head is changed on purpose, update the constant.
     */
    @Test
    void modelHashIsTheGoldenOne() {
        assertEquals(GOLDEN_HASH, String.format("%016x", hash(head)));
    }

    static final String GOLDEN_HASH = "44127faeafb064ac";

    static long hash(MorphMesh m) {
        long h = 0xcbf29ce484222325L;
        Mesh b = m.base();
        h = mix(h, b.positionsView());
        h = mix(h, b.normalsView());
        h = mix(h, b.texCoordsView());
        for (MeshPart p : b.parts()) {
            h = mix(h, p.name().hashCode());
            for (int i : p.indices()) {
                h = mix(h, i);
            }
        }
        for (MorphTarget t : m.targets()) {
            h = mix(h, t.name().hashCode());
            for (int v : t.verticesView()) {
                h = mix(h, v);
            }
            h = mix(h, t.positionDeltasView());
            h = mix(h, t.normalDeltasView());
        }
        for (String id : m.featurePoints().keySet()) {
            h = mix(h, id.hashCode());
            h = mix(h, m.featurePoints().get(id).vertex());
        }
        for (TextureImage t : b.textures().values()) {
            for (int px : t.pixels()) {
                h = mix(h, px);
            }
        }
        return h;
    }

    private static long mix(long h, float[] a) {
        for (float f : a) {
            h = mix(h, Float.floatToIntBits(f));
        }
        return h;
    }

    private static long mix(long h, int v) {
        for (int k = 0; k < 4; k++) {
            h ^= (v >>> (8 * k)) & 0xFF;
            h *= 0x100000001b3L;
        }
        return h;
    }
}
