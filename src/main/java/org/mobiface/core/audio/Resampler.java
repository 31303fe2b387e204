package org.mobiface.core.audio;

/**
 * Changes the sample rate of a mono signal by band-limited interpolation: each output sample is the
 * input convolved with a Hann-windowed sinc whose cut-off is the lower of the two Nyquist
 * frequencies (Smith, "Digital Audio Resampling", ccrma.stanford.edu/~jos/resample/, the method of
 * libsamplerate and resampy, here with a small kernel of {@value #ZERO_CROSSINGS} zero crossings:
 * plenty for analysis, about 60 dB of stop-band rejection).
 *
 * <p>Output sample n sits at input time {@code n * inRate / outRate}, so sample 0 stays sample 0
 * and the output has {@code round(length * outRate / inRate)} samples. The kernel is tabulated once
 * per call ({@value #TABLE_STEPS} steps per zero crossing, linearly interpolated). Thread-safe (no
 * state).
 */
public final class Resampler {
    static final int ZERO_CROSSINGS = 16;
    static final int TABLE_STEPS = 256;

    private Resampler() {}

    public static float[] resample(float[] in, int inRate, int outRate) {
        if (inRate <= 0 || outRate <= 0) {
            throw new IllegalArgumentException(
                    "rates must be positive: " + inRate + ", " + outRate);
        }
        if (inRate == outRate) {
            return in.clone();
        }
        int outLength = (int) Math.round(in.length * (double) outRate / inRate);
        float[] out = new float[outLength];
        double cutoff = Math.min(1.0, outRate / (double) inRate); // of the input's Nyquist
        double halfWidth = ZERO_CROSSINGS / cutoff; // kernel half-width in input samples
        float[] table = kernelTable();
        double step = inRate / (double) outRate;
        for (int n = 0; n < outLength; n++) {
            double t = n * step;
            int first = (int) Math.ceil(t - halfWidth);
            int last = (int) Math.floor(t + halfWidth);
            double sum = 0;
            for (int k = Math.max(first, 0); k <= Math.min(last, in.length - 1); k++) {
                double x = Math.abs(t - k) * cutoff; // in zero crossings of the kernel
                sum += in[k] * lookup(table, x);
            }
            out[n] = (float) (sum * cutoff);
        }
        return out;
    }

    private static float[] kernelTable() {
        float[] table = new float[ZERO_CROSSINGS * TABLE_STEPS + 2];
        table[0] = 1f;
        for (int i = 1; i < table.length; i++) {
            double x = i / (double) TABLE_STEPS;
            double sinc = Math.sin(Math.PI * x) / (Math.PI * x);
            double window =
                    x >= ZERO_CROSSINGS ? 0 : 0.5 + 0.5 * Math.cos(Math.PI * x / ZERO_CROSSINGS);
            table[i] = (float) (sinc * window);
        }
        return table;
    }

    private static double lookup(float[] table, double x) {
        double p = x * TABLE_STEPS;
        int i = (int) p;
        if (i >= table.length - 1) {
            return 0;
        }
        double frac = p - i;
        return table[i] + (table[i + 1] - table[i]) * frac;
    }
}
