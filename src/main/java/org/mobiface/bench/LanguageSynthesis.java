package org.mobiface.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.Synthesizer;
import org.mobiface.core.speech.Utterance;
import org.mobiface.speech.espeak.EspeakSynthesizer;
import org.mobiface.speech.espeak.SampleParagraphs;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * Synthesis speed of espeak-ng against FreeTTS, measured in one run: the same English paragraph
 * through FreeTTS kevin16 (the baseline) and espeak-ng's {@code en}, then every language's sample
 * paragraph ({@link SampleParagraphs}, similar spoken length) through its espeak-ng voice. Each
 * voice: allocation, the first speak (cold) and the median of {@code runs} later speaks (warm), as
 * real-time factors (synthesis time / audio duration; below 1 is faster than real time) and as
 * ratios to FreeTTS's warm factor on the English paragraph.
 *
 * <p>Not thread-safe; one measurement at a time.
 */
public final class LanguageSynthesis {
    /** One voice's figures. */
    public static final class Row {
        public final String language;
        public final String engine;
        public final String voice;

        /** Letters of the paragraph (words are not countable by spaces in cmn or ja). */
        public final int letters;

        public final double audioSeconds;
        public final double allocateSeconds;
        public final double coldSeconds;
        public final double warmSeconds;

        Row(
                String language,
                String engine,
                String voice,
                int letters,
                double audioSeconds,
                double allocateSeconds,
                double coldSeconds,
                double warmSeconds) {
            this.language = language;
            this.engine = engine;
            this.voice = voice;
            this.letters = letters;
            this.audioSeconds = audioSeconds;
            this.allocateSeconds = allocateSeconds;
            this.coldSeconds = coldSeconds;
            this.warmSeconds = warmSeconds;
        }

        public double coldRtf() {
            return coldSeconds / audioSeconds;
        }

        public double warmRtf() {
            return warmSeconds / audioSeconds;
        }
    }

    private LanguageSynthesis() {}

    /** FreeTTS on English first (the baseline), then espeak-ng on English, then the others. */
    public static List<Row> measure(int runs) {
        Map<String, String> paragraphs = SampleParagraphs.byLanguage();
        List<Row> rows = new ArrayList<>();
        String english = paragraphs.get("en");
        rows.add(
                measure(
                        "en",
                        FreeTTSSynthesizer.ENGINE,
                        new FreeTTSSynthesizer(FreeTTSSynthesizer.DEFAULT_VOICE),
                        english,
                        runs));
        for (Map.Entry<String, String> e : paragraphs.entrySet()) {
            String lang = e.getKey();
            Synthesizer s = new EspeakSynthesizer(EspeakSynthesizer.voiceForLanguage(lang), lang);
            rows.add(measure(lang, EspeakSynthesizer.ENGINE, s, e.getValue(), runs));
        }
        return rows;
    }

    private static Row measure(
            String language, String engine, Synthesizer synth, String text, int runs) {
        Script script = Script.ofText(language, text);
        long t0 = System.nanoTime();
        synth.allocate();
        double allocate = seconds(t0);
        try {
            t0 = System.nanoTime();
            Utterance u = synth.speak(script, null);
            double cold = seconds(t0);
            double[] warm = new double[runs];
            for (int i = 0; i < runs; i++) {
                t0 = System.nanoTime();
                synth.speak(script, null);
                warm[i] = seconds(t0);
            }
            Arrays.sort(warm);
            double median =
                    runs % 2 == 1 ? warm[runs / 2] : (warm[runs / 2 - 1] + warm[runs / 2]) / 2;
            int letters = (int) text.codePoints().filter(Character::isLetter).count();
            return new Row(
                    language,
                    engine,
                    synth.voiceName(),
                    letters,
                    u.durationSeconds(),
                    allocate,
                    cold,
                    median);
        } finally {
            synth.deallocate();
        }
    }

    private static double seconds(long t0) {
        return (System.nanoTime() - t0) / 1e9;
    }
}
