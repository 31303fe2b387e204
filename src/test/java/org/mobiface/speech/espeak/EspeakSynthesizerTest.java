package org.mobiface.speech.espeak;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.mobiface.core.speech.UtteranceMeasures.labels;
import static org.mobiface.core.speech.UtteranceMeasures.rms;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.script.Emotion;
import org.mobiface.core.script.Script;
import org.mobiface.core.script.ScriptBreak;
import org.mobiface.core.script.ScriptItem;
import org.mobiface.core.script.ScriptMark;
import org.mobiface.core.script.ScriptParser;
import org.mobiface.core.script.ScriptText;
import org.mobiface.core.speech.EmotionSpan;
import org.mobiface.core.speech.PhoneAlphabet;
import org.mobiface.core.speech.SpeakableEvent;
import org.mobiface.core.speech.SynthesizerContract;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;

/** The real libespeak-ng (Debian's libespeak-ng1, which CI installs), end to end. */
class EspeakSynthesizerTest {
    private static Utterance speak(EspeakSynthesizer synth, ScriptItem... items) {
        List<SpeakableEvent> events = new ArrayList<>();
        Utterance u = synth.speak(new Script("<test>", Arrays.asList(items)), events::add);
        SynthesizerContract.assertWellFormed(u, events);
        return u;
    }

    private static EspeakSynthesizer allocated(String voice, String language) {
        EspeakSynthesizer s = new EspeakSynthesizer(voice, language);
        s.allocate();
        return s;
    }

