package org.mobiface.speech.espeak;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.script.Script;
import org.mobiface.core.script.ScriptBreak;
import org.mobiface.core.script.ScriptItem;
import org.mobiface.core.script.ScriptMark;
import org.mobiface.core.script.ScriptText;
import org.mobiface.core.speech.EmotionSpan;
import org.mobiface.core.speech.PhoneAlphabet;
import org.mobiface.core.speech.SpeakableListener;
import org.mobiface.core.speech.SpeakableText;
import org.mobiface.core.speech.Synthesizer;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.speech.UtteranceBuilder;
import org.mobiface.core.speech.VoiceSpan;

/**
 * The project's {@link Synthesizer} on espeak-ng (libespeak-ng 1.51, Debian's {@code
 * libespeak-ng1}, GPL-3, loaded at run time through JNA and optional): the world's languages, one
 * espeak-ng voice per instance ({@code de}, {@code fr}, {@code cmn-latn-pinyin} ...).
 *
 * <p>How a script becomes audio: each {@link ScriptText} is one synchronous {@code espeak_Synth}
 * call; its samples (22,050 Hz, 16-bit mono) are one speech chunk, and its phone events, which
 * carry the exact sample where each phone starts ({@code espeak_EVENT.sample}), become the phones:
 * each ends where the next starts and the last ends at the last sample the call produced, so every
 * chunk's last phone ends at its audio length by construction. Phones are IPA without stress marks;
 * espeak-ng's unnamed pause events and any audio before the first phone are {@code pau}. Its
 * language-switch events ({@code (en)} ... {@code (cmn)}) are not phones and are dropped. Breaks
 * are exact zero runs and marks are point labels, as with FreeTTS ({@link UtteranceBuilder}).
 *
 * <p>Words: espeak-ng's word events give the character range of the word in the text and a sample
 * near its start; a word runs from the first spoken phone at or after that sample to the last
 * spoken phone before the next word's sample, so it starts and ends on phone boundaries. Word
 * events espeak-ng repeats for one stretch of text (numbers read as several words) are one word.
 *
 * <p>Refusals: a word of a script espeak-ng's voice cannot read, for which it switches to English
 * to name the characters ("Chinese letter" for kanji with the {@code ja} voice), is the user's
 * error at that character, as is a word longer than {@link SpeakableText#MAX_WORD_LETTERS} letters.
 *
 * <p>Not thread-safe, like every synthesizer; instances share the process's one libespeak-ng
 * ({@link EspeakEngine}), which serialises calls.
 */
public final class EspeakSynthesizer implements Synthesizer {
    /** The engine's name in an utterance's voice spans and in timelines. */
    public static final String ENGINE = "espeak-ng";

    /** espeak-ng's output rate (fixed for its formant voices). */
    public static final int SAMPLE_RATE = 22050;

    /** Languages whose espeak-ng 1.51 voice is not the one of the same name. */
    private static final Map<String, String> VOICE_OF_LANGUAGE = new HashMap<>();

    static {
        // 1.51's plain cmn voice reads the tone digits of its own pinyin as English numbers
        // ("ni three"); cmn-latn-pinyin speaks the same dictionary as Mandarin.
        for (String l : new String[] {"cmn", "zh", "zh-cn", "zh-hans", "cmn-hans"}) {
            VOICE_OF_LANGUAGE.put(l, "cmn-latn-pinyin");
        }
    }

    private final String voiceName;
    private final String language;
    private EspeakEngine engine;

    /**
     * @param voiceName an espeak-ng voice or language name ({@code espeak-ng --voices} lists them)
     * @param language the language tag the voice speaks for, recorded in the utterance
     */
    public EspeakSynthesizer(String voiceName, String language) {
        if (voiceName == null || voiceName.isEmpty()) {
            throw new IllegalArgumentException("empty espeak-ng voice name");
        }
        this.voiceName = voiceName;
        this.language = language == null ? voiceName : language;
    }

    public EspeakSynthesizer(String voiceName) {
        this(voiceName, voiceName);
    }

    /**
     * The espeak-ng voice that speaks a language tag: the voice of the same name, except Mandarin
     * ({@code cmn}, {@code zh}), which is {@code cmn-latn-pinyin}.
     */
    public static String voiceForLanguage(String language) {
        return VOICE_OF_LANGUAGE.getOrDefault(language, language);
    }

    /**
     * Loads libespeak-ng (once per process) and checks that the voice exists.
     *
     * @throws InvalidInputException if the library or its data is missing (naming the Debian
     *     package) or espeak-ng has no such voice
     */
    @Override
    public void allocate() {
        if (engine != null) {
            return;
        }
        EspeakEngine e = EspeakEngine.get();
        if (!e.hasVoice(voiceName)) {
            throw InvalidInputException.inField(
                    "command line",
                    "--lang/--voice",
                    "espeak-ng has no voice or language '"
                            + voiceName
                            + "' (espeak-ng --voices lists them)");
        }
        engine = e;
    }

