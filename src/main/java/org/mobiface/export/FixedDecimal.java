package org.mobiface.export;

import java.math.BigDecimal;
import java.math.RoundingMode;

/**
 * The timeline's numbers as text, fast: a value rounded half-even to a fixed number of decimals,
 * trailing zeros stripped, written as {@link BigDecimal#toString()} writes it. That is the text the
 * timeline JSON has always had ({@code 0.25}, {@code 1}, {@code 0} for any zero, and {@code 1E+1}
 * for 10 s, because a stripped 10 is 1 × 10^1, and {@code 4.5E-7} below 10^−6), produced into a
 * reused {@code char[]} without a {@link BigDecimal} per number: formatting 1,739 frames × 23
 * weights through BigDecimal was most of the timeline's cost after synthesis.
 *
 * <p>How it stays exact: {@code v · 10^d} is computed in double, whose error is at most half an ulp
 * of the product. Unless the product lies within two ulps of a half (where rounding could go either
 * way), rounding it gives the same integer as rounding the exact binary value of {@code v}; the
 * rare values near a half, values beyond 2^52, NaN and the infinities go through {@link BigDecimal}
 * itself (which throws for NaN and infinities, as the writer always did). Ratios of integers
 * ({@link #ratio}: samples over the sample rate) are rounded exactly in long arithmetic.
 *
 * <p>Not thread-safe: one per writer (it owns the buffer).
 */
final class FixedDecimal {
    private static final long[] POW10 = {
        1L, 10L, 100L, 1_000L, 10_000L, 100_000L, 1_000_000L, 10_000_000L, 100_000_000L
    };

    /** Beyond this the double product no longer has a fraction to round. */
    private static final double EXACT_LIMIT = 0x1p52;

    private char[] chars = new char[48];
    private final char[] digits = new char[20];

    /** The buffer the last call wrote into, from index 0. */
    char[] chars() {
        return chars;
    }

    /**
     * Writes {@code v} rounded half-even to {@code decimals} (0..8) places.
     *
     * @return the number of chars written
     */
    int format(double v, int decimals) {
        double x = v * POW10[decimals];
        if (!(Math.abs(x) < EXACT_LIMIT)) {
            return fallback(new BigDecimal(v).setScale(decimals, RoundingMode.HALF_EVEN));
        }
        double floor = Math.floor(x);
        double fraction = x - floor; // exact below 2^52
        double margin = 2 * Math.ulp(x);
        long n;
        if (fraction < 0.5 - margin) {
            n = (long) floor;
        } else if (fraction > 0.5 + margin) {
            n = (long) floor + 1;
        } else {
            return fallback(new BigDecimal(v).setScale(decimals, RoundingMode.HALF_EVEN));
        }
        return unscaled(n, decimals);
    }

    /**
     * Writes {@code numerator / denominator} rounded half-even to {@code decimals} (0..8) places,
     * as {@code BigDecimal.valueOf(numerator).divide(BigDecimal.valueOf(denominator), decimals,
     * HALF_EVEN)} with trailing zeros stripped.
     *
     * @param denominator positive
     */
    int ratio(long numerator, long denominator, int decimals) {
        long scale = POW10[decimals];
        if (Math.abs(numerator) > Long.MAX_VALUE / scale || denominator <= 0) {
            return fallback(
                    BigDecimal.valueOf(numerator)
                            .divide(
                                    BigDecimal.valueOf(denominator),
                                    decimals,
                                    RoundingMode.HALF_EVEN));
        }
        long a = numerator * scale;
        long q = Math.floorDiv(a, denominator);
        long r = a - q * denominator; // 0 <= r < denominator
        long twice = 2 * r; // no overflow: r < denominator <= Long.MAX_VALUE / 2 in practice
        if (twice > denominator || (twice == denominator && (q & 1) != 0)) {
            q++;
        }
        return unscaled(q, decimals);
    }

    /** Writes n × 10^−scale, stripped, in BigDecimal's toString form. */
    private int unscaled(long n, int scale) {
        if (n == 0) {
            chars[0] = '0';
            return 1;
        }
        int len = 0;
        if (n < 0) {
            chars[len++] = '-';
        }
        long m = Math.abs(n); // |n| < 2^53 here, so never Long.MIN_VALUE
        while (m % 10 == 0) {
            m /= 10;
            scale--;
        }
        int count = 0;
        for (long d = m; d != 0; d /= 10) {
            digits[count++] = (char) ('0' + (int) (d % 10));
        }
        // digits[count-1] is the most significant.
        if (scale == 0) {
            for (int i = count - 1; i >= 0; i--) {
                chars[len++] = digits[i];
            }
            return len;
        }
        int exponent = count - 1 - scale;
        if (scale < 0 || exponent < -6) {
            // BigDecimal's scientific form, d.dddE+x or d.dddE-x.
            chars[len++] = digits[count - 1];
            if (count > 1) {
                chars[len++] = '.';
                for (int i = count - 2; i >= 0; i--) {
                    chars[len++] = digits[i];
                }
            }
            chars[len++] = 'E';
            chars[len++] = exponent < 0 ? '-' : '+';
            String e = Integer.toString(Math.abs(exponent));
            for (int i = 0; i < e.length(); i++) {
                chars[len++] = e.charAt(i);
            }
            return len;
        }
        if (count > scale) {
            for (int i = count - 1; i >= scale; i--) {
                chars[len++] = digits[i];
            }
            chars[len++] = '.';
            for (int i = scale - 1; i >= 0; i--) {
                chars[len++] = digits[i];
            }
        } else {
            chars[len++] = '0';
            chars[len++] = '.';
            for (int i = scale; i > count; i--) {
                chars[len++] = '0';
            }
            for (int i = count - 1; i >= 0; i--) {
                chars[len++] = digits[i];
            }
        }
        return len;
    }

    private int fallback(BigDecimal rounded) {
        String s = rounded.signum() == 0 ? "0" : rounded.stripTrailingZeros().toString();
        if (s.length() > chars.length) {
            chars = new char[s.length()]; // a huge double: hundreds of digits
        }
        s.getChars(0, s.length(), chars, 0);
        return s.length();
    }
}
