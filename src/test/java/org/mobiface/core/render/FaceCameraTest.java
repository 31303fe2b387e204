package org.mobiface.core.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.emulator.DeviceProfile;
import org.mobiface.export.ModelFiles;

class FaceCameraTest {
    private static final float[] BOX = {-0.08f, -0.11f, -0.09f, 0.08f, 0.11f, 0.09f};

    private static double[] clip(float[] p, float[] v, double x, double y, double z) {
        double[] eye = new double[4];
        double[] in = {x, y, z, 1};
        for (int r = 0; r < 4; r++) {
            for (int c = 0; c < 4; c++) {
                eye[r] += v[c * 4 + r] * in[c];
            }
        }
        double[] out = new double[4];
        for (int r = 0; r < 4; r++) {
            for (int c = 0; c < 4; c++) {
                out[r] += p[c * 4 + r] * eye[c];
            }
        }
        return new double[] {out[0] / out[3], out[1] / out[3], out[2] / out[3]};
    }

    @ParameterizedTest
    @ValueSource(doubles = {0, 35, -35, 90})
    void framesTheBoxCentredWithinTheViewport(double yaw) {
        float[] p = new float[16];
        float[] v = new float[16];
        float[] n = new float[9];
        new FaceCamera(BOX, yaw).matrices(240, 320, p, v, n);
        double[] centre = clip(p, v, 0, 0, 0);
        assertEquals(0, centre[0], 1e-5);
        assertEquals(0, centre[1], 1e-5);
        double maxX = 0;
        double maxY = 0;
        for (int corner = 0; corner < 8; corner++) {
            double[] c =
                    clip(
                            p,
                            v,
                            BOX[(corner & 1) * 3],
                            BOX[1 + (corner >> 1 & 1) * 3],
                            BOX[2 + (corner >> 2 & 1) * 3]);
            for (double k : c) {
                assertTrue(Math.abs(k) < 1, "corner " + corner + " outside the view at yaw " + yaw);
            }
            maxX = Math.max(maxX, Math.abs(c[0]));
            maxY = Math.max(maxY, Math.abs(c[1]));
        }
        // And the box fills the frame in at least one direction (framed, not tiny).
        assertTrue(Math.max(maxX, maxY) > 0.75, "box spans only " + maxX + ", " + maxY);
    }

    @ParameterizedTest
    @ValueSource(doubles = {0, 35})
    void looksFromSlightlyAboveAndTheNormalMatrixIsTheViewRotation(double yaw) {
        float[] p = new float[16];
        float[] v = new float[16];
        float[] n = new float[9];
        new FaceCamera(BOX, yaw).matrices(240, 320, p, v, n);
        // Eye-space up of world +Y leans towards the viewer: the camera looks down a little.
        assertTrue(v[1 * 4 + 2] > 0.1 && v[1 * 4 + 2] < 0.2, "pitch: " + v[6]);
        for (int c = 0; c < 3; c++) {
            for (int r = 0; r < 3; r++) {
                assertEquals(v[c * 4 + r], n[c * 3 + r], 0f);
            }
        }
    }

    @ParameterizedTest
    @ValueSource(doubles = {0, 35})
    void projectsModelPointsToImagePixels(double yaw) {
        FaceCamera cam = new FaceCamera(BOX, yaw);
        double[] px = new double[2];
        // The box centre is where the camera looks: the middle of the frame.
        cam.project(0, 0, 0, 240, 320, px);
        assertEquals(120, px[0], 1e-3);
        assertEquals(160, px[1], 1e-3);
        // Up in the model is up in the image (smaller row); the model's left (+X) is the right.
        cam.project(0, 0.05, 0, 240, 320, px);
        assertTrue(px[1] < 150, "row " + px[1]);
        cam.project(0.05, 0, 0, 240, 320, px);
        assertTrue(px[0] > 130, "column " + px[0]);
        // Agrees with the matrices' own clip coordinates.
        float[] p = new float[16];
        float[] v = new float[16];
        cam.matrices(240, 320, p, v, new float[9]);
        double[] ndc = clip(p, v, 0.03, -0.04, 0.06);
        cam.project(0.03, -0.04, 0.06, 240, 320, px);
        assertEquals((ndc[0] + 1) * 120, px[0], 1e-3);
        assertEquals((1 - ndc[1]) * 160, px[1], 1e-3);
    }

