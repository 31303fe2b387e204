package org.mobiface.core.speech;

import org.mobiface.core.InvalidInputException;
import org.mobiface.core.script.Script;
import org.mobiface.core.script.ScriptText;

/**
 * Checks on a script's text that hold whatever engine speaks it, and the hint every refusal gives:
 * which {@code --lang} speaks a character.
 *
 * <p>A word longer than {@link #MAX_WORD_LETTERS} letters is refused rather than spoken with a
 * warning: no language's dictionary has such a word (German's longest compounds in use stay under
 * 80 letters), so it is a paste accident or a test of the machine, and an engine would read it as
 * minutes of letter-to-sound guesses (FreeTTS made 213 s of {@code ax} from 3,000 letters). Scripts
 * written without spaces (Han, kana, Thai and the like) are not words in this sense and are not
 * counted.
 *
 * <p>Stateless and thread-safe.
 */
public final class SpeakableText {
    /** The longest run of letters accepted as one word. */
    public static final int MAX_WORD_LETTERS = 100;

    private SpeakableText() {}

    /**
     * @throws InvalidInputException at the first letter of the first word that is too long
     */
    public static void checkWordLengths(Script script, ScriptText text) {
        String s = text.text();
        int runStart = -1;
        int letters = 0;
        for (int i = 0; i < s.length(); ) {
            int cp = s.codePointAt(i);
            if (Character.isLetter(cp) && !writtenWithoutSpaces(cp)) {
                if (runStart < 0) {
                    runStart = i;
                    letters = 0;
                }
                letters++;
                if (letters > MAX_WORD_LETTERS) {
                    int[] at = script.position(text, runStart);
                    throw InvalidInputException.at(
                            script.sourceName(),
                            at[0],
                            at[1],
                            "a word of more than "
                                    + MAX_WORD_LETTERS
                                    + " letters is not speech; break it up with spaces");
                }
            } else if (!Character.isLetter(cp)
                    && Character.getType(cp) != Character.NON_SPACING_MARK) {
                runStart = -1;
            }
            i += Character.charCount(cp);
        }
    }

    /**
     * @return {@code u}, if it holds at least one phone that is not a pause
     * @throws InvalidInputException naming the script when it yields no speech at all
     */
    public static Utterance requireSpeech(Script script, Utterance u) {
        for (TimedLabel p : u.phones()) {
            if (!p.label().equals(UtteranceBuilder.PAUSE)) {
                return u;
            }
        }
        throw InvalidInputException.of(
                script.sourceName(),
                "nothing to say: the script yields no speech (only punctuation, symbols or"
                        + " breaks)");
    }

    /** Letters of scripts that do not separate words with spaces. */
    static boolean writtenWithoutSpaces(int cp) {
        Character.UnicodeScript sc = Character.UnicodeScript.of(cp);
        return sc == Character.UnicodeScript.HAN
                || sc == Character.UnicodeScript.HIRAGANA
                || sc == Character.UnicodeScript.KATAKANA
                || sc == Character.UnicodeScript.THAI
                || sc == Character.UnicodeScript.LAO
                || sc == Character.UnicodeScript.KHMER
                || sc == Character.UnicodeScript.MYANMAR
                || sc == Character.UnicodeScript.TIBETAN;
    }

    /**
     * The language tag most likely meant by text holding this character, for a refusal's hint: from
     * the character's script (Cyrillic: ru, Han: cmn, kana: ja, ...) or, for Latin letters beyond
     * ASCII, from the languages that use them (ß, ä, ö, ü: de; ç, é, è, ê, œ: fr; ñ: es; ã, õ:
     * pt-br). Null when there is no good guess.
     */
    public static String likelyLanguage(int cp) {
        switch (Character.UnicodeScript.of(cp)) {
            case CYRILLIC:
                return "ru";
            case HAN:
                return "cmn";
            case HIRAGANA:
            case KATAKANA:
                return "ja";
            case HANGUL:
                return "ko";
            case ARABIC:
                return "ar";
            case DEVANAGARI:
                return "hi";
            case GREEK:
                return "el";
            case HEBREW:
                return "he";
            case THAI:
                return "th";
            case LATIN:
                return latinLanguage(Character.toLowerCase(cp));
            default:
                return null;
        }
    }

    private static String latinLanguage(int cp) {
        if ("ßäöü".indexOf(cp) >= 0) {
            return "de";
        }
        if ("çéèêëàâîïôùûœæÿ".indexOf(cp) >= 0) {
            return "fr";
        }
        if ("ñáíóú".indexOf(cp) >= 0) {
            return "es";
        }
        if ("ãõ".indexOf(cp) >= 0) {
            return "pt-br";
        }
        return null;
    }

    /** {@code 'ü' (U+00FC)}: a character as a message names it. */
    public static String describe(int cp) {
        return "'"
                + new String(Character.toChars(cp))
                + "' (U+"
                + String.format(java.util.Locale.ROOT, "%04X", cp)
                + ")";
    }
}
