package org.mobiface.core.align;

import java.util.ArrayList;
import java.util.List;
import org.mobiface.core.audio.PcmRecording;
import org.mobiface.core.audio.Resampler;
import org.mobiface.core.speech.EmotionSpan;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;

/**
 * Forced alignment by "synthesise and align": a synthesised reading of the transcript, whose
 * phones, words, marks and emotion spans are exact on its own sample clock, is aligned to the
 * recording by dynamic time warping of MFCC sequences, and every boundary is carried through the
 * warping path onto the recording's clock. The result is an {@link Utterance} with the recording's
 * samples and the reference's labels, which everything after speech consumes unchanged.
 *
 * <p>This is the method of aeneas (Pettarin, github.com/readbeyond/aeneas, "How does this thing
 * work?", 2015–2017), itself after Malfait et al. ("Text-independent alignment of speech with
 * synthesized speech", and the TTS-DTW aligners reviewed by Hosom, "Speech recognition using neural
 * networks at the phonetic level", 2000). Features: {@link Mfcc} (Davis and Mermelstein 1980) with
 * cepstral mean and variance normalisation per signal (Viikki and Laurila, "Cepstral domain
 * segmental feature vector normalization for noise robust speech recognition", Speech Communication
 * 25, 1998), which removes most of the difference between two voices' average spectra; alignment:
 * {@link Dtw} (Sakoe and Chiba 1978; FastDTW, Salvador and Chan 2007, to bound memory).
 *
 * <p>Stages: {@link #features} (resample to {@value #ANALYSIS_RATE} Hz, MFCC, normalise) → {@link
 * Dtw#align} → {@link #boundaryMap} (per reference frame boundary, the recording frame boundary the
 * path pairs with it) → {@link #carry} (each label's start and end through that map, linearly
 * between frame boundaries) → {@link #confidence} (against {@link #reversedCost}).
 *
 * <p>Limits, said plainly: the warp can only be as good as the acoustic similarity of the two
 * voices; DTW has no notion of a phone, so a word the speaker skips or adds is absorbed by its
 * neighbours, and a boundary inside a long steady sound is placed where the spectra best agree,
 * which is not always where a phonetician would put it. Thread-safe (no state).
 */
public final class ForcedAligner {
    /** The rate both signals are analysed at. */
    public static final int ANALYSIS_RATE = 16000;

    /** 5 ms between frames. */
    static final int HOP = 80;

    /** 25 ms windows. */
    static final int WINDOW = 400;

    /** FastDTW window half-width at full resolution, in frames (100 ms). */
    static final int RADIUS = 20;

    private ForcedAligner() {}

    /** An aligned recording and how well it matched. Immutable. */
    public static final class Result {
        private final Utterance utterance;
        private final double confidence;
        private final double pathCost;
        private final double baselineCost;

        Result(Utterance utterance, double confidence, double pathCost, double baselineCost) {
            this.utterance = utterance;
            this.confidence = confidence;
            this.pathCost = pathCost;
            this.baselineCost = baselineCost;
        }

        /** The recording's samples with the reference's labels on the recording's clock. */
        public Utterance utterance() {
            return utterance;
        }

        /**
         * How much better the transcript explains the recording than its own sounds reversed:
         * {@code 1 - pathCost / baselineCost}, clipped to [0, 1]. See {@link
         * ForcedAligner#confidence}.
         */
        public double confidence() {
            return confidence;
        }

        /** Mean feature distance along the warping path. */
        public double pathCost() {
            return pathCost;
        }

        /** Mean feature distance along the best path of the reversed reference. */
        public double baselineCost() {
            return baselineCost;
        }
    }

    /**
     * Aligns the reference's labels onto the recording.
     *
     * @param reference synthesised speech of the transcript, labels exact on its clock
     * @param recording the recorded speech
     */
    public static Result align(Utterance reference, PcmRecording recording) {
        float[] ref = toFloat(reference);
        float[][] a = features(ref, reference.sampleRate());
        float[][] b = features(recording.toFloat(), recording.sampleRate());
        WarpPath path = Dtw.align(a, b, RADIUS);
        double[] map = boundaryMap(path, a.length, b.length);
        Utterance u = carry(reference, recording, map);
        double baseline = reversedCost(a, b);
        return new Result(u, confidence(path.meanCost(), baseline), path.meanCost(), baseline);
    }

    private static float[] toFloat(Utterance u) {
        float[] f = new float[u.length()];
        for (int i = 0; i < f.length; i++) {
            f[i] = u.sample(i) / 32768f;
        }
        return f;
    }

    /**
     * MFCCs at the analysis rate, each coefficient normalised to zero mean and unit variance, with
     * their first differences over ±2 frames appended (measured: 3 ms better median word error on
     * espeak-ng recordings, 5 ms on a noisy one, for twice the distance cost).
     */
    static float[][] features(float[] signal, int rate) {
        float[] x = Resampler.resample(signal, rate, ANALYSIS_RATE);
        float[][] m = Mfcc.compute(x, ANALYSIS_RATE, HOP, WINDOW);
        normalise(m);
        return withDeltas(m);
    }

