package org.mobiface.export;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.math.BigDecimal;
import java.math.RoundingMode;
import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * FixedDecimal writes exactly the text the timeline writer wrote through BigDecimal before it
 * (rounded half-even, trailing zeros stripped, BigDecimal's toString, 0 for any zero): on random
 * weights, times and ratios, on exact ties, on values a hair either side of a half, on integers
 * whose stripped form is scientific (10 s is 1E+1) and on huge values.
 */
class FixedDecimalTest {
    /** The writer's former rounding, verbatim. */
    private static String reference(double v, int decimals) {
        BigDecimal d = new BigDecimal(v).setScale(decimals, RoundingMode.HALF_EVEN);
        return (d.signum() == 0 ? BigDecimal.ZERO : d.stripTrailingZeros()).toString();
    }

    /** The writer's former seconds, verbatim. */
    private static String referenceRatio(long samples, int rate) {
        return BigDecimal.valueOf(samples)
                .divide(BigDecimal.valueOf(rate), 6, RoundingMode.HALF_EVEN)
                .stripTrailingZeros()
                .toString();
    }

    private static String format(FixedDecimal f, double v, int decimals) {
        int n = f.format(v, decimals);
        return new String(f.chars(), 0, n);
    }

    @Test
    void randomWeightsAndTimesMatchBigDecimal() {
        FixedDecimal f = new FixedDecimal();
        Random rnd = new Random(15);
        for (int i = 0; i < 50_000; i++) {
            float w = (rnd.nextFloat() * 2.2f) - 1.1f; // weights, as floats widened
            assertEquals(reference(w, 4), format(f, w, 4), "weight " + w);
            double t = rnd.nextInt(200_000) / 30.0; // frame times at 30 fps
            assertEquals(reference(t, 6), format(f, t, 6), "time " + t);
            double m = rnd.nextGaussian() * Math.pow(10, rnd.nextInt(12) - 6);
            int d = rnd.nextInt(9);
            assertEquals(reference(m, d), format(f, m, d), "value " + m + " at " + d);
        }
    }

    @Test
    void tiesAndNearTiesRoundLikeBigDecimal() {
        FixedDecimal f = new FixedDecimal();
        // Exact binary ties at 4 decimals are k/32 with k odd: 0.03125 -> 0.0312, 0.09375 ->
        // 0.0938.
        for (int k = -64; k <= 64; k++) {
            double v = k / 32.0;
            assertEquals(reference(v, 4), format(f, v, 4), "tie " + v);
            for (double near : new double[] {Math.nextUp(v), Math.nextDown(v)}) {
                assertEquals(reference(near, 4), format(f, near, 4), "near tie " + near);
            }
        }
        assertEquals("0.0312", format(f, 0.03125, 4));
        assertEquals("0.0938", format(f, 0.09375, 4));
        // Decimal halves are not exact in binary: whichever side the double lies on.
        for (double v : new double[] {0.00005, 0.00015, 0.12345, 1.00005, 2.5e-7, 0.0000005}) {
            for (int d = 0; d <= 8; d++) {
                assertEquals(reference(v, d), format(f, v, d), v + " at " + d);
                assertEquals(reference(-v, d), format(f, -v, d), -v + " at " + d);
            }
        }
    }

    @Test
    void zerosIntegersAndHugeValuesMatchBigDecimal() {
        FixedDecimal f = new FixedDecimal();
        double[] values = {
            0,
            -0.0,
            1e-9,
            -1e-9,
            1,
            -1,
            10,
            100,
            120,
            1230,
            10.5,
            20,
            1e7,
            4.5e15,
            1e300,
            -1e300,
            Double.MAX_VALUE,
            Double.MIN_VALUE,
            0x1p52,
            0x1p53 + 2,
            123456789.123456789
        };
        for (double v : values) {
            for (int d = 0; d <= 8; d++) {
                assertEquals(reference(v, d), format(f, v, d), v + " at " + d);
            }
        }
        assertEquals("1E+1", format(f, 10.0, 6));
        assertEquals("1.2E+2", format(f, 120.0, 4));
        assertEquals("0", format(f, -0.00001, 4));
    }

    @Test
    void ratiosMatchBigDecimalDivision() {
        FixedDecimal f = new FixedDecimal();
        Random rnd = new Random(16);
        int[] rates = {8000, 16000, 22050, 44100, 48000, 7, 3};
        for (int i = 0; i < 50_000; i++) {
            int rate = rates[rnd.nextInt(rates.length)];
            long samples = rnd.nextInt(100_000_000) - (i % 10 == 0 ? 50_000_000 : 0);
            int n = f.ratio(samples, rate, 6);
            assertEquals(
                    referenceRatio(samples, rate),
                    new String(f.chars(), 0, n),
                    samples + "/" + rate);
        }
        // Exact ties at the 7th decimal: 1/2000000 s and 3/2000000 s.
        int n = f.ratio(1, 2_000_000, 6);
        assertEquals(referenceRatio(1, 2_000_000), new String(f.chars(), 0, n));
        n = f.ratio(3, 2_000_000, 6);
        assertEquals(referenceRatio(3, 2_000_000), new String(f.chars(), 0, n));
        n = f.ratio(Long.MAX_VALUE / 3, 16000, 6);
        assertEquals(referenceRatio(Long.MAX_VALUE / 3, 16000), new String(f.chars(), 0, n));
        n = f.ratio(160_000, 16000, 6);
        assertEquals("1E+1", new String(f.chars(), 0, n));
    }

    @Test
    void notANumberFailsAsBigDecimalDoes() {
        FixedDecimal f = new FixedDecimal();
        assertThrows(NumberFormatException.class, () -> f.format(Double.NaN, 4));
        assertThrows(NumberFormatException.class, () -> f.format(Double.POSITIVE_INFINITY, 4));
    }
}
