package org.mobiface.export;

import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import javax.imageio.ImageIO;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.render.Framing;
import org.mobiface.emulator.gl.GlApi;
import org.mobiface.emulator.gl.OffscreenRenderer;

/**
 * A labelled grid of a face model's targets, like the paper's figures of visemes and expressions:
 * the neutral face first, then every morph target at weight 1 in the model's order, each cell
 * rendered offscreen through the chosen OpenGL ES pipeline with the same camera, its target name
 * written under it. A target named {@code neutral} is the neutral cell, not a second one.
 *
 * <p>Layout: {@code ceil(sqrt(n))} columns, cells of {@code cellW × (cellH + label band)} with a
 * {@link #GAP}-pixel gutter on a white sheet; names too long for a cell end in an ellipsis.
 *
 * <p>Stateless and thread-safe, though each call opens its own GL context (not cheap: about a
 * second on Mesa's llvmpipe before the first cell).
 */
public final class ContactSheet {
    /** Pixels between cells and around the sheet. */
    public static final int GAP = 6;

    /** Largest sheet side, so a model with thousands of targets cannot ask for gigabytes. */
    public static final int MAX_SIDE = 16384;

    private ContactSheet() {}

    /** The cell labels in order: {@code neutral}, then the targets (without a second neutral). */
    public static List<String> labels(MorphMesh model) {
        List<String> labels = new ArrayList<>();
        labels.add("neutral");
        for (MorphTarget t : model.targets()) {
            if (!t.name().equals("neutral")) {
                labels.add(t.name());
            }
        }
        return Collections.unmodifiableList(labels);
    }

    /** Columns of the grid for n cells. */
    public static int columns(int cells) {
        return Math.max(1, (int) Math.ceil(Math.sqrt(cells)));
    }

    /** Height of the label band under a cell of the given image height. */
    public static int labelHeight(int cellH) {
        return Math.max(16, Math.round(cellH * 0.09f));
    }

    /**
     * @param gl {@code es1}, {@code es1-emulated} or {@code es2}
     */
    public static BufferedImage render(MorphMesh model, String gl, int cellW, int cellH) {
        return render(model, GlApi.parse(gl), cellW, cellH, 0);
    }

    /**
     * Renders the sheet.
     *
     * @param yawDegrees camera yaw for every cell (0 frontal, about 35 a 3/4 view)
     * @throws org.mobiface.emulator.gl.GlUnavailableException without OpenGL (no display)
     */
    public static BufferedImage render(
            MorphMesh model, GlApi api, int cellW, int cellH, double yawDegrees) {
        return render(model, api, cellW, cellH, yawDegrees, Framing.HEAD);
    }

    /** Renders the sheet with the camera framing each cell as {@code framing} says. */
    public static BufferedImage render(
            MorphMesh model, GlApi api, int cellW, int cellH, double yawDegrees, Framing framing) {
        List<String> labels = labels(model);
        int n = labels.size();
        int cols = columns(n);
        int rows = (n + cols - 1) / cols;
        int band = labelHeight(cellH);
        long sheetW = GAP + (long) cols * (cellW + GAP);
        long sheetH = GAP + (long) rows * (cellH + band + GAP);
        if (cellW < 16 || cellH < 16 || sheetW > MAX_SIDE || sheetH > MAX_SIDE) {
            throw new IllegalArgumentException(
                    "contact sheet of "
                            + n
                            + " cells of "
                            + cellW
                            + "x"
                            + cellH
                            + " would be "
                            + sheetW
                            + "x"
                            + sheetH
                            + "; cells must be at least 16x16 and the sheet at most "
                            + MAX_SIDE);
        }
        BufferedImage sheet =
                new BufferedImage((int) sheetW, (int) sheetH, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = sheet.createGraphics();
        try (OffscreenRenderer r =
                OffscreenRenderer.open(
                        model, api, cellW, cellH, yawDegrees, api != GlApi.ES2, framing)) {
            g.setColor(Color.WHITE);
            g.fillRect(0, 0, sheet.getWidth(), sheet.getHeight());
            g.setRenderingHint(
                    RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, Math.max(10, band * 2 / 3)));
            FontMetrics fm = g.getFontMetrics();
            BufferedImage cell = new BufferedImage(cellW, cellH, BufferedImage.TYPE_INT_ARGB);
            float[] weights = new float[model.targets().size()];
            for (int i = 0; i < n; i++) {
                java.util.Arrays.fill(weights, 0f);
                int t = model.targetIndex(labels.get(i));
                if (t >= 0) {
                    weights[t] = 1f;
                }
                r.render(weights, cell);
                int x = GAP + (i % cols) * (cellW + GAP);
                int y = GAP + (i / cols) * (cellH + band + GAP);
                g.drawImage(cell, x, y, null);
                String label = fit(labels.get(i), fm, cellW - 4);
                g.setColor(new Color(0x202020));
                int baseline = y + cellH + (band - fm.getHeight()) / 2 + fm.getAscent();
                g.drawString(label, x + (cellW - fm.stringWidth(label)) / 2, baseline);
            }
        } finally {
            g.dispose();
        }
        return sheet;
    }

    /** Renders the sheet and writes it as a PNG, atomically (see {@link #writePng}). */
    public static void write(MorphMesh model, Path png, GlApi api, int cellW, int cellH, double yaw)
            throws IOException {
        write(model, png, api, cellW, cellH, yaw, Framing.HEAD);
    }

    /** As above, with the camera framing each cell as {@code framing} says. */
    public static void write(
            MorphMesh model, Path png, GlApi api, int cellW, int cellH, double yaw, Framing framing)
            throws IOException {
        writePng(render(model, api, cellW, cellH, yaw, framing), png);
    }

    /**
     * Writes an image as PNG through a temporary file in the target's directory and a rename, so a
     * reader never sees half a file and a failure leaves any old file in place.
     */
    public static void writePng(BufferedImage image, Path png) throws IOException {
        AtomicFiles.write(
                png,
                out -> {
                    if (!ImageIO.write(image, "png", out)) {
                        throw new IOException("no PNG writer in this Java runtime");
                    }
                });
    }

    private static String fit(String label, FontMetrics fm, int width) {
        if (fm.stringWidth(label) <= width) {
            return label;
        }
        String s = label;
        while (s.length() > 1 && fm.stringWidth(s + "…") > width) {
            s = s.substring(0, s.length() - 1);
        }
        return s + "…";
    }
}
