package org.mobiface.emulator.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.EnumMap;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.Isolated;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.FaceCamera;

/** Both pipelines through JOGL's real ES profiles, offscreen (run under xvfb-run -a). */
@Isolated
class OffscreenRendererTest {
    private static final int W = 240;
    private static final int H = 320;
    private static final MorphMesh HEAD = ProceduralHead.build();
    private static final Map<GlApi, OffscreenRenderer> RENDERERS = new EnumMap<>(GlApi.class);

    @BeforeAll
    static void open() {
        for (GlApi api : GlApi.values()) {
            RENDERERS.put(api, OffscreenRenderer.open(HEAD, api, W, H, 0));
        }
    }

    @AfterAll
    static void close() {
        RENDERERS.values().forEach(OffscreenRenderer::close);
    }

    private static float[] pose(float jaw, float cheek) {
        return new float[] {jaw, cheek};
    }

    @ParameterizedTest
    @EnumSource(GlApi.class)
    void rendersTheHeadCentredAndFramed(GlApi api) {
        BufferedImage img = RENDERERS.get(api).render(pose(0, 0));
        ImageMeasures.save(img, "neutral-" + api.id());
        int fg = ImageMeasures.foregroundCount(img);
        assertTrue(fg > W * H / 5, api + ": only " + fg + " foreground pixels");
        assertTrue(fg < W * H * 9 / 10, api + ": the head fills the frame: " + fg);
        double[] c = ImageMeasures.foregroundCentroid(img);
        assertEquals(W / 2.0, c[0], W * 0.03, api + ": centroid x");
        assertEquals(H / 2.0, c[1], H * 0.06, api + ": centroid y");
        // Framed with a margin: nothing touches the left and right edges.
        assertEquals(0, ImageMeasures.foregroundCount(img, 0, 0, 2, H), api + ": left edge");
        assertEquals(0, ImageMeasures.foregroundCount(img, W - 2, 0, W, H), api + ": right edge");
    }

    @ParameterizedTest
    @EnumSource(GlApi.class)
    void jawDropChangesTheLowerFaceOnly(GlApi api) {
        OffscreenRenderer r = RENDERERS.get(api);
        BufferedImage neutral = r.render(pose(0, 0));
        BufferedImage jaw = r.render(pose(1, 0));
        ImageMeasures.save(jaw, "jawDrop-" + api.id());
        int top = ImageMeasures.changedPixels(neutral, jaw, 0, H * 2 / 5);
        int bottom = ImageMeasures.changedPixels(neutral, jaw, H / 2, H);
        assertTrue(bottom > 1500, api + ": jaw drop changed only " + bottom + " lower pixels");
        assertTrue(top < bottom / 20, api + ": upper face changed " + top + " vs " + bottom);
        // The chin moved down: more foreground in the lowest rows of the frame.
        int chinRows = H * 7 / 8;
        assertTrue(
                ImageMeasures.foregroundCount(jaw, 0, chinRows, W, H)
                        > ImageMeasures.foregroundCount(neutral, 0, chinRows, W, H) + 200,
                api + ": chin not lower");
        // Weight 0 again gives the neutral frame back exactly.
        assertEquals(0, ImageMeasures.changedPixels(neutral, r.render(pose(0, 0)), 0, H));
    }

    @ParameterizedTest
    @EnumSource(GlApi.class)
    void cheekLeftWidensTheModelsLeftSide(GlApi api) {
        OffscreenRenderer r = RENDERERS.get(api);
        BufferedImage neutral = r.render(pose(0, 0));
        BufferedImage cheek = r.render(pose(0, 1));
        // The model's left (+X) is the image's right in a frontal view.
        int right =
                ImageMeasures.foregroundCount(cheek, W / 2, 0, W, H)
                        - ImageMeasures.foregroundCount(neutral, W / 2, 0, W, H);
        int left =
                ImageMeasures.foregroundCount(cheek, 0, 0, W / 2, H)
                        - ImageMeasures.foregroundCount(neutral, 0, 0, W / 2, H);
        assertTrue(right > 800, api + ": right half grew by " + right);
        assertEquals(0, left, 40, api + ": left half changed by " + left);
    }

    @Test
    void es1AndEs2FramesOfTheSamePoseAgree() {
        for (float[] w : new float[][] {pose(0, 0), pose(0.7f, 0.4f)}) {
            for (double yaw : new double[] {0, 35}) {
                double psnr = psnrEs1Es2(w, yaw);
                assertTrue(psnr >= 30, "PSNR " + psnr + " dB at yaw " + yaw);
            }
        }
    }

    private static double psnrEs1Es2(float[] w, double yaw) {
        FaceCamera cam = new FaceCamera(HEAD.base().bounds(), yaw);
        RENDERERS.get(GlApi.ES1).setCamera(cam);
        RENDERERS.get(GlApi.ES2).setCamera(cam);
        try {
            BufferedImage es1 = RENDERERS.get(GlApi.ES1).render(w);
            BufferedImage es2 = RENDERERS.get(GlApi.ES2).render(w);
            ImageMeasures.save(es1, "pose-es1-yaw" + (int) yaw + "-" + (int) (w[0] * 10));
            ImageMeasures.save(es2, "pose-es2-yaw" + (int) yaw + "-" + (int) (w[0] * 10));
            return ImageMeasures.psnr(es1, es2);
        } finally {
            FaceCamera frontal = new FaceCamera(HEAD.base().bounds(), 0);
            RENDERERS.get(GlApi.ES1).setCamera(frontal);
            RENDERERS.get(GlApi.ES2).setCamera(frontal);
        }
    }

