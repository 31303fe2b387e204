package org.mobiface.speech.freetts;

import java.util.Arrays;
import java.util.Locale;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.Utterance;

/**
 * Measures FreeTTS synthesis through {@link FreeTTSSynthesizer} on a paragraph of about 200 words:
 * allocate time, the first speak after allocate (cold JIT) and the median of five later speaks
 * (warm), each with its real-time factor (synthesis time / audio duration; below 1 is faster than
 * real time). A plain main rather than JMH because the cold figure is a single event JMH would warm
 * away; the warm figure is a median, not a JMH score, and is only good for ratios on one machine.
 *
 * <p>Run: {@code java -cp target/mobiface.jar:target/lib/* \
 * org.mobiface.speech.freetts.SynthesisBenchmark [kevin16|kevin]}. Prints to stdout.
 */
public final class SynthesisBenchmark {
    /** The measured paragraph: 199 words, 14 sentences of ordinary prose. */
    public static final String PARAGRAPH =
            "The small harbour town wakes up slowly in the winter. Fishing boats leave before"
                    + " the sun rises, and their engines echo across the quiet water. By eight"
                    + " o'clock the bakery on the corner has sold most of its bread, and the"
                    + " first buses arrive from the villages in the hills. Children walk to school"
                    + " in small groups, talking about the football match they watched the night"
                    + " before. Their teachers wait at the gate with cups of hot coffee. Later in"
                    + " the morning the market opens in the main square. Farmers bring apples,"
                    + " cheese and fresh eggs, and the fishermen sell what they caught at dawn."
                    + " Visitors are rare at this time of year, so everybody seems to know"
                    + " everybody else. At noon the church bell rings and the square becomes"
                    + " quiet again. Old men play cards in the cafe while the rain taps on the"
                    + " windows. In the afternoon the wind turns and the clouds move out to sea."
                    + " The light over the harbour changes from grey to gold. When the boats"
                    + " return in the evening, people gather on the pier to watch them come in."
                    + " Somebody laughs, a dog barks, and another ordinary day comes to an end.";

    private SynthesisBenchmark() {}

    public static void main(String[] args) {
        String voiceName = args.length > 0 ? args[0] : FreeTTSSynthesizer.DEFAULT_VOICE;
        int words = PARAGRAPH.split("\\s+").length;
        Script script = Script.ofText("<benchmark>", PARAGRAPH);
        try (FreeTTSSynthesizer synthesizer = new FreeTTSSynthesizer(voiceName)) {
            long t0 = System.nanoTime();
            synthesizer.allocate();
            double allocate = seconds(t0);

            t0 = System.nanoTime();
            Utterance first = synthesizer.speak(script, null);
            double cold = seconds(t0);
            double audio = first.durationSeconds();

            double[] warm = new double[5];
            for (int i = 0; i < warm.length; i++) {
                t0 = System.nanoTime();
                synthesizer.speak(script, null);
                warm[i] = seconds(t0);
            }
            Arrays.sort(warm);
            double median = warm[warm.length / 2];

            System.out.printf(
                    Locale.ROOT,
                    "voice %s, %d words, %d phones, %d utterances, %.2f s of audio%n",
                    voiceName,
                    words,
                    first.phones().size(),
                    first.chunks().size(),
                    audio);
            System.out.printf(Locale.ROOT, "allocate        %8.3f s%n", allocate);
            System.out.printf(
                    Locale.ROOT, "cold speak      %8.3f s  RTF %.4f%n", cold, cold / audio);
            System.out.printf(
                    Locale.ROOT,
                    "warm speak      %8.3f s  RTF %.4f  (median of %d, min %.3f, max %.3f)%n",
                    median,
                    median / audio,
                    warm.length,
                    warm[0],
                    warm[warm.length - 1]);
        }
    }

    private static double seconds(long since) {
        return (System.nanoTime() - since) / 1e9;
    }
}