    @Override
    public void deallocate() {
        engine = null; // the library stays loaded for the process: it is global state
    }

    @Override
    public boolean isAllocated() {
        return engine != null;
    }

    @Override
    public String voiceName() {
        return voiceName;
    }

    /** The language tag recorded for what this voice speaks. */
    public String language() {
        return language;
    }

    @Override
    public int sampleRate() {
        return engine == null ? SAMPLE_RATE : engine.sampleRate();
    }

    @Override
    public Utterance speak(Script script, SpeakableListener listener) {
        if (engine == null) {
            throw new IllegalStateException("speak before allocate: espeak-ng " + voiceName);
        }
        UtteranceBuilder b =
                new UtteranceBuilder(engine.sampleRate(), script.sourceName(), listener);
        b.flush();
        for (ScriptItem item : script.items()) {
            if (item instanceof ScriptText text) {
                speakText(b, script, text);
            } else if (item instanceof ScriptBreak pause) {
                b.appendBreak(pause);
            } else if (item instanceof ScriptMark mark) {
                b.mark(mark);
            }
            b.flush();
        }
        b.voice(new VoiceSpan(ENGINE, voiceName, language, PhoneAlphabet.IPA, 0, b.length()));
        return b.finish();
    }

    private void speakText(UtteranceBuilder b, Script script, ScriptText text) {
        SpeakableText.checkWordLengths(script, text);
        EspeakEngine.Capture c;
        try {
            c = engine.synth(voiceName, text.text());
        } catch (IllegalStateException e) {
            b.failed(e.getMessage());
            throw e;
        }
        int n = c.pcm.length;
        int itemStart = b.length();
        if (n == 0) {
            b.expression(new EmotionSpan(text.emotion(), text.intensity(), itemStart, itemStart));
            return;
        }
        b.checkFits(text, n);
        PhoneTimes phones = PhoneTimes.of(c, n);
        refuseUnreadable(script, text, c, phones);
        int offset = b.appendSpeech(c.pcm, 0, n);

        List<int[]> words = words(c, phones, text.text());
        int w = 0;
        long first = -1;
        long last = -1;
        for (int i = 0; i < phones.count(); i++) {
            long start = offset + phones.start[i];
            long end = offset + phones.end(i, n);
            while (w < words.size() && words.get(w)[0] == i) {
                int[] word = words.get(w);
                b.word(
                        wordText(text.text(), word[2], word[3]),
                        start,
                        offset + phones.end(word[1], n));
                w++;
            }
            b.phone(phones.name[i], start, end);
            if (!phones.isPause(i)) {
                if (first < 0) {
                    first = start;
                }
                last = end;
            }
        }
        long spanStart = first < 0 ? itemStart : first;
        long spanEnd = first < 0 ? itemStart : last;
        b.expression(new EmotionSpan(text.emotion(), text.intensity(), spanStart, spanEnd));
    }

    /**
     * Words as {first phone, last phone, first code point, code point count}: one per stretch of
     * text espeak-ng announced, spanning its spoken phones.
     */
    private static List<int[]> words(EspeakEngine.Capture c, PhoneTimes phones, String text) {
        List<Integer> events = new ArrayList<>();
        for (int e = 0; e < c.events(); e++) {
            if (c.type[e] == EspeakLibrary.EVENT_WORD) {
                int k = events.size();
                if (k > 0 && c.textPosition[events.get(k - 1)] == c.textPosition[e]) {
                    continue; // the same stretch of text again: one word
                }
                events.add(e);
            }
        }
        List<int[]> out = new ArrayList<>();
        int nextPhone = 0;
        for (int k = 0; k < events.size(); k++) {
            int e = events.get(k);
            long from = c.sample[e];
            long until = k + 1 < events.size() ? c.sample[events.get(k + 1)] : Long.MAX_VALUE;
            int firstPhone = -1;
            int lastPhone = -1;
            for (int i = nextPhone; i < phones.count() && phones.start[i] < until; i++) {
                if (phones.isPause(i) || phones.start[i] < from) {
                    continue;
                }
                if (firstPhone < 0) {
                    firstPhone = i;
                }
                lastPhone = i;
            }
            if (firstPhone < 0) {
                continue; // espeak-ng spoke nothing for it
            }
            out.add(new int[] {firstPhone, lastPhone, c.textPosition[e] - 1, c.length[e]});
            nextPhone = lastPhone + 1;
        }
        return out;
    }

