package org.mobiface.core.speech;

import java.util.Objects;

/**
 * Which engine and voice spoke a stretch of an utterance, and so in which alphabet its phones are
 * written: {@code freetts kevin16 en CMU} or {@code espeak-ng de de IPA}. An utterance's spans tile
 * its audio (breaks belong to the span they were spoken in). Immutable and thread-safe.
 */
public final class VoiceSpan {
    private final String engine;
    private final String voice;
    private final String language;
    private final PhoneAlphabet alphabet;
    private final long start;
    private final long end;

    /**
     * @param language the language tag spoken, e.g. {@code en} or {@code pt-br}
     */
    public VoiceSpan(
            String engine,
            String voice,
            String language,
            PhoneAlphabet alphabet,
            long start,
            long end) {
        this.engine = Objects.requireNonNull(engine, "engine");
        this.voice = Objects.requireNonNull(voice, "voice");
        this.language = Objects.requireNonNull(language, "language");
        this.alphabet = Objects.requireNonNull(alphabet, "alphabet");
        if (start < 0 || end < start) {
            throw new IllegalArgumentException("bad interval: " + start + ".." + end);
        }
        this.start = start;
        this.end = end;
    }

    /** {@code freetts} or {@code espeak-ng}. */
    public String engine() {
        return engine;
    }

    /** The engine's voice name, e.g. {@code kevin16} or {@code de}. */
    public String voice() {
        return voice;
    }

    public String language() {
        return language;
    }

    public PhoneAlphabet alphabet() {
        return alphabet;
    }

    /** First sample (inclusive). */
    public long start() {
        return start;
    }

    /** End sample (exclusive). */
    public long end() {
        return end;
    }

    /** The same span moved and stretched: its bounds replaced. */
    public VoiceSpan between(long newStart, long newEnd) {
        return new VoiceSpan(engine, voice, language, alphabet, newStart, newEnd);
    }

    /** Same engine, voice, language and alphabet (the bounds aside). */
    public boolean sameVoice(VoiceSpan o) {
        return o.engine.equals(engine)
                && o.voice.equals(voice)
                && o.language.equals(language)
                && o.alphabet == alphabet;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof VoiceSpan v && sameVoice(v) && v.start == start && v.end == end;
    }

    @Override
    public int hashCode() {
        return Objects.hash(engine, voice, language, alphabet, start, end);
    }

    @Override
    public String toString() {
        return engine + ":" + voice + "(" + language + "," + alphabet + ")[" + start + "," + end
                + ")";
    }
}
