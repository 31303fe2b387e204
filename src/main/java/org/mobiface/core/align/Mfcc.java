package org.mobiface.core.align;

/**
 * Mel-frequency cepstral coefficients (Davis and Mermelstein, "Comparison of parametric
 * representations for monosyllabic word recognition in continuously spoken sentences", IEEE Trans.
 * ASSP 28(4), 1980), computed the way Sphinx and aeneas do: pre-emphasis 0.97, a Hamming window,
 * power spectrum by FFT, {@value #FILTERS} triangular mel filters from 133.33 to 6855.5 Hz, log,
 * DCT-II. Coefficient 0 is the log energy of the frame (in the same DCT scale).
 *
 * <p>Frame {@code i} owns samples {@code [i * hop, (i + 1) * hop)}; its window is centred on the
 * middle of that span (zeros outside the signal), so a boundary at sample {@code b * hop} is
 * exactly the boundary between frames {@code b - 1} and {@code b}.
 *
 * <p>Thread-safe (each call allocates its own scratch). Stages: {@link #preEmphasis}, {@link
 * #melFilterBank}, {@link #frames}.
 */
public final class Mfcc {
    /** Coefficients per frame, c0..c12. */
    public static final int COEFFICIENTS = 13;

    static final int FILTERS = 40;
    static final double LOW_HZ = 133.3333;
    static final double HIGH_HZ = 6855.4976;
    static final double PRE_EMPHASIS = 0.97;

    private Mfcc() {}

    /**
     * @param signal mono samples, floats in about [-1, 1]
     * @param rate their sample rate (8 kHz or more)
     * @param hop samples between frames
     * @param window window length in samples (at least hop)
     * @return one row of {@link #COEFFICIENTS} per frame; {@code ceil(length / hop)} frames
     */
    public static float[][] compute(float[] signal, int rate, int hop, int window) {
        if (hop <= 0 || window < hop) {
            throw new IllegalArgumentException("hop " + hop + ", window " + window);
        }
        float[] x = preEmphasis(signal);
        int fft = Integer.highestOneBit(window - 1) << 1;
        double[][] filters = melFilterBank(rate, fft);
        return frames(x, hop, window, fft, filters);
    }

    static float[] preEmphasis(float[] s) {
        float[] x = new float[s.length];
        for (int i = 0; i < s.length; i++) {
            x[i] = (float) (s[i] - PRE_EMPHASIS * (i > 0 ? s[i - 1] : 0));
        }
        return x;
    }

    /** {@link #FILTERS} triangles on the mel scale, as weights over bins 0..fft/2. */
    static double[][] melFilterBank(int rate, int fft) {
        int bins = fft / 2 + 1;
        double high = Math.min(HIGH_HZ, rate / 2.0);
        double melLow = mel(LOW_HZ);
        double melHigh = mel(high);
        double[] edges = new double[FILTERS + 2];
        for (int i = 0; i < edges.length; i++) {
            edges[i] = hz(melLow + (melHigh - melLow) * i / (FILTERS + 1));
        }
        double[][] w = new double[FILTERS][bins];
        for (int f = 0; f < FILTERS; f++) {
            double lo = edges[f];
            double mid = edges[f + 1];
            double hi = edges[f + 2];
            for (int b = 0; b < bins; b++) {
                double hz = b * rate / (double) fft;
                if (hz > lo && hz < hi) {
                    w[f][b] = hz <= mid ? (hz - lo) / (mid - lo) : (hi - hz) / (hi - mid);
                }
            }
        }
        return w;
    }

    private static float[][] frames(float[] x, int hop, int window, int fft, double[][] filters) {
        int count = (x.length + hop - 1) / hop;
        float[][] out = new float[count][COEFFICIENTS];
        double[] hamming = new double[window];
        for (int i = 0; i < window; i++) {
            hamming[i] = 0.54 - 0.46 * Math.cos(2 * Math.PI * i / (window - 1));
        }
        double[][] dct = new double[COEFFICIENTS][FILTERS];
        for (int c = 0; c < COEFFICIENTS; c++) {
            for (int f = 0; f < FILTERS; f++) {
                dct[c][f] = Math.cos(Math.PI * c * (f + 0.5) / FILTERS);
            }
        }
        double[] re = new double[fft];
        double[] im = new double[fft];
        double[] power = new double[fft / 2 + 1];
        double[] logMel = new double[FILTERS];
        for (int i = 0; i < count; i++) {
            int start = i * hop + hop / 2 - window / 2;
            java.util.Arrays.fill(re, 0);
            java.util.Arrays.fill(im, 0);
            for (int k = 0; k < window; k++) {
                int s = start + k;
                re[k] = s >= 0 && s < x.length ? x[s] * hamming[k] : 0;
            }
            Fft.transform(re, im);
            for (int b = 0; b < power.length; b++) {
                power[b] = re[b] * re[b] + im[b] * im[b];
            }
            for (int f = 0; f < FILTERS; f++) {
                double e = 0;
                double[] w = filters[f];
                for (int b = 0; b < power.length; b++) {
                    e += w[b] * power[b];
                }
                logMel[f] = Math.log(e + 1e-10);
            }
            for (int c = 0; c < COEFFICIENTS; c++) {
                double v = 0;
                for (int f = 0; f < FILTERS; f++) {
                    v += dct[c][f] * logMel[f];
                }
                out[i][c] = (float) v;
            }
        }
        return out;
    }

    static double mel(double hz) {
        return 2595 * Math.log10(1 + hz / 700);
    }

    static double hz(double mel) {
        return 700 * (Math.pow(10, mel / 2595) - 1);
    }
}
