package org.mobiface.core.audio;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** A tone keeps its frequency and level through resampling; a tone above the new Nyquist goes. */
class ResamplerTest {
    private static float[] tone(double hz, int rate, double seconds) {
        float[] x = new float[(int) (rate * seconds)];
        for (int i = 0; i < x.length; i++) {
            x[i] = (float) (0.5 * Math.sin(2 * Math.PI * hz * i / rate));
        }
        return x;
    }

    private static double rms(float[] x, int from, int to) {
        double s = 0;
        for (int i = from; i < to; i++) {
            s += x[i] * x[i];
        }
        return Math.sqrt(s / (to - from));
    }

    @Test
    void aToneSurvivesDownAndUpsampling() {
        for (int[] rates :
                new int[][] {{44100, 16000}, {8000, 16000}, {22050, 16000}, {48000, 16000}}) {
            float[] in = tone(1000, rates[0], 1);
            float[] out = Resampler.resample(in, rates[0], rates[1]);
            assertEquals(Math.round(in.length * (double) rates[1] / rates[0]), out.length);
            float[] want = tone(1000, rates[1], 1);
            double err = 0;
            for (int i = 1000; i < out.length - 1000; i++) {
                err = Math.max(err, Math.abs(out[i] - want[i]));
            }
            assertTrue(err < 0.01, rates[0] + " -> " + rates[1] + ": max error " + err);
        }
    }

    @Test
    void aToneAboveTheNewNyquistIsRemoved() {
        float[] out = Resampler.resample(tone(11000, 44100, 1), 44100, 16000);
        double level = rms(out, 1000, out.length - 1000);
        assertTrue(
                level < 0.5 / Math.sqrt(2) * 0.01, "11 kHz after 16 kHz resampling: rms " + level);
    }
}
