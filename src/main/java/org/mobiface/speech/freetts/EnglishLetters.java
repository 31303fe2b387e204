package org.mobiface.speech.freetts;

import org.mobiface.core.InvalidInputException;
import org.mobiface.core.script.Script;
import org.mobiface.core.script.ScriptText;
import org.mobiface.core.speech.SpeakableText;

/**
 * What FreeTTS's US English voices can pronounce: ASCII letters and digits. FreeTTS drops every
 * other letter without a word (measured: "Grüß Gott, ça va?" became {@code g r gott _a va}, and
 * "你好" no speech at all), so a script holding one is refused before synthesis, naming the first
 * such letter, digit or combining mark, where it is, and the {@code --lang} that would speak it.
 * Punctuation, symbols and spaces outside ASCII (’ “ ” – … €) pass: FreeTTS reads them as pauses or
 * skips them, which is what a reader expects.
 *
 * <p>Stateless and thread-safe.
 */
final class EnglishLetters {
    private EnglishLetters() {}

    /**
     * @throws InvalidInputException at the first character the voice cannot pronounce
     */
    static void check(Script script, ScriptText text, String voiceName) {
        String s = text.text();
        for (int i = 0; i < s.length(); ) {
            int cp = s.codePointAt(i);
            if (cp > 0x7f && (Character.isLetterOrDigit(cp) || isMark(cp))) {
                int[] at = script.position(text, i);
                String hint = SpeakableText.likelyLanguage(cp);
                throw InvalidInputException.at(
                        script.sourceName(),
                        at[0],
                        at[1],
                        "the English voice "
                                + voiceName
                                + " (FreeTTS) cannot pronounce "
                                + SpeakableText.describe(cp)
                                + "; say which language it is: "
                                + (hint == null
                                        ? "--lang CODE (such as de, fr, ru, cmn)"
                                        : "--lang " + hint)
                                + " or xml:lang in the script");
            }
            i += Character.charCount(cp);
        }
    }

    private static boolean isMark(int cp) {
        int t = Character.getType(cp);
        return t == Character.NON_SPACING_MARK
                || t == Character.COMBINING_SPACING_MARK
                || t == Character.ENCLOSING_MARK;
    }
}