    /**
     * JOGL's emulation shades with its own shader (point lights, a local viewer in model space, the
     * normal normalized as a 4-vector), so its colours differ from native ES 1.1 (about 21 dB PSNR
     * here); the geometry path is the same, which the silhouettes show.
     */
    @Test
    void emulatedFixedFunctionDrawsTheSameSilhouetteAsNativeGles1() {
        BufferedImage nativeEs1 = RENDERERS.get(GlApi.ES1).render(pose(0.5f, 0.5f));
        BufferedImage emulated = RENDERERS.get(GlApi.ES1_EMULATED).render(pose(0.5f, 0.5f));
        ImageMeasures.save(emulated, "pose-es1-emulated");
        int differ = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                if (ImageMeasures.isForeground(nativeEs1.getRGB(x, y))
                        != ImageMeasures.isForeground(emulated.getRGB(x, y))) {
                    differ++;
                }
            }
        }
        assertTrue(differ < W * H / 200, differ + " pixels differ in coverage");
        assertTrue(ImageMeasures.psnr(nativeEs1, emulated) > 15);
    }

    /**
     * Measuring mode (timings given: glFinish() between the stages) draws the same frame as the
     * normal path and accounts every stage; no figure is asserted, only that each was counted.
     */
    @ParameterizedTest
    @EnumSource(GlApi.class)
    void measuringModeDrawsTheSameFrameAndCountsEachStage(GlApi api) {
        OffscreenRenderer r = RENDERERS.get(api);
        BufferedImage normal = r.render(pose(0.6f, 0.3f));
        BufferedImage measured = new BufferedImage(W, H, BufferedImage.TYPE_INT_ARGB);
        org.mobiface.core.app.FrameTimings t = new org.mobiface.core.app.FrameTimings();
        for (int i = 0; i < 3; i++) {
            r.render(pose(0.6f, 0.3f), measured, t);
            t.frameDone();
        }
        assertEquals(0, ImageMeasures.changedPixels(normal, measured, 0, H), api.id());
        for (org.mobiface.core.app.FrameTimings.Stage s :
                new org.mobiface.core.app.FrameTimings.Stage[] {
                    org.mobiface.core.app.FrameTimings.Stage.BLEND,
                    org.mobiface.core.app.FrameTimings.Stage.UPLOAD,
                    org.mobiface.core.app.FrameTimings.Stage.DRAW,
                    org.mobiface.core.app.FrameTimings.Stage.READBACK
                }) {
            assertTrue(t.meanMillis(s) > 0, api.id() + ": " + s + " not counted: " + t);
        }
        // The weights are the caller's stage.
        assertEquals(0.0, t.meanMillis(org.mobiface.core.app.FrameTimings.Stage.WEIGHTS));
    }

    @Test
    void glInfoNamesTheGlesProfiles() {
        GlInfo es1 = RENDERERS.get(GlApi.ES1).glInfo();
        assertEquals("GLES1", es1.profile(), es1.toString());
        assertTrue(es1.nativeEs(), es1.toString());
        assertFalse(es1.emulatedFixedFunction(), es1.toString());
        assertTrue(es1.version().contains("OpenGL ES-CM 1."), es1.version());
        // Linux with Mesa's EGL and GLES: JOGL's probe was told to skip desktop GL.
        assertTrue(GlProbe.desktopSkipped(), "desktop GL was probed");

        GlInfo es2 = RENDERERS.get(GlApi.ES2).glInfo();
        assertTrue(es2.profile().startsWith("GLES"), es2.toString());
        assertTrue(es2.nativeEs(), es2.toString());
        assertTrue(es2.version().startsWith("OpenGL ES"), es2.version());

        GlInfo emu = RENDERERS.get(GlApi.ES1_EMULATED).glInfo();
        assertTrue(emu.emulatedFixedFunction(), emu.toString());
        assertTrue(emu.toString().contains("emulated"), emu.toString());
    }

    /** Without a display: one line the CLI can print, nothing on stderr. */
    @Test
    void withoutADisplayOpeningFailsWithOneClearLine() throws Exception {
        ProcessBuilder pb =
                new ProcessBuilder(
                        Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                        "-Djava.awt.headless=true",
                        "-cp",
                        System.getProperty("java.class.path"),
                        NoDisplayProbe.class.getName());
        pb.environment().remove("DISPLAY");
        pb.redirectErrorStream(false);
        Process p = pb.start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        String err = new String(p.getErrorStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(60, TimeUnit.SECONDS));
        assertEquals(
                "OpenGL unavailable for es2: no DISPLAY set; run under xvfb-run -a or on a"
                        + " desktop\n",
                out);
        assertEquals("", err);
    }

    /** Run in a child JVM without DISPLAY by the test above. */
    static final class NoDisplayProbe {
        public static void main(String[] args) {
            try (OffscreenRenderer r = OffscreenRenderer.open(HEAD, GlApi.ES2, W, H, 0)) {
                System.out.println("opened " + r.glInfo());
            } catch (GlUnavailableException e) {
                System.out.println(e.getMessage());
            }
        }
    }

    @Test
    void rejectsAMismatchedRendererAndBadSizes() {
        org.junit.jupiter.api.Assertions.assertThrows(
                IllegalArgumentException.class,
                () -> OffscreenRenderer.open(new Es1Renderer(HEAD), GlApi.ES2, W, H));
        org.junit.jupiter.api.Assertions.assertThrows(
                IllegalArgumentException.class,
                () -> OffscreenRenderer.open(new Es2Renderer(HEAD), GlApi.ES2, 0, H));
    }
}