    @org.junit.jupiter.api.Test
    void refusesEmptyBounds() {
        assertThrows(
                IllegalArgumentException.class,
                () ->
                        new FaceCamera(
                                new float[] {
                                    Float.POSITIVE_INFINITY, 0, 0, Float.NEGATIVE_INFINITY, 0, 0
                                },
                                0));
    }

    /**
     * The face framing (issue 9): on every shipped profile, the projected brows (4.1-4.6, the
     * highest) and chin (2.1) span at least half the screen height, and every vertex of the default
     * head, neutral and in every target at weight 1, projects inside the frame; at the master and
     * at the N95's levels (922, 304). Today's framing (head) spans about a third.
     */
    @Test
    void theFaceFramingFillsHalfTheScreenWithTheWholeHeadInside() throws Exception {
        List<MorphMesh> models = new ArrayList<>();
        models.add(DefaultHead.generate());
        for (int lod : new int[] {922, 304}) {
            models.add(
                    ModelFiles.read(
                            Path.of("assets", "lod", "default-head-" + lod + ".mfm"),
                            new ArrayList<>()));
        }
        for (String device : new String[] {"nokia-n95", "generic-es2", "desktop"}) {
            DeviceProfile d = DeviceProfile.find(device);
            int w = d.screenWidth();
            int h = d.screenHeight();
            for (MorphMesh m : models) {
                String at = device + " " + m.base().triangleCount() + " triangles";
                double face = browsToChin(FaceCamera.of(m, Framing.FACE, 0), m, w, h);
                assertTrue(face >= 0.5, at + ": brows to chin " + face);
                assertTrue(
                        browsToChin(FaceCamera.of(m, Framing.HEAD, 0), m, w, h) < 0.4,
                        at + ": head framing");
                FaceCamera cam = FaceCamera.of(m, Framing.FACE, 0);
                double[] px = new double[2];
                float[] base = m.base().positionsView();
                List<float[]> poses = new ArrayList<>();
                poses.add(base);
                for (MorphTarget t : m.targets()) {
                    float[] q = base.clone();
                    int[] v = t.verticesView();
                    float[] dd = t.positionDeltasView();
                    for (int i = 0; i < v.length; i++) {
                        for (int k = 0; k < 3; k++) {
                            q[3 * v[i] + k] += dd[3 * i + k];
                        }
                    }
                    poses.add(q);
                }
                for (float[] q : poses) {
                    for (int i = 0; i < q.length; i += 3) {
                        cam.project(q[i], q[i + 1], q[i + 2], w, h, px);
                        assertTrue(
                                px[0] >= 0 && px[0] <= w && px[1] >= 0 && px[1] <= h,
                                at + ": vertex " + i / 3 + " at " + px[0] + ", " + px[1]);
                    }
                }
            }
        }
    }

    private static double browsToChin(FaceCamera cam, MorphMesh m, int w, int h) {
        float[] p = m.base().positionsView();
        double[] px = new double[2];
        double top = Double.MAX_VALUE;
        for (String id : new String[] {"4.1", "4.2", "4.3", "4.4", "4.5", "4.6"}) {
            int v = m.featurePoints().get(id).vertex();
            cam.project(p[3 * v], p[3 * v + 1], p[3 * v + 2], w, h, px);
            top = Math.min(top, px[1]);
        }
        int chin = m.featurePoints().get("2.1").vertex();
        cam.project(p[3 * chin], p[3 * chin + 1], p[3 * chin + 2], w, h, px);
        return (px[1] - top) / h;
    }
}
