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

    /**
     * FreeTTS on English first (the baseline), then espeak-ng on English, then the others. The warm
     * speaks are interleaved, one round over every voice per run, so that a machine whose load
     * changes during the measurement affects every voice alike and the ratios stay fair.
     */
    public static List<Row> measure(int runs) {
        Map<String, String> paragraphs = SampleParagraphs.byLanguage();
        List<String> languages = new ArrayList<>();
        List<String> engines = new ArrayList<>();
        List<Synthesizer> voices = new ArrayList<>();
        List<String> texts = new ArrayList<>();
        languages.add("en");
        engines.add(FreeTTSSynthesizer.ENGINE);
        voices.add(new FreeTTSSynthesizer(FreeTTSSynthesizer.DEFAULT_VOICE));
        texts.add(paragraphs.get("en"));
        for (Map.Entry<String, String> e : paragraphs.entrySet()) {
            String lang = e.getKey();
            languages.add(lang);
            engines.add(EspeakSynthesizer.ENGINE);
            voices.add(new EspeakSynthesizer(EspeakSynthesizer.voiceForLanguage(lang), lang));
            texts.add(e.getValue());
        }
        int n = voices.size();
        double[] allocate = new double[n];
        double[] cold = new double[n];
        double[] audio = new double[n];
        double[][] warm = new double[n][runs];
        Script[] scripts = new Script[n];
        try {
            for (int v = 0; v < n; v++) {
                scripts[v] = Script.ofText(languages.get(v), texts.get(v));
                long t0 = System.nanoTime();
                voices.get(v).allocate();
                allocate[v] = seconds(t0);
                t0 = System.nanoTime();
                Utterance u = voices.get(v).speak(scripts[v], null);
                cold[v] = seconds(t0);
                audio[v] = u.durationSeconds();
            }
            for (int r = 0; r < runs; r++) {
                for (int v = 0; v < n; v++) {
                    long t0 = System.nanoTime();
                    voices.get(v).speak(scripts[v], null);
                    warm[v][r] = seconds(t0);
                }
            }
        } finally {
            for (Synthesizer s : voices) {
                s.deallocate();
            }
        }
        List<Row> rows = new ArrayList<>();
        for (int v = 0; v < n; v++) {
            int letters = (int) texts.get(v).codePoints().filter(Character::isLetter).count();
            rows.add(
                    new Row(
                            languages.get(v),
                            engines.get(v),
                            voices.get(v).voiceName(),
                            letters,
                            audio[v],
                            allocate[v],
                            cold[v],
                            median(warm[v])));
        }
        return rows;
    }

    private static double median(double[] xs) {
        double[] s = xs.clone();
        Arrays.sort(s);
        int n = s.length;
        return n % 2 == 1 ? s[n / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
    }

    private static double seconds(long t0) {
        return (System.nanoTime() - t0) / 1e9;
    }
}
