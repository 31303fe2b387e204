package org.mobiface.speech.freetts;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.mobiface.core.speech.UtteranceMeasures.labels;
import static org.mobiface.core.speech.UtteranceMeasures.rms;

import com.sun.speech.freetts.ProcessException;
import com.sun.speech.freetts.UtteranceProcessor;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.atomic.AtomicBoolean;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.script.Emotion;
import org.mobiface.core.script.Script;
import org.mobiface.core.script.ScriptBreak;
import org.mobiface.core.script.ScriptItem;
import org.mobiface.core.script.ScriptMark;
import org.mobiface.core.script.ScriptText;
import org.mobiface.core.speech.EmotionSpan;
import org.mobiface.core.speech.SpeakableEvent;
import org.mobiface.core.speech.SynthesizerContract;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;

/** The real FreeTTS synthesizer, end to end (no mocks): one kevin16 voice shared by the tests. */
class FreeTTSSynthesizerTest {
    private static FreeTTSSynthesizer kevin16;

    @BeforeAll
    static void allocate() {
        kevin16 = new FreeTTSSynthesizer(FreeTTSSynthesizer.DEFAULT_VOICE);
        kevin16.allocate();
    }

    @AfterAll
    static void deallocate() {
        kevin16.deallocate();
    }

    /** Speaks and checks the contract every synthesizer result must meet. */
    private static Utterance speak(FreeTTSSynthesizer synthesizer, ScriptItem... items) {
        List<SpeakableEvent> events = new ArrayList<>();
        Utterance u = synthesizer.speak(new Script("<test>", Arrays.asList(items)), events::add);
        SynthesizerContract.assertWellFormed(u, events);
        return u;
    }

    private static ScriptText text(String text, Emotion emotion) {
        return new ScriptText(text, emotion, 1.0, 1, 1);
    }

    private static List<String> spokenPhones(Utterance u) {
        List<String> out = new ArrayList<>();
        for (TimedLabel p : u.phones()) {
            if (!p.label().equals("pau")) {
                out.add(p.label());
            }
        }
        return out;
    }

    @Test
    void paperSampleHasItsWordsAndTheJoySpanCoversTheSecondSentence() {
        Utterance u =
                speak(
                        kevin16,
                        text("Your message has been sent.", Emotion.NEUTRAL),
                        text("Thank you for using our service.", Emotion.JOY));
        assertEquals(16000, u.sampleRate());
        assertEquals(
                List.of(
                        "your", "message", "has", "been", "sent", "thank", "you", "for", "using",
                        "our", "service"),
                labels(u.words()));

        assertEquals(2, u.expressions().size());
        EmotionSpan neutral = u.expressions().get(0);
        EmotionSpan joy = u.expressions().get(1);
        assertEquals(Emotion.NEUTRAL, neutral.emotion());
        assertEquals(Emotion.JOY, joy.emotion());
        List<String> inJoy = new ArrayList<>();
        List<String> inNeutral = new ArrayList<>();
        for (TimedLabel w : u.words()) {
            if (w.start() >= joy.start() && w.end() <= joy.end()) {
                inJoy.add(w.label());
            }
            if (w.start() >= neutral.start() && w.end() <= neutral.end()) {
                inNeutral.add(w.label());
            }
        }
        assertEquals(List.of("thank", "you", "for", "using", "our", "service"), inJoy);
        assertEquals(List.of("your", "message", "has", "been", "sent"), inNeutral);

        TimedLabel thank = u.words().get(5);
        TimedLabel th = null;
        for (TimedLabel p : u.phones()) {
            if (p.start() == thank.start()) {
                th = p;
            }
        }
        assertEquals("th", th.label());
        assertTrue(Math.abs(joy.start() - th.start()) <= 0.050 * u.sampleRate(), "joy " + joy);
        // The span ends where "service" ends: its last phone, not the trailing pause.
        assertEquals(u.words().get(10).end(), joy.end());
    }

    @Test
    void computerHasThePhonesFreeTTSGivesIt() {
        Utterance u = speak(kevin16, text("computer", Emotion.NEUTRAL));
        assertEquals(List.of("k", "ax", "m", "p", "y", "uw", "t", "er"), spokenPhones(u));
        assertEquals(List.of("computer"), labels(u.words()));
        TimedLabel word = u.words().get(0);
        assertEquals(u.phones().get(1).start(), word.start());
        assertEquals(u.phones().get(8).end(), word.end());
    }

