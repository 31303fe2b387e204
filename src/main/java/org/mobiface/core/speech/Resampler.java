package org.mobiface.core.speech;

/**
 * Changes the sample rate of a piece of 16-bit audio by band-limited (windowed-sinc) interpolation,
 * and maps sample positions between the rates, so that speech from engines with different rates
 * (FreeTTS kevin16 at 16 kHz, espeak-ng at 22,050 Hz) can share one clock.
 *
 * <p>Positions map by {@code p → round(p · to / from)}, which is monotone, so labels that tiled the
 * source tile the result and a piece of {@code n} samples becomes exactly {@code position(n)}
 * samples: a phone that ended at its chunk's end still does. Each piece is resampled on its own,
 * with nothing outside it (zero), so one chunk never bleeds into the next and a break stays an
 * exact zero run.
 *
 * <p>The kernel is a sinc cut off at the lower of the two Nyquist frequencies, windowed with a Hann
 * window over {@link #HALF_WIDTH} zero crossings each side: about 40 dB of stop-band rejection,
 * plenty for speech going up from 16 kHz (nothing above 8 kHz to alias) and adequate going down.
 *
 * <p>Stateless and thread-safe.
 */
public final class Resampler {
    /** Zero crossings of the sinc each side of the centre. */
    static final int HALF_WIDTH = 16;

    private Resampler() {}

    /** {@code round(p · to / from)}, exactly, in integers. */
    public static long position(long p, int from, int to) {
        return (2 * p * to + from) / (2L * from);
    }

    /**
     * Resamples {@code src[0, count)} at {@code from} Hz, a piece that starts at sample {@code
     * first} of the source clock, into the {@code position(first + count) - position(first)}
     * samples it covers at {@code to} Hz.
     */
    public static short[] resample(short[] src, int count, long first, int from, int to) {
        long outFirst = position(first, from, to);
        int n = (int) (position(first + count, from, to) - outFirst);
        short[] out = new short[n];
        if (from == to) {
            System.arraycopy(src, 0, out, 0, Math.min(n, count));
            return out;
        }
        double cutoff = Math.min(1.0, to / (double) from); // of the source's Nyquist frequency
        double reach = HALF_WIDTH / cutoff; // kernel half width in source samples
        for (int j = 0; j < n; j++) {
            // Source time of output sample j, relative to the piece's first sample.
            double t = (outFirst + j) * (double) from / to - first;
            int lo = Math.max(0, (int) Math.ceil(t - reach));
            int hi = Math.min(count - 1, (int) Math.floor(t + reach));
            double acc = 0;
            for (int k = lo; k <= hi; k++) {
                double x = t - k;
                acc += src[k] * kernel(x * cutoff) * cutoff * hann(x / reach);
            }
            long v = Math.round(acc);
            out[j] = (short) Math.max(Short.MIN_VALUE, Math.min(Short.MAX_VALUE, v));
        }
        return out;
    }

    private static double kernel(double x) {
        if (Math.abs(x) < 1e-9) {
            return 1;
        }
        double px = Math.PI * x;
        return Math.sin(px) / px;
    }

    private static double hann(double u) {
        return Math.abs(u) >= 1 ? 0 : 0.5 * (1 + Math.cos(Math.PI * u));
    }
}
