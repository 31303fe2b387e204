package org.mobiface.speech.recorded;

import java.util.Arrays;
import java.util.Locale;
import org.mobiface.core.align.ForcedAligner;
import org.mobiface.core.audio.PcmRecording;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.Utterance;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * Time to lip-sync a recording, per minute of audio: the recording is FreeTTS {@code kevin} (8 kHz)
 * reading the 199-word paragraph of {@link org.mobiface.speech.freetts.SynthesisBenchmark} (about a
 * minute); the reference is {@code kevin16}. Reported, each the median of five warm runs after one
 * cold one: the reference synthesis (the baseline, measured in the same run), the alignment alone
 * (features, DTW, boundary carry, and the reversed-reference DTW for the confidence), and
 * PocketSphinx phone recognition when the library is installed; as seconds per minute of audio and
 * as a ratio to the synthesis.
 *
 * <p>Run: {@code java -cp target/mobiface.jar:target/lib/* \
 * org.mobiface.speech.recorded.AlignmentBenchmark}. Prints to stdout.
 */
public final class AlignmentBenchmark {
    private static final java.lang.management.ThreadMXBean CPU =
            java.lang.management.ManagementFactory.getThreadMXBean();

    private AlignmentBenchmark() {}

    public static void main(String[] args) {
        Script script =
                Script.ofText(
                        "<benchmark>", org.mobiface.speech.freetts.SynthesisBenchmark.PARAGRAPH);
        Utterance kevin;
        try (FreeTTSSynthesizer k = new FreeTTSSynthesizer("kevin")) {
            k.allocate();
            kevin = k.speak(script, null);
        }
        PcmRecording rec =
                new PcmRecording("kevin.wav", kevin.sampleRate(), kevin.samples(), 1, "mono");
        double minutes = rec.durationSeconds() / 60;
        try (FreeTTSSynthesizer ref = new FreeTTSSynthesizer(FreeTTSSynthesizer.DEFAULT_VOICE)) {
            ref.allocate();
            double[] synth = new double[6];
            double[] align = new double[6];
            double[] alignCpu = new double[6];
            double confidence = 0;
            for (int i = 0; i < synth.length; i++) {
                long t0 = System.nanoTime();
                Utterance spoken = ref.speak(script, null);
                synth[i] = seconds(t0);
                t0 = System.nanoTime();
                long c0 = CPU.getCurrentThreadCpuTime();
                confidence = ForcedAligner.align(spoken, rec).confidence();
                align[i] = seconds(t0);
                alignCpu[i] = (CPU.getCurrentThreadCpuTime() - c0) / 1e9;
            }
            double s = median(synth);
            double a = median(align);
            System.out.printf(
                    Locale.ROOT,
                    "recording: %.1f s at %d Hz (kevin), reference kevin16, confidence %.2f%n",
                    rec.durationSeconds(),
                    rec.sampleRate(),
                    confidence);
            System.out.printf(
                    Locale.ROOT,
                    "reference synthesis: %.3f s per minute of audio (cold %.3f s)%n",
                    s / minutes,
                    synth[0] / minutes);
            System.out.printf(
                    Locale.ROOT,
                    "alignment: %.3f s per minute of audio (cold %.3f s; CPU %.3f s), %.1fx the"
                            + " synthesis%n",
                    a / minutes,
                    align[0] / minutes,
                    median(alignCpu) / minutes,
                    a / s);
            System.out.printf(
                    Locale.ROOT,
                    "synthesise and align: %.3f s per minute of audio%n",
                    (s + a) / minutes);
            if (PhoneRecognizer.available()) {
                double[] rec2 = new double[4];
                double[] recCpu = new double[4];
                for (int i = 0; i < rec2.length; i++) {
                    long t0 = System.nanoTime();
                    long c0 = CPU.getCurrentThreadCpuTime();
                    PhoneRecognizer.recognise(rec, m -> {});
                    rec2[i] = seconds(t0);
                    recCpu[i] = (CPU.getCurrentThreadCpuTime() - c0) / 1e9;
                }
                double r = median(rec2);
                System.out.printf(
                        Locale.ROOT,
                        "PocketSphinx phone recognition: %.3f s per minute of audio (CPU %.3f s),"
                                + " %.1fx the synthesis%n",
                        r / minutes,
                        median(recCpu) / minutes,
                        r / s);
            }
        }
    }

    private static double median(double[] all) {
        double[] warm = Arrays.copyOfRange(all, 1, all.length);
        Arrays.sort(warm);
        return warm[warm.length / 2];
    }

    private static double seconds(long t0) {
        return (System.nanoTime() - t0) / 1e9;
    }
}