    private static ScriptText text(String t) {
        return new ScriptText(t, Emotion.NEUTRAL, 1.0, 1, 1);
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(
            delimiter = '|',
            value = {
                "de|de|Papa bleibt immer hier, aber Mama kommt morgen.|Papa bleibt immer hier aber"
                        + " Mama kommt morgen",
                "fr|fr|Bonjour Pierre, le beau bateau part demain.|Bonjour Pierre le beau bateau"
                        + " part demain",
                "es|es|Hola Pablo, mi madre come pan bueno.|Hola Pablo mi madre come pan bueno",
                "cmn-latn-pinyin|cmn|你好，妈妈。爸爸买面包。|你 好 妈 妈 爸 爸 买 面 包"
            })
    void sentencesInFourLanguages(String voice, String language, String sentence, String words) {
        EspeakSynthesizer synth = allocated(voice, language);
        Utterance u = speak(synth, text(sentence));
        assertEquals(22050, u.sampleRate());
        assertTrue(u.durationSeconds() > 0.5, "duration " + u.durationSeconds());
        assertEquals(Arrays.asList(words.split(" ")), labels(u.words()), "words in order");
        // One chunk per text item, whose last phone ends at its audio length.
        assertEquals(1, u.chunks().size());
        TimedLabel lastPhone = u.phones().get(u.phones().size() - 1);
        assertEquals(u.length(), lastPhone.end());
        // Pauses are quiet and speech is loud in the audio.
        double pauseEnergy = 0;
        long pauseSamples = 0;
        double speechEnergy = 0;
        long speechSamples = 0;
        for (TimedLabel p : u.phones()) {
            double r = rms(u, p.start(), p.end());
            if (p.label().equals("pau")) {
                pauseEnergy += r * r * p.length();
                pauseSamples += p.length();
            } else {
                speechEnergy += r * r * p.length();
                speechSamples += p.length();
            }
        }
        assertTrue(pauseSamples > 0 && speechSamples > 0);
        double pauseRms = Math.sqrt(pauseEnergy / pauseSamples);
        double speechRms = Math.sqrt(speechEnergy / speechSamples);
        assertTrue(
                speechRms > 10 * pauseRms, "speech rms " + speechRms + " vs pause rms " + pauseRms);
        assertTrue(speechRms > 500, "speech is loud: " + speechRms);
        // The voice is recorded, with the IPA alphabet.
        assertEquals(1, u.voices().size());
        assertEquals(PhoneAlphabet.IPA, u.voices().get(0).alphabet());
        assertEquals(language, u.voices().get(0).language());
        assertEquals(PhoneAlphabet.IPA, u.alphabetAt(0));
    }

    @Test
    void breaksAreExactZeroRunsAndMarksSitBetween() {
        EspeakSynthesizer synth = allocated("de", "de");
        Utterance u =
                speak(
                        synth,
                        new ScriptText("Guten Tag.", Emotion.JOY, 0.5, 1, 1),
                        new ScriptBreak(0.25, 1, 2),
                        new ScriptMark("mitte", 1, 3),
                        new ScriptText("Bis bald.", Emotion.SADNESS, 1.0, 1, 4));
        assertEquals(3, u.chunks().size());
        TimedLabel pause = u.chunks().get(1);
        assertEquals("break", pause.label());
        assertEquals(Math.round(0.25 * 22050), pause.length());
        for (long i = pause.start(); i < pause.end(); i++) {
            assertEquals(0, u.sample((int) i));
        }
        assertEquals(List.of(new TimedLabel("mitte", pause.end(), pause.end())), u.marks());
        List<EmotionSpan> e = u.expressions();
        assertEquals(Emotion.JOY, e.get(0).emotion());
        assertTrue(e.get(0).end() <= pause.start());
        assertEquals(Emotion.SADNESS, e.get(1).emotion());
        assertTrue(e.get(1).start() >= pause.end());
        assertEquals(
                u.chunks().get(0).end(),
                u.phones().stream()
                        .filter(p -> p.end() <= pause.start())
                        .reduce((a, b) -> b)
                        .get()
                        .end());
    }

    /**
     * espeak-ng's pitch flutter runs on between calls, so within one process a repeated text can
     * end a pitch period earlier or later (a few samples); the phones and words are the same. A
     * command run twice is byte-identical (LanguagesCommandTest).
     */
    @Test
    void theSameTextGivesTheSamePhonesAndWords() {
        EspeakSynthesizer synth = allocated("fr", "fr");
        Utterance a = speak(synth, text("Le petit bateau."));
        Utterance b = speak(synth, text("Le petit bateau."));
        assertEquals(labels(a.phones()), labels(b.phones()));
        assertEquals(labels(a.words()), labels(b.words()));
        assertTrue(
                Math.abs(a.length() - b.length()) < a.length() / 200,
                a.length() + " " + b.length());
    }

    @Test
    void anUnknownVoiceIsTheUsersError() {
        EspeakSynthesizer synth = new EspeakSynthesizer("xx-nonexistent");
        InvalidInputException e = assertThrows(InvalidInputException.class, synth::allocate);
        assertTrue(e.getMessage().contains("xx-nonexistent"), e.getMessage());
    }

    @Test
    void kanjiTheJapaneseVoiceOnlyNamesAreRefusedWhereTheyAre() {
        EspeakSynthesizer synth = allocated("ja", "ja");
        Script script = ScriptParser.parse("ja.txt", "こんにちは。\n  東京へ行きます。");
        InvalidInputException e =
                assertThrows(InvalidInputException.class, () -> synth.speak(script, null));
        assertEquals(2, e.line(), e.getMessage());
        assertEquals(3, e.column(), e.getMessage());
        assertTrue(e.getMessage().contains("U+6771"), e.getMessage());
        // Kana alone is spoken.
        Utterance u = speak(synth, text("こんにちは。"));
        assertTrue(u.durationSeconds() > 0.3);
    }

    @Test
    void anAbsurdlyLongWordIsRefused() {
        EspeakSynthesizer synth = allocated("de", "de");
        Script script = ScriptParser.parse("long.txt", "Hallo " + "a".repeat(3000) + ".");
        InvalidInputException e =
                assertThrows(InvalidInputException.class, () -> synth.speak(script, null));
        assertEquals(1, e.line());
        assertEquals(7, e.column());
    }
}
