package org.mobiface.core.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * The fixed-point blender's int-only product is the 64-bit {@code (w·d + 0x8000) >> 16} exactly,
 * over the whole range the blender uses it on (|w| ≤ 2^16, |d| < 2^30), edges and signs included.
 */
class FixedPointProductTest {
    private static int reference(int w, int d) {
        return (int) ((w * (long) d + 0x8000L) >> 16);
    }

    @Test
    void equalsTheLongProductEverywhereTheBlenderUsesIt() {
        int[] ws = {0, 1, -1, 255, 256, -256, 32767, 32768, -32768, 65535, 65536, -65535, -65536};
        int[] ds = {
            0,
            1,
            -1,
            255,
            256,
            -255,
            -256,
            65535,
            65536,
            -65536,
            0x7fff,
            0x8000,
            -0x8000,
            (1 << 30) - 1,
            -(1 << 30) + 1,
            123456789,
            -123456789
        };
        for (int w : ws) {
            for (int d : ds) {
                assertEquals(reference(w, d), FixedPointBlender.product(w, d), w + " × " + d);
            }
        }
        Random rnd = new Random(15);
        for (int i = 0; i < 2_000_000; i++) {
            int w = rnd.nextInt(131073) - 65536;
            int d = rnd.nextInt() >> (2 + rnd.nextInt(24)); // every magnitude below 2^30
            assertEquals(reference(w, d), FixedPointBlender.product(w, d), w + " × " + d);
        }
    }
}
