package org.mobiface.core.speech;

import java.text.Normalizer;

/**
 * How an engine writes its phones, so that viseme tables and phone classes read each phone in the
 * right alphabet: the same string can mean different sounds ({@code y} is the /j/ of "yes" in CMU
 * and the rounded vowel of German "über" in IPA).
 */
public enum PhoneAlphabet {
    /** CMU/ARPAbet, lower-case, as FreeTTS emits it ({@code aa}, {@code hh}, {@code pau}). */
    CMU,
    /**
     * IPA without stress marks, as espeak-ng emits it ({@code ʃ}, {@code yː}); {@code pau} for
     * silence.
     */
    IPA;

    /**
     * An IPA phone without its diacritics and modifiers (length ː, nasal ̃, palatal ʲ, aspiration
     * ʰ, espeak-ng's {@code -} and {@code .} marks ...): {@code ɛ̃ː} is {@code ɛ}. Lets a table
     * without a row for a rare variant still place it by its base sound; the phone itself when
     * nothing would remain.
     */
    public static String ipaBase(String phone) {
        String decomposed = Normalizer.normalize(phone, Normalizer.Form.NFD);
        StringBuilder sb = new StringBuilder(decomposed.length());
        for (int i = 0; i < decomposed.length(); ) {
            int cp = decomposed.codePointAt(i);
            int type = Character.getType(cp);
            boolean mark =
                    type == Character.NON_SPACING_MARK
                            || type == Character.COMBINING_SPACING_MARK
                            || type == Character.ENCLOSING_MARK
                            || type == Character.MODIFIER_LETTER
                            || type == Character.MODIFIER_SYMBOL
                            || cp == '-'
                            || cp == '.'
                            || cp == '"'
                            || cp == '\''
                            || (cp >= '0' && cp <= '9');
            if (!mark) {
                sb.appendCodePoint(cp);
            }
            i += Character.charCount(cp);
        }
        return sb.length() == 0 ? phone : sb.toString();
    }
}