    @Test
    void everyUtteranceEndsItsLastPhoneAtItsLastSampleAndAParagraphDoesNotDrift() {
        Utterance u = speak(kevin16, text(SynthesisBenchmark.PARAGRAPH, Emotion.NEUTRAL));
        assertTrue(u.chunks().size() >= 10, "one chunk per sentence: " + u.chunks().size());
        assertEquals(199, u.words().size());
        long oneMs = u.sampleRate() / 1000;
        int phone = 0;
        for (TimedLabel chunk : u.chunks()) {
            while (u.phones().get(phone).end() < chunk.end()) {
                phone++;
            }
            assertTrue(Math.abs(u.phones().get(phone).end() - chunk.end()) <= oneMs, "" + chunk);
            assertEquals("pau", u.phones().get(phone).label(), "utterances end in a pause");
        }
        TimedLabel last = u.phones().get(u.phones().size() - 1);
        assertEquals(u.length(), last.end(), "the last phone ends at the audio end");
        // About 65 s of speech: no sentence lost, no drift making the audio longer than labels.
        assertTrue(u.durationSeconds() > 50 && u.durationSeconds() < 80, "" + u.durationSeconds());
    }

    @Test
    void pausesBetweenSentencesAreQuietAndVowelsAreLoud() {
        Utterance u = speak(kevin16, text(SynthesisBenchmark.PARAGRAPH, Emotion.NEUTRAL));
        List<String> vowels = List.of("aa", "ae", "ah", "ao", "aw", "ay", "eh", "ey", "ih", "iy");
        double vowelSum = 0;
        int vowelCount = 0;
        double loudestPause = 0;
        int pauses = 0;
        for (TimedLabel p : u.phones()) {
            double r = rms(u, p.start(), p.end());
            if (vowels.contains(p.label()) && p.length() > 0) {
                vowelSum += r;
                vowelCount++;
            } else if (p.label().equals("pau") && p.length() > u.sampleRate() / 20) {
                loudestPause = Math.max(loudestPause, r);
                pauses++;
            }
        }
        double vowelMean = vowelSum / vowelCount;
        assertTrue(pauses >= 20, "pauses " + pauses);
        assertTrue(
                loudestPause < 0.1 * vowelMean,
                "loudest pause rms " + loudestPause + " vs mean vowel rms " + vowelMean);

        // Boundaries, not just labels: the 20 ms on the speech side of each sentence-final
        // pause boundary is much louder than the 20 ms after it.
        long w = u.sampleRate() / 50;
        int checked = 0;
        for (int i = 1; i < u.phones().size(); i++) {
            TimedLabel p = u.phones().get(i);
            TimedLabel before = u.phones().get(i - 1);
            if (p.label().equals("pau")
                    && p.length() > 2 * w
                    && !before.label().equals("pau")
                    && before.length() > w) {
                double speech = rms(u, p.start() - w, p.start());
                double silence = rms(u, p.start() + w, p.start() + 2 * w);
                assertTrue(silence < speech, "at " + p + ": " + silence + " vs " + speech);
                checked++;
            }
        }
        assertTrue(checked >= 10, "boundaries checked " + checked);
    }

    @Test
    void breaksAreExactSilenceAndMarksFallWhereTheyStand() {
        Utterance u =
                speak(
                        kevin16,
                        text("Hello there.", Emotion.NEUTRAL),
                        new ScriptBreak(0.3, 1, 1),
                        new ScriptMark("middle", 1, 1),
                        text("Good bye.", Emotion.SADNESS),
                        new ScriptBreak(0.5, 1, 1),
                        new ScriptMark("end", 1, 1));
        List<TimedLabel> chunks = u.chunks();
        assertEquals(List.of("speech", "break", "speech", "break"), labels(chunks));
        TimedLabel first = chunks.get(1);
        TimedLabel second = chunks.get(3);
        assertEquals(4800, first.length());
        assertEquals(8000, second.length());
        for (TimedLabel b : List.of(first, second)) {
            for (long i = b.start(); i < b.end(); i++) {
                assertEquals(0, u.sample((int) i), "silence at " + i);
            }
            assertTrue(u.phones().contains(new TimedLabel("pau", b.start(), b.end())));
        }
        assertEquals(chunks.get(0).end(), first.start());
        assertEquals(
                List.of(
                        new TimedLabel("middle", first.end(), first.end()),
                        new TimedLabel("end", u.length(), u.length())),
                u.marks());
        assertEquals(u.length(), second.end());
    }

