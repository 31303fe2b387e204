package org.mobiface.export;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.emulator.gl.GlApi;
import org.mobiface.emulator.gl.ImageMeasures;
import org.mobiface.emulator.gl.ProceduralHead;

/** The labelled grid of targets, rendered offscreen (run under xvfb-run -a). */
class ContactSheetTest {
    private static final int CW = 120;
    private static final int CH = 160;
    private static final MorphMesh HEAD = ProceduralHead.build();

    @Test
    void oneLabelledCellPerTargetAndNeutralFirst() {
        assertEquals(List.of("neutral", "jawDrop", "cheekLeft"), ContactSheet.labels(HEAD));
        BufferedImage sheet = ContactSheet.render(HEAD, "es2", CW, CH);
        ImageMeasures.save(sheet, "contact-sheet-es2");
        int cols = ContactSheet.columns(3);
        int band = ContactSheet.labelHeight(CH);
        assertEquals(2, cols);
        assertEquals(ContactSheet.GAP + cols * (CW + ContactSheet.GAP), sheet.getWidth());
        assertEquals(ContactSheet.GAP + 2 * (CH + band + ContactSheet.GAP), sheet.getHeight());

        List<BufferedImage> cells = new ArrayList<>();
        List<Integer> ink = new ArrayList<>();
        for (int i = 0; i < 3; i++) {
            int x = ContactSheet.GAP + (i % cols) * (CW + ContactSheet.GAP);
            int y = ContactSheet.GAP + (i / cols) * (CH + band + ContactSheet.GAP);
            BufferedImage cell = sheet.getSubimage(x, y, CW, CH);
            cells.add(cell);
            assertTrue(ImageMeasures.foregroundCount(cell) > CW * CH / 5, "cell " + i + " empty");
            ink.add(darkPixels(sheet, x, y + CH, CW, band));
        }
        // Every cell is labelled, and the labels' ink grows with their length.
        for (int i = 0; i < 3; i++) {
            assertTrue(ink.get(i) > 30, "no label under cell " + i + ": " + ink);
        }
        assertTrue(ink.get(2) > ink.get(0), "cheekLeft has more ink than neutral: " + ink);
        // The fourth slot of the 2x2 grid stays blank, without a label.
        int x3 = ContactSheet.GAP + (CW + ContactSheet.GAP);
        int y3 = ContactSheet.GAP + (CH + band + ContactSheet.GAP);
        assertEquals(0, darkPixels(sheet, x3, y3, CW, CH + band));
        // Targets at weight 1 look different from the neutral cell.
        assertTrue(ImageMeasures.changedPixels(cells.get(0), cells.get(1), 0, CH) > 300);
        assertTrue(ImageMeasures.changedPixels(cells.get(0), cells.get(2), 0, CH) > 300);
    }

    @Test
    void aTargetNamedNeutralIsTheNeutralCell() {
        List<MorphTarget> targets = new ArrayList<>();
        targets.add(new MorphTarget("neutral", new int[0], new float[0], new float[0]));
        targets.addAll(HEAD.targets());
        MorphMesh m = new MorphMesh(HEAD.base(), targets, List.of());
        assertEquals(List.of("neutral", "jawDrop", "cheekLeft"), ContactSheet.labels(m));
    }

    @Test
    void writesThePngAtomicallyThroughTheFixedFunctionPath(@TempDir Path dir) throws Exception {
        Path png = dir.resolve("sheets/head.png");
        Files.createDirectories(png.getParent()); // writers never make missing folders (issue 14)
        ContactSheet.write(HEAD, png, GlApi.ES1, CW, CH, 30);
        BufferedImage back = ImageIO.read(png.toFile());
        ImageMeasures.save(back, "contact-sheet-es1-yaw30");
        assertEquals(ContactSheet.GAP + 2 * (CW + ContactSheet.GAP), back.getWidth());
        try (Stream<Path> files = Files.list(png.getParent())) {
            assertEquals(List.of(png), files.toList(), "no temporary file left behind");
        }
    }

    private static int darkPixels(BufferedImage img, int x0, int y0, int w, int h) {
        int n = 0;
        for (int y = y0; y < y0 + h; y++) {
            for (int x = x0; x < x0 + w; x++) {
                int rgb = img.getRGB(x, y);
                if ((rgb >> 16 & 255) < 128 && (rgb >> 8 & 255) < 128 && (rgb & 255) < 128) {
                    n++;
                }
            }
        }
        return n;
    }
}
