package org.mobiface.speech.espeak;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.PhoneAlphabet;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSet;
import org.mobiface.core.viseme.VisemeSets;

/**
 * Every phone the espeak-ng voices of the supported languages really emit, collected by speaking
 * each language's sample paragraph, has an IPA row of its own in every builtin viseme set.
 */
class EspeakPhoneCoverageTest {
    /** The languages the README names for --lang (en through espeak-ng too). */
    static final List<String> LANGUAGES =
            List.of("en", "de", "fr", "es", "pt-br", "cmn", "ja", "ru", "hi", "ar");

    private static final Map<String, Set<String>> EMITTED = new LinkedHashMap<>();

    @BeforeAll
    static void speakEveryParagraph() {
        for (String lang : LANGUAGES) {
            String text = SampleParagraphs.byLanguage().get(lang);
            assertTrue(text != null, "a sample paragraph for " + lang);
            EspeakSynthesizer synth =
                    new EspeakSynthesizer(EspeakSynthesizer.voiceForLanguage(lang), lang);
            synth.allocate();
            Utterance u = synth.speak(Script.ofText(lang, text), null);
            assertTrue(u.durationSeconds() > 10, lang + " speaks: " + u.durationSeconds());
            Set<String> phones = new LinkedHashSet<>();
            for (TimedLabel p : u.phones()) {
                phones.add(p.label());
            }
            EMITTED.put(lang, phones);
        }
    }

    @Test
    void everyEmittedPhoneHasARowInEverySet() {
        List<String> missing = new ArrayList<>();
        for (String name : VisemeSets.builtinNames()) {
            VisemeSet set = VisemeSets.builtin(name);
            assertTrue(set.ipaVersion() >= 1, name + " has versioned IPA rows");
            for (Map.Entry<String, Set<String>> e : EMITTED.entrySet()) {
                for (String phone : set.uncovered(e.getValue(), PhoneAlphabet.IPA)) {
                    missing.add(name + "/" + e.getKey() + ": " + phone);
                }
            }
        }
        assertEquals(List.of(), missing);
    }

    @Test
    void theVoicesEmitAWideInventory() {
        Set<String> all = new LinkedHashSet<>();
        EMITTED.values().forEach(all::addAll);
        // Measured with espeak-ng 1.51: about 150 distinct phones over the ten paragraphs.
        assertTrue(all.size() > 100, "distinct phones: " + all.size() + " " + all);
        for (String lang : LANGUAGES) {
            assertTrue(EMITTED.get(lang).contains("pau"), lang + " pauses");
        }
        assertTrue(EMITTED.get("de").contains("yː"), "German ü: " + EMITTED.get("de"));
        assertTrue(EMITTED.get("cmn").contains("tɕ"), "Mandarin j/q/x: " + EMITTED.get("cmn"));
    }

    @Test
    void bilabialsCloseAndLabiodentalsTouchInEverySet() {
        for (String name : VisemeSets.builtinNames()) {
            VisemeSet set = VisemeSets.builtin(name);
            String closed = set.visemeOf("p");
            for (String p : List.of("p", "b", "m", "pʰ", "bʰ", "mʲ", "β", "ɸ")) {
                assertEquals(closed, set.visemeOf(p, PhoneAlphabet.IPA), name + " " + p);
            }
            String lipOnTeeth = set.visemeOf("f");
            for (String p : List.of("f", "v", "ʋ", "ɱ")) {
                assertEquals(lipOnTeeth, set.visemeOf(p, PhoneAlphabet.IPA), name + " " + p);
            }
            // IPA y is the rounded vowel of German ü, not the CMU glide y.
            assertEquals(set.visemeOf("uw"), set.visemeOf("y", PhoneAlphabet.IPA), name);
        }
    }
}