    @Test
    void theEightKilohertzVoiceSpeaksTheSamePhones() {
        try (FreeTTSSynthesizer kevin = new FreeTTSSynthesizer("kevin")) {
            kevin.allocate();
            assertEquals(8000, kevin.sampleRate());
            Utterance u = speak(kevin, text("computer. Thank you.", Emotion.NEUTRAL));
            assertEquals(8000, u.sampleRate());
            assertEquals(
                    List.of(
                            "k", "ax", "m", "p", "y", "uw", "t", "er", "th", "ae", "ng", "k", "y",
                            "uw"),
                    spokenPhones(u));
            assertEquals(2, u.chunks().size());
            assertTrue(rms(u, 0, u.length()) > 100, "there is sound");
        }
    }

    @Test
    void speakingTwiceGivesIdenticalResults() {
        Script script =
                new Script(
                        "<test>",
                        List.of(
                                text("Your message has been sent.", Emotion.NEUTRAL),
                                new ScriptBreak(0.25, 1, 1),
                                text("Thank you for using our service.", Emotion.JOY)));
        Utterance a = kevin16.speak(script, null);
        Utterance b = kevin16.speak(script, null);
        assertArrayEquals(a.samples(), b.samples());
        assertEquals(a.phones(), b.phones());
        assertEquals(a.words(), b.words());
        assertEquals(a.chunks(), b.chunks());
        assertEquals(a.expressions(), b.expressions());
    }

    @Test
    void textSpokenAsNothingGivesNoAudioAndAnEmptySpan() {
        Utterance u =
                speak(
                        kevin16,
                        text("...", Emotion.FEAR),
                        text("!?", Emotion.NEUTRAL),
                        text("Hi.", Emotion.JOY));
        assertEquals(List.of("hi"), labels(u.words()));
        assertEquals(3, u.expressions().size());
        assertEquals(new EmotionSpan(Emotion.FEAR, 1.0, 0, 0), u.expressions().get(0));
        assertEquals(Emotion.JOY, u.expressions().get(2).emotion());
    }

    @Test
    void anUnknownVoiceIsAUserError() {
        InvalidInputException e =
                assertThrows(InvalidInputException.class, () -> new FreeTTSSynthesizer("alan"));
        assertEquals(
                "command line: --voice: expected kevin16 or kevin, got 'alan'", e.getMessage());
    }

    @Test
    void speakingBeforeAllocateFails() {
        FreeTTSSynthesizer s = new FreeTTSSynthesizer("kevin");
        assertFalse(s.isAllocated());
        assertThrows(IllegalStateException.class, () -> s.speak(Script.ofText("<t>", "hi"), null));
    }

    @Test
    void anOverlongBreakIsRefusedWithItsPlace() {
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () ->
                                kevin16.speak(
                                        new Script("talk.xml", List.of(new ScriptBreak(1e6, 3, 7))),
                                        null));
        assertTrue(e.getMessage().startsWith("talk.xml:3:7: break of"), e.getMessage());
    }

    @Test
    void aFailingFreeTTSStageIsReportedAsFailedAndThrown() {
        try (FreeTTSSynthesizer s = new FreeTTSSynthesizer("kevin")) {
            s.allocate();
            @SuppressWarnings("unchecked")
            List<UtteranceProcessor> processors = s.voice().getUtteranceProcessors();
            AtomicBoolean broken = new AtomicBoolean(true);
            processors.add(
                    3,
                    utterance -> {
                        if (broken.get()) {
                            throw new ProcessException("deliberately broken stage");
                        }
                    });
            List<SpeakableEvent> events = new ArrayList<>();
            IllegalStateException e =
                    assertThrows(
                            IllegalStateException.class,
                            () -> s.speak(Script.ofText("<t>", "Hello."), events::add));
            assertTrue(e.getMessage().contains("deliberately broken stage"), e.getMessage());
            SpeakableEvent last = events.get(events.size() - 1);
            assertEquals(SpeakableEvent.Type.SPEAKABLE_FAILED, last.type());

            broken.set(false);
            Utterance u = s.speak(Script.ofText("<t>", "Hello."), null);
            assertEquals(List.of("hello"), labels(u.words()));
        }
    }
}
