package org.mobiface.core.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * The fixed-point blender's int-only products are the 64-bit {@code (w·d + 0x8000) >> 16} exactly,
 * over the whole range the blender uses them on (|w| ≤ 2^16, |d| < 2^30; the plain int product
 * where {@code narrow} says so), edges and signs included.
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

    /** Every weight of the range, against deltas at the low half's edges and the range's. */
    @Test
    void splitIsExactForEveryWeightAtTheLowHalfsEdges() {
        int[] lows = {0, 1, 0x7fff, 0x8000, 0x8001, 0xfffe, 0xffff};
        int[] highs = {0, 1, -1, 2, -2, 0x3fff, -0x4000, 0x1234, -0x1234};
        for (int w = -65536; w <= 65536; w++) {
            for (int h : highs) {
                for (int l : lows) {
                    int d = (h << 16) | l;
                    int got = FixedPointBlender.product(w, d);
                    if (Math.abs((long) d) < (1 << 30) && got != reference(w, d)) {
                        assertEquals(reference(w, d), got, w + " × " + d);
                    }
                }
            }
        }
    }

    /**
     * Where {@code narrow} admits the plain int product, at its boundary (the largest delta it
     * admits for each weight, both signs), the plain product is the 64-bit one; one past the
     * boundary it is refused.
     */
    @Test
    void narrowAdmitsThePlainProductExactlyWhereItFits() {
        Random rnd = new Random(16);
        for (int i = 0; i < 200_000; i++) {
            int w = i < 65537 ? i : rnd.nextInt(65537);
            int largest = w == 0 ? Integer.MAX_VALUE : (Integer.MAX_VALUE - 0x8000) / w;
            for (int sw : new int[] {w, -w}) {
                if (!FixedPointBlender.narrow(sw, largest)) {
                    fail(sw + " refused up to " + largest);
                }
                if (largest < Integer.MAX_VALUE && FixedPointBlender.narrow(sw, largest + 1)) {
                    fail(sw + " admitted up to " + (largest + 1));
                }
                for (int d : new int[] {largest, -largest, largest - 1, 1 - largest}) {
                    int got = (sw * d + 0x8000) >> 16;
                    if (got != reference(sw, d)) {
                        assertEquals(reference(sw, d), got, sw + " × " + d);
                    }
                }
            }
        }
    }
}