    /** Appends first differences (over +-2 frames, halved weight) to each row. */
    static float[][] withDeltas(float[][] m) {
        int n = m.length;
        int d = m[0].length;
        float[][] out = new float[n][2 * d];
        for (int i = 0; i < n; i++) {
            float[] a = m[Math.max(0, i - 2)];
            float[] b = m[Math.min(n - 1, i + 2)];
            System.arraycopy(m[i], 0, out[i], 0, d);
            for (int f = 0; f < d; f++) {
                out[i][d + f] = 0.5f * (b[f] - a[f]);
            }
        }
        return out;
    }

    static void normalise(float[][] m) {
        if (m.length == 0) {
            return;
        }
        int d = m[0].length;
        for (int f = 0; f < d; f++) {
            double mean = 0;
            for (float[] row : m) {
                mean += row[f];
            }
            mean /= m.length;
            double var = 0;
            for (float[] row : m) {
                var += (row[f] - mean) * (row[f] - mean);
            }
            double sd = Math.sqrt(var / m.length);
            double scale = sd > 1e-9 ? 1 / sd : 0;
            for (float[] row : m) {
                row[f] = (float) ((row[f] - mean) * scale);
            }
        }
    }

    /**
     * For every frame boundary {@code k} of the reference (0..n, boundary k before frame k) the
     * matching boundary on the recording's frames (0..m, fractional): half-way between the end of
     * the recording frames paired with reference frame k-1 and the start of those paired with frame
     * k. Where the recording lingers (a horizontal run) that is exactly the run's edge; where the
     * reference lingers (a vertical run) the boundaries share the middle of one recording frame.
     * Non-decreasing, from 0 to m.
     */
    static double[] boundaryMap(WarpPath path, int n, int m) {
        int[][] cols = path.columnsPerRow(n);
        int[] first = cols[0];
        int[] last = cols[1];
        double[] map = new double[n + 1];
        map[0] = 0;
        map[n] = m;
        for (int k = 1; k < n; k++) {
            map[k] = Math.max(map[k - 1], (last[k - 1] + 1 + first[k]) / 2.0);
        }
        return map;
    }

    /** The reference's labels on the recording's clock; the recording's samples. */
    static Utterance carry(Utterance reference, PcmRecording recording, double[] map) {
        Clock c = new Clock(reference, recording, map);
        List<TimedLabel> words = c.labels(reference.words());
        List<TimedLabel> phones = c.labels(reference.phones());
        List<TimedLabel> marks = c.labels(reference.marks());
        List<TimedLabel> chunks = c.labels(reference.chunks());
        List<EmotionSpan> spans = new ArrayList<>();
        for (EmotionSpan e : reference.expressions()) {
            long s = c.at(e.start());
            spans.add(new EmotionSpan(e.emotion(), e.intensity(), s, Math.max(s, c.at(e.end()))));
        }
        return new Utterance(
                recording.sampleRate(), recording.samples(), words, phones, marks, spans, chunks);
    }

    /** A reference sample position → recording sample position. */
    private static final class Clock {
        final double[] map;
        final double refToAnalysis;
        final double analysisToRec;
        final long refLength;
        final long recLength;

        Clock(Utterance reference, PcmRecording recording, double[] map) {
            this.map = map;
            this.refToAnalysis = ANALYSIS_RATE / (double) reference.sampleRate();
            this.analysisToRec = recording.sampleRate() / (double) ANALYSIS_RATE;
            this.refLength = reference.length();
            this.recLength = recording.length();
        }

        long at(long refSample) {
            if (refSample >= refLength) {
                return recLength;
            }
            double p = refSample * refToAnalysis / HOP;
            int k = (int) Math.floor(p);
            double frac = p - k;
            int n = map.length - 1;
            double frames;
            if (k >= n) {
                frames = map[n];
            } else {
                frames = map[k] + frac * (map[k + 1] - map[k]);
            }
            long s = Math.round(frames * HOP * analysisToRec);
            return Math.max(0, Math.min(recLength, s));
        }

        List<TimedLabel> labels(List<TimedLabel> in) {
            List<TimedLabel> out = new ArrayList<>(in.size());
            for (TimedLabel t : in) {
                long s = at(t.start());
                long e = Math.max(s, at(t.end()));
                out.add(new TimedLabel(t.label(), s, e));
            }
            return out;
        }
    }

    /**
     * The mean path cost of the best warp of the reference played backwards onto the recording: the
     * same voice, the same sounds in the same amounts, but in an order unrelated to the
     * recording's. It is what DTW's freedom alone achieves on material that does not match.
     */
    static double reversedCost(float[][] a, float[][] b) {
        float[][] r = new float[a.length][];
        for (int i = 0; i < a.length; i++) {
            r[i] = a[a.length - 1 - i];
        }
        return Dtw.align(r, b, RADIUS).meanCost();
    }

    /**
     * {@code 1 - pathCost / reversedCost}, clipped to [0, 1]: how much better the transcript in its
     * order explains the recording than the same sounds in reverse. Measured (docs/alignment.md):
     * 0.37 for FreeTTS kevin, 0.18–0.19 for espeak-ng reading the transcript, 0.00–0.04 for a
     * transcript of other words and 0.01 for white noise.
     */
    static double confidence(double pathCost, double baselineCost) {
        if (!(baselineCost > 0)) {
            return 0;
        }
        return Math.max(0, Math.min(1, 1 - pathCost / baselineCost));
    }
}