    /** The text of code points {@code [first, first + count)}, clamped to the text. */
    private static String wordText(String text, int firstCodePoint, int count) {
        int cps = text.codePointCount(0, text.length());
        int a = Math.max(0, Math.min(firstCodePoint, cps));
        int z = Math.max(a, Math.min(a + Math.max(count, 1), cps));
        String w = text.substring(text.offsetByCodePoints(0, a), text.offsetByCodePoints(0, z));
        // espeak-ng's ranges may take in the punctuation after a word.
        int end = w.length();
        while (end > 0 && !Character.isLetterOrDigit(w.codePointBefore(end))) {
            end -= Character.charCount(w.codePointBefore(end));
        }
        return end == 0 ? w : w.substring(0, end);
    }

    /**
     * Refuses a word espeak-ng could only name in English: a switch to {@code (en)} inside the
     * speech of a word that holds no Latin letter (Latin words in another language's text are
     * rightly read as English).
     */
    private void refuseUnreadable(
            Script script, ScriptText text, EspeakEngine.Capture c, PhoneTimes phones) {
        if (language.startsWith("en")) {
            return;
        }
        for (int e = 0; e < c.events(); e++) {
            if (c.type[e] != EspeakLibrary.EVENT_PHONEME || !"(en)".equals(c.name[e])) {
                continue;
            }
            int word = -1;
            for (int k = 0; k < c.events(); k++) {
                if (c.type[k] == EspeakLibrary.EVENT_WORD && c.sample[k] <= c.sample[e]) {
                    word = k;
                }
            }
            if (word < 0) {
                continue;
            }
            String s = text.text();
            int cps = s.codePointCount(0, s.length());
            int a = Math.max(0, Math.min(c.textPosition[word] - 1, cps));
            int z = Math.min(cps, a + Math.max(1, c.length[word]));
            int from = s.offsetByCodePoints(0, a);
            int to = s.offsetByCodePoints(0, z);
            int bad = -1;
            boolean latin = false;
            for (int i = from; i < to; i += Character.charCount(s.codePointAt(i))) {
                int cp = s.codePointAt(i);
                if (Character.isLetter(cp)) {
                    if (Character.UnicodeScript.of(cp) == Character.UnicodeScript.LATIN) {
                        latin = true;
                    } else if (bad < 0) {
                        bad = i;
                    }
                }
            }
            if (!latin && bad >= 0) {
                int cp = s.codePointAt(bad);
                int[] at = script.position(text, bad);
                String hint = SpeakableText.likelyLanguage(cp);
                throw InvalidInputException.at(
                        script.sourceName(),
                        at[0],
                        at[1],
                        "espeak-ng's "
                                + voiceName
                                + " voice cannot read "
                                + SpeakableText.describe(cp)
                                + " (it would only name it in English)"
                                + (hint == null || hint.equals(language)
                                        ? ""
                                        : "; use --lang " + hint));
            }
        }
    }

    /** The phones of one synth call, in samples from its start. */
    static final class PhoneTimes {
        final String[] name;
        final int[] start;
        private final int count;

        private PhoneTimes(String[] name, int[] start, int count) {
            this.name = name;
            this.start = start;
            this.count = count;
        }

        int count() {
            return count;
        }

        int end(int i, int total) {
            return i + 1 < count ? start[i + 1] : total;
        }

        boolean isPause(int i) {
            return UtteranceBuilder.PAUSE.equals(name[i]);
        }

        /**
         * Phones from the events: starts clamped into the audio and never backwards, unnamed events
         * as pauses, language switches dropped, a pause before the first phone when it starts late,
         * phones of no length dropped (the later of two at one sample wins) and neighbouring pauses
         * joined. Tiles {@code [0, total)}.
         */
        static PhoneTimes of(EspeakEngine.Capture c, int total) {
            String[] names = new String[c.events() + 1];
            int[] starts = new int[c.events() + 1];
            int n = 0;
            int previous = 0;
            for (int e = 0; e < c.events(); e++) {
                if (c.type[e] != EspeakLibrary.EVENT_PHONEME) {
                    continue;
                }
                String name = c.name[e];
                if (name.startsWith("(") && name.endsWith(")")) {
                    continue; // a language switch, not a sound
                }
                if (name.isEmpty()) {
                    name = UtteranceBuilder.PAUSE;
                }
                int at = Math.max(previous, Math.min(total, Math.max(0, c.sample[e])));
                if (at == total) {
                    continue; // a phone at the very end has no audio
                }
                if (n == 0 && at > 0) {
                    names[n] = UtteranceBuilder.PAUSE;
                    starts[n++] = 0;
                }
                if (n > 0 && starts[n - 1] == at) {
                    n--; // the earlier phone at this sample has no length
                }
                if (n > 0
                        && names[n - 1].equals(UtteranceBuilder.PAUSE)
                        && name.equals(UtteranceBuilder.PAUSE)) {
                    continue;
                }
                names[n] = name;
                starts[n++] = at;
                previous = at;
            }
            if (n == 0) {
                names[n] = UtteranceBuilder.PAUSE;
                starts[n++] = 0;
            }
            return new PhoneTimes(names, starts, n);
        }
    }
}
