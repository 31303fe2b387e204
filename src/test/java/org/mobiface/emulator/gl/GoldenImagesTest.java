package org.mobiface.emulator.gl;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.Isolated;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.Framing;

/**
 * Golden images of the default head, per renderer (es1, es2) at 240x320, frontal: neutral, viseme2
 * (aa/ai/ay, an open mouth) and joy at weight 1. The goldens live in {@code
 * src/test/resources/org/mobiface/emulator/gl/golden/<pose>-<api>.png}.
 *
 * <p>Tolerance, and why: the goldens are Mesa llvmpipe frames, and another Mesa (or a GPU) is free
 * to rasterise edges, resolve the 4x MSAA and round the lighting differently by a level or two; it
 * must not change what the face looks like. So a frame matches its golden when all of
 *
 * <ul>
 *   <li>the mean absolute error of each channel is at most {@value #MAX_CHANNEL_MAE} levels (of
 *       255): a uniform drift of a few levels passes, a changed light or material does not;
 *   <li>the PSNR is at least {@value #MIN_PSNR} dB: a few edge pixels that differ a lot pass;
 *   <li>the foreground masks (pixels away from the clear colour) overlap with an IoU of at least
 *       {@value #MIN_IOU}: the silhouette, i.e. the geometry and camera, is the same;
 *   <li>no 16x16 tile differs by a mean of more than {@value #MAX_TILE_MAE} levels: a local change
 *       the whole-image figures would dilute (a mouth that opened, an eye that closed) fails.
 * </ul>
 *
 * Measured here (Mesa 22.3.6 llvmpipe, the face framing that render uses): the ES 1.1 and ES 2.0
 * frames of one pose differ by a worst tile of 6.8 (neutral), 9.0 (viseme2) and 12.0 (joy);
 * different poses by at least 33.6 (joy against neutral; viseme2 against either about 94). With the
 * older head framing the figures were 7 against 25, and the bar was 10. {@link
 * #theToleranceIsLooseForRenderingAndTightForPoses} keeps the bar between the two.
 *
 * <p>Regenerate after an intended change of the head or the renderers with {@code xvfb-run -a mvn
 * -B -q test -Dtest=GoldenImagesTest -Dmobiface.updateGoldens=true} (the property is off by
 * default; with it the test rewrites the PNGs under src/test/resources and then fails, saying so,
 * because it compared nothing), look at the new PNGs, commit them and run the test again without
 * the property.
 */
@Isolated
class GoldenImagesTest {
    static final double MAX_CHANNEL_MAE = 2.0;
    static final double MIN_PSNR = 30.0;
    static final double MIN_IOU = 0.98;
    static final double MAX_TILE_MAE = 18.0;
    static final int TILE = 16;

    private static final int W = 240;
    private static final int H = 320;
    private static final boolean UPDATE = Boolean.getBoolean("mobiface.updateGoldens");
    private static final Path SOURCE_DIR =
            Path.of("src", "test", "resources", "org", "mobiface", "emulator", "gl", "golden");
    private static final String[] POSES = {"neutral", "viseme2", "joy"};
    private static final GlApi[] APIS = {GlApi.ES1, GlApi.ES2};

    private static MorphMesh head;
    private static final Map<GlApi, OffscreenRenderer> RENDERERS = new EnumMap<>(GlApi.class);

    @BeforeAll
    static void open() {
        head = DefaultHead.generate();
        for (GlApi api : APIS) {
            RENDERERS.put(
                    api,
                    OffscreenRenderer.open(head, api, W, H, 0, api != GlApi.ES2, Framing.FACE));
        }
    }

    @AfterAll
    static void close() {
        RENDERERS.values().forEach(OffscreenRenderer::close);
    }

    static Stream<Arguments> cases() {
        List<Arguments> out = new ArrayList<>();
        for (GlApi api : APIS) {
            for (String pose : POSES) {
                out.add(Arguments.of(api, pose));
            }
        }
        return out.stream();
    }

    /** All weights 0 but the named target's, which is 1 ({@code neutral}: all 0). */
    private static float[] pose(String name) {
        float[] w = new float[head.targets().size()];
        if (!name.equals("neutral")) {
            int i = head.targetIndex(name);
            assertTrue(i >= 0, "the default head has no target " + name);
            w[i] = 1f;
        }
        return w;
    }

    private static String fileName(String pose, GlApi api) {
        return pose + "-" + api.id() + ".png";
    }

    private static BufferedImage golden(String pose, GlApi api) throws IOException {
        String name = "golden/" + fileName(pose, api);
        try (InputStream in = GoldenImagesTest.class.getResourceAsStream(name)) {
            assertNotNull(
                    in,
                    "no golden "
                            + name
                            + "; make it with xvfb-run -a mvn -B -q test -Dtest=GoldenImagesTest"
                            + " -Dmobiface.updateGoldens=true");
            return ImageIO.read(in);
        }
    }

