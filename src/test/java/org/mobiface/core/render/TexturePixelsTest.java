package org.mobiface.core.render;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.ByteBuffer;
import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.TextureImage;

class TexturePixelsTest {
    @Test
    void sidesBecomeNearPowersOfTwoWithinTheLimit() {
        assertEquals(1, TexturePixels.powerOfTwoAtMost(1));
        assertEquals(64, TexturePixels.powerOfTwoAtMost(64));
        assertEquals(64, TexturePixels.powerOfTwoAtMost(80));
        assertEquals(128, TexturePixels.powerOfTwoAtMost(100));
        assertEquals(1024, TexturePixels.powerOfTwoAtMost(5000));
    }

    @Test
    void rowsAreFlippedAndArgbBecomesRgba() {
        // 1x2: top red, bottom blue (half transparent).
        TextureImage img = new TextureImage("t", 1, 2, new int[] {0xFFFF0000, 0x800000FF});
        ByteBuffer b = TexturePixels.rgbaBottomUp(img, 1, 2);
        // GL row 0 is the bottom row of the image.
        assertEquals(0, b.get(0) & 255);
        assertEquals(255, b.get(2) & 255);
        assertEquals(0x80, b.get(3) & 255);
        assertEquals(255, b.get(4) & 255);
        assertEquals(255, b.get(7) & 255);
    }

    @Test
    void resamplingKeepsAFlatColour() {
        int[] px = new int[3 * 5];
        java.util.Arrays.fill(px, 0xFF336699);
        ByteBuffer b = TexturePixels.rgbaBottomUp(new TextureImage("t", 3, 5, px), 4, 4);
        for (int i = 0; i < 16; i++) {
            assertEquals(0x33, b.get(i * 4) & 255);
            assertEquals(0x66, b.get(i * 4 + 1) & 255);
            assertEquals(0x99, b.get(i * 4 + 2) & 255);
        }
    }
}
