package org.mobiface.cli;

import java.util.HashMap;
import java.util.Locale;
import java.util.Map;
import java.util.regex.Pattern;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.speech.MultiVoiceSynthesizer;
import org.mobiface.core.speech.Synthesizer;
import org.mobiface.speech.espeak.EspeakSynthesizer;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * Which voice speaks which language, from {@code --lang} and {@code --voice} (README: Languages):
 *
 * <ul>
 *   <li>English ({@code en}, {@code en-us}) is FreeTTS's {@code kevin16} (or {@code --voice
 *       kevin}), as the design asks;
 *   <li>any other language is the espeak-ng voice of that name ({@code cmn} and {@code zh} are
 *       espeak-ng's {@code cmn-latn-pinyin}: 1.51's plain {@code cmn} voice reads its own pinyin
 *       tone digits as English numbers);
 *   <li>{@code --voice espeak:NAME} speaks the text of the default language (text without {@code
 *       xml:lang}, or in the {@code --lang} language), English included.
 * </ul>
 *
 * Text without {@code xml:lang} is in the {@code --lang} language, English when none is given. One
 * synthesizer per voice, made on first use. Not thread-safe (one command, one thread).
 */
final class VoiceChoice implements MultiVoiceSynthesizer.VoiceResolver {
    static final String ESPEAK_PREFIX = "espeak:";

    private static final Pattern LANGUAGE_TAG = Pattern.compile("[a-z]{1,8}(-[a-z0-9]{1,8})*");

    private final String defaultLanguage;
    private final String freettsVoice;
    private final String espeakVoice;
    private final Map<String, Synthesizer> made = new HashMap<>();

    /**
     * @param lang {@code --lang}, or null
     * @param voice {@code --voice}, or null
     * @throws InvalidInputException for a malformed option or a contradiction between the two
     */
    VoiceChoice(String lang, String voice) {
        String l = lang == null ? null : lang.toLowerCase(Locale.ROOT).replace('_', '-');
        if (l != null && !LANGUAGE_TAG.matcher(l).matches()) {
            throw InvalidInputException.inField(
                    "command line",
                    "--lang",
                    "expected a language code such as en, de, fr, pt-br or cmn, got '"
                            + lang
                            + "'");
        }
        defaultLanguage = l;
        if (voice == null) {
            freettsVoice = FreeTTSSynthesizer.DEFAULT_VOICE;
            espeakVoice = null;
        } else if (voice.startsWith(ESPEAK_PREFIX) && voice.length() > ESPEAK_PREFIX.length()) {
            freettsVoice = FreeTTSSynthesizer.DEFAULT_VOICE;
            espeakVoice = voice.substring(ESPEAK_PREFIX.length());
        } else if (voice.equals("kevin16") || voice.equals("kevin")) {
            if (l != null && !isEnglish(l)) {
                throw InvalidInputException.inField(
                        "command line",
                        "--voice",
                        "the FreeTTS voice "
                                + voice
                                + " speaks English only; for --lang "
                                + l
                                + " leave --voice out or give --voice espeak:NAME");
            }
            freettsVoice = voice;
            espeakVoice = null;
        } else {
            throw InvalidInputException.inField(
                    "command line",
                    "--voice",
                    "expected kevin16, kevin (FreeTTS, English) or espeak:NAME (espeak-ng), got '"
                            + voice
                            + "'");
        }
    }

    static boolean isEnglish(String language) {
        return language.equals("en") || language.equals("en-us");
    }

    /** The language text without xml:lang is in: --lang, else English. */
    String defaultLanguage() {
        return defaultLanguage == null ? "en" : defaultLanguage;
    }

    @Override
    public Synthesizer voiceFor(String language) {
        String l = language == null ? defaultLanguage() : language;
        if (espeakVoice != null && l.equals(defaultLanguage())) {
            // Without --lang the voice says what the untagged text is in (espeak:de is German).
            String spoken = defaultLanguage == null ? espeakVoice : l;
            return made("espeak:" + espeakVoice, () -> new EspeakSynthesizer(espeakVoice, spoken));
        }
        if (isEnglish(l)) {
            return made(freettsVoice, () -> new FreeTTSSynthesizer(freettsVoice));
        }
        String name = EspeakSynthesizer.voiceForLanguage(l);
        return made("espeak:" + name + "/" + l, () -> new EspeakSynthesizer(name, l));
    }

    private Synthesizer made(String key, java.util.function.Supplier<Synthesizer> make) {
        return made.computeIfAbsent(key, k -> make.get());
    }
}