    /** What is wrong with a frame against a golden, or an empty list. */
    static List<String> mismatches(BufferedImage frame, BufferedImage golden) {
        List<String> bad = new ArrayList<>();
        if (frame.getWidth() != golden.getWidth() || frame.getHeight() != golden.getHeight()) {
            bad.add("size " + frame.getWidth() + "x" + frame.getHeight());
            return bad;
        }
        double[] mae = ImageMeasures.meanAbsoluteError(frame, golden);
        for (int c = 0; c < 3; c++) {
            if (mae[c] > MAX_CHANNEL_MAE) {
                bad.add(String.format(Locale.ROOT, "%s MAE %.2f", "RGB".charAt(c), mae[c]));
            }
        }
        double psnr = ImageMeasures.psnr(frame, golden);
        if (psnr < MIN_PSNR) {
            bad.add(String.format(Locale.ROOT, "PSNR %.1f dB", psnr));
        }
        double iou = ImageMeasures.foregroundIoU(frame, golden);
        if (iou < MIN_IOU) {
            bad.add(String.format(Locale.ROOT, "silhouette IoU %.4f", iou));
        }
        double tile = ImageMeasures.maxTileMeanAbsoluteError(frame, golden, TILE);
        if (tile > MAX_TILE_MAE) {
            bad.add(String.format(Locale.ROOT, "worst tile MAE %.1f", tile));
        }
        return bad;
    }

    static String figures(BufferedImage a, BufferedImage b) {
        double[] mae = ImageMeasures.meanAbsoluteError(a, b);
        return String.format(
                Locale.ROOT,
                "MAE %.2f/%.2f/%.2f, PSNR %.1f dB, IoU %.4f, worst tile %.1f",
                mae[0],
                mae[1],
                mae[2],
                ImageMeasures.psnr(a, b),
                ImageMeasures.foregroundIoU(a, b),
                ImageMeasures.maxTileMeanAbsoluteError(a, b, TILE));
    }

    @ParameterizedTest(name = "{1} {0}")
    @MethodSource("cases")
    void frameMatchesItsGolden(GlApi api, String pose) throws IOException {
        BufferedImage frame = RENDERERS.get(api).render(pose(pose));
        ImageMeasures.save(frame, "golden-" + pose + "-" + api.id());
        if (UPDATE) {
            Files.createDirectories(SOURCE_DIR);
            Path written = SOURCE_DIR.resolve(fileName(pose, api));
            ImageIO.write(frame, "png", written.toFile());
            // Nothing was compared (the classpath copy is stale until the next build), so the run
            // must not pass: a green run with the property set would prove nothing.
            fail(
                    "rewrote the golden "
                            + written
                            + " (-Dmobiface.updateGoldens=true compares nothing); look at it,"
                            + " commit it and run again without the property");
        }
        BufferedImage golden = golden(pose, api);
        List<String> bad = mismatches(frame, golden);
        assertTrue(
                bad.isEmpty(),
                pose
                        + " "
                        + api.id()
                        + " differs from its golden: "
                        + bad
                        + " ("
                        + figures(frame, golden)
                        + "; frame in target/test-frames/golden-"
                        + pose
                        + "-"
                        + api.id()
                        + ".png; GL: "
                        + RENDERERS.get(api).glInfo()
                        + ")");
    }

    /**
     * The bar is calibrated on both sides: the other pipeline's frame of the same pose (per-vertex
     * against per-pixel lighting, a bigger difference than a Mesa update makes) passes, and every
     * other pose's frame fails (joy against neutral only by the tile check: its change is local).
     */
    @Test
    void theToleranceIsLooseForRenderingAndTightForPoses() throws IOException {
        if (UPDATE) {
            fail("not checked: -Dmobiface.updateGoldens=true is rewriting the goldens");
        }
        for (GlApi api : APIS) {
            GlApi otherApi = api == GlApi.ES1 ? GlApi.ES2 : GlApi.ES1;
            for (String pose : POSES) {
                BufferedImage frame = RENDERERS.get(api).render(pose(pose));
                BufferedImage sibling = golden(pose, otherApi);
                assertTrue(
                        mismatches(frame, sibling).isEmpty(),
                        api.id()
                                + " "
                                + pose
                                + " fails against the "
                                + otherApi.id()
                                + " golden: "
                                + figures(frame, sibling));
                for (String other : POSES) {
                    if (!other.equals(pose)) {
                        BufferedImage golden = golden(other, api);
                        assertFalse(
                                mismatches(frame, golden).isEmpty(),
                                api.id()
                                        + ": the "
                                        + pose
                                        + " frame passes as "
                                        + other
                                        + " ("
                                        + figures(frame, golden)
                                        + ")");
                    }
                }
            }
        }
    }

    /**
     * The two pipelines draw the same pose alike on the default head: the difference left is
     * per-vertex against per-pixel lighting.
     */
    @Test
    void es1AndEs2FramesOfTheDefaultHeadAgree() {
        for (String pose : POSES) {
            BufferedImage es1 = RENDERERS.get(GlApi.ES1).render(pose(pose));
            BufferedImage es2 = RENDERERS.get(GlApi.ES2).render(pose(pose));
            double psnr = ImageMeasures.psnr(es1, es2);
            assertTrue(psnr >= 30, pose + ": es1 vs es2 " + figures(es1, es2));
            assertTrue(
                    ImageMeasures.foregroundIoU(es1, es2) >= MIN_IOU,
                    pose + ": silhouettes " + figures(es1, es2));
        }
    }
}
