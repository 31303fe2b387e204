package org.mobiface.emulator.gl;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.Isolated;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.Framing;

/**
 * The default head's single-sided materials (its skin, eyes and tongue: {@code DefaultHead}'s
 * materials say why) change what the face looks like by next to nothing: each frame, drawn with the
 * head's own materials and with every material double-sided (the drawing before the flag), through
 * es1 and es2, at yaw 0, 35 and -60, in six poses, differs in at most {@value #MAX_CHANGED} of its
 * 76,800 pixels. So culling the skin's back faces, which saves most of a frame's rasterisation on
 * llvmpipe, only skips what the front faces hide.
 *
 * <p>That the culling happens at all is shown by a control: the same head with every triangle wound
 * the wrong way and every material single-sided loses almost all of its pixels in both pipelines.
 * (The ES 1.1 calls themselves are held by {@code Es1CallSequenceTest}'s golden.) The figures of
 * each frame are written to {@code target/test-frames/single-sided.txt}.
 */
@Isolated
class SingleSidedLookTest {
    static final int W = 240;
    static final int H = 320;

    /** Pixels (of 76,800) a frame may change; measured: 1 to 16 (MAE at most 0.006 levels). */
    static final int MAX_CHANGED = 40;

    private static final double[] YAWS = {0, 35, -60};
    private static final String[][] POSES = {
        {}, {"viseme2"}, {"joy"}, {"surprise"}, {"viseme2", "joy"}, {"fear"},
    };

    @Test
    void cullingTheSingleSidedPartsChangesAlmostNoPixel() throws IOException {
        MorphMesh head = DefaultHead.generate();
        MorphMesh before = head.withDoubleSided(true);
        MorphMesh inverted = inverted(head);
        StringBuilder report = new StringBuilder("api yaw pose changed mae\n");
        List<String> bad = new ArrayList<>();
        for (GlApi api : new GlApi[] {GlApi.ES1, GlApi.ES2}) {
            for (double yaw : YAWS) {
                try (OffscreenRenderer sided = open(head, api, yaw);
                        OffscreenRenderer both = open(before, api, yaw)) {
                    for (String[] pose : POSES) {
                        float[] w = weights(head, pose);
                        BufferedImage a = sided.render(w);
                        BufferedImage b = both.render(w);
                        int changed = changedPixels(a, b);
                        String line =
                                String.format(
                                        Locale.ROOT,
                                        "%s %.0f %s %d %.4f",
                                        api.id(),
                                        yaw,
                                        pose.length == 0 ? "neutral" : String.join("+", pose),
                                        changed,
                                        meanAbsoluteError(a, b));
                        report.append(line).append('\n');
                        if (changed > MAX_CHANGED) {
                            bad.add(line);
                        }
                    }
                }
            }
            try (OffscreenRenderer right = open(head, api, 0);
                    OffscreenRenderer wrong = open(inverted, api, 0)) {
                float[] neutral = new float[head.targets().size()];
                int lost = changedPixels(right.render(neutral), wrong.render(neutral));
                report.append(api.id()).append(" control, wound inwards: ").append(lost);
                report.append('\n');
                assertTrue(
                        lost > W * H / 5,
                        api.id() + ": a head wound inwards lost only " + lost + " pixels");
            }
        }
        Path out = Path.of("target", "test-frames", "single-sided.txt");
        Files.createDirectories(out.getParent());
        Files.write(out, report.toString().getBytes(StandardCharsets.UTF_8));
        assertTrue(bad.isEmpty(), "frames that changed more than " + MAX_CHANGED + ": " + bad);
    }

    private static OffscreenRenderer open(MorphMesh m, GlApi api, double yaw) {
        return OffscreenRenderer.open(m, api, W, H, yaw, api != GlApi.ES2, Framing.FACE);
    }

    private static float[] weights(MorphMesh m, String[] targets) {
        float[] w = new float[m.targets().size()];
        for (String t : targets) {
            w[m.targetIndex(t)] = 1f;
        }
        return w;
    }

    /** Every triangle wound clockwise seen from outside, every material single-sided. */
    private static MorphMesh inverted(MorphMesh m) {
        Mesh b = m.base();
        List<MeshPart> parts = new ArrayList<>();
        for (MeshPart p : b.parts()) {
            int[] idx = p.indices();
            for (int t = 0; t < idx.length; t += 3) {
                int s = idx[t + 1];
                idx[t + 1] = idx[t + 2];
                idx[t + 2] = s;
            }
            parts.add(new MeshPart(p.name(), p.material(), idx));
        }
        Mesh flipped =
                new Mesh(
                        b.positionsView(),
                        b.normalsView(),
                        b.texCoordsView(),
                        parts,
                        new ArrayList<>(b.materials().values()),
                        new ArrayList<>(b.textures().values()));
        return new MorphMesh(flipped, m.targets(), new ArrayList<>(m.featurePoints().values()))
                .withDoubleSided(false);
    }

    static int changedPixels(BufferedImage a, BufferedImage b) {
        int n = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                if ((a.getRGB(x, y) & 0xFFFFFF) != (b.getRGB(x, y) & 0xFFFFFF)) {
                    n++;
                }
            }
        }
        return n;
    }

    /** Mean absolute difference per channel (R, G, B together), in levels of 255. */
    static double meanAbsoluteError(BufferedImage a, BufferedImage b) {
        long sum = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                int p = a.getRGB(x, y);
                int q = b.getRGB(x, y);
                for (int shift = 0; shift <= 16; shift += 8) {
                    sum += Math.abs((p >> shift & 0xFF) - (q >> shift & 0xFF));
                }
            }
        }
        return sum / (3.0 * a.getWidth() * a.getHeight());
    }
}
