package org.mobiface.core.script;

import java.util.Locale;
import java.util.Objects;

/**
 * Words spoken with one emotion at one intensity, in one language. Immutable.
 *
 * <p>The language is the {@code xml:lang} in force (lower-case, e.g. {@code de} or {@code pt-br}),
 * or null when the script does not say, so the command line's {@code --lang} decides.
 */
public final class ScriptText implements ScriptItem {
    private final String text;
    private final Emotion emotion;
    private final double intensity;
    private final String language;
    private final int line;
    private final int column;

    /** Offset of the first character in the decoded source, or -1 when not parsed from one. */
    private final int sourceOffset;

    /**
     * @param text the words, whitespace already collapsed to single spaces, not empty
     * @param emotion the innermost enclosing emotion (NEUTRAL when none)
     * @param intensity in [0,1]
     */
    public ScriptText(String text, Emotion emotion, double intensity, int line, int column) {
        this(text, emotion, intensity, null, line, column, -1);
    }

    /**
     * @param language a language tag such as {@code de} (stored lower-case), or null when unknown
     */
    public ScriptText(
            String text, Emotion emotion, double intensity, String language, int line, int column) {
        this(text, emotion, intensity, language, line, column, -1);
    }

    ScriptText(
            String text,
            Emotion emotion,
            double intensity,
            String language,
            int line,
            int column,
            int sourceOffset) {
        this.text = Objects.requireNonNull(text, "text");
        this.emotion = Objects.requireNonNull(emotion, "emotion");
        if (!(intensity >= 0 && intensity <= 1)) {
            throw new IllegalArgumentException("intensity outside [0,1]: " + intensity);
        }
        this.intensity = intensity;
        this.language = language == null ? null : language.toLowerCase(Locale.ROOT);
        this.line = line;
        this.column = column;
        this.sourceOffset = sourceOffset;
    }

    public String text() {
        return text;
    }

    public Emotion emotion() {
        return emotion;
    }

    public double intensity() {
        return intensity;
    }

    /**
     * The language tag in force, lower-case (e.g. {@code de}), or null when the script is silent.
     */
    public String language() {
        return language;
    }

    int sourceOffset() {
        return sourceOffset;
    }

    @Override
    public int line() {
        return line;
    }

    @Override
    public int column() {
        return column;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof ScriptText t
                && t.text.equals(text)
                && t.emotion == emotion
                && Double.compare(t.intensity, intensity) == 0
                && Objects.equals(t.language, language);
    }

    @Override
    public int hashCode() {
        return Objects.hash(text, emotion, intensity, language);
    }

    @Override
    public String toString() {
        return emotion.targetName()
                + "("
                + intensity
                + ")"
                + (language == null ? "" : "[" + language + "]")
                + ": "
                + text;
    }
}
