package org.mobiface.speech.freetts;

import com.sun.speech.freetts.ProcessException;
import com.sun.speech.freetts.Utterance;
import com.sun.speech.freetts.UtteranceProcessor;
import com.sun.speech.freetts.Voice;
import com.sun.speech.freetts.en.us.cmu_us_kal.KevinVoiceDirectory;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.script.Script;
import org.mobiface.core.script.ScriptBreak;
import org.mobiface.core.script.ScriptItem;
import org.mobiface.core.script.ScriptMark;
import org.mobiface.core.script.ScriptText;
import org.mobiface.core.speech.EmotionSpan;
import org.mobiface.core.speech.SpeakableEvent;
import org.mobiface.core.speech.SpeakableListener;
import org.mobiface.core.speech.Synthesizer;
import org.mobiface.core.speech.TimedLabel;

/**
 * The project's {@link Synthesizer} on FreeTTS 1.2.2 with the CMU diphone voices {@code kevin16}
 * (16 kHz) and {@code kevin} (8 kHz).
 *
 * <p>How a script becomes audio: every {@link ScriptText} goes through {@code Voice.speak}, which
 * splits it into utterances (about one per sentence) and runs each through the voice's processor
 * list. We append one processor that keeps each finished utterance (its Segment, Word, SylStructure
 * and Unit relations and its {@code LPCResult}), make FreeTTS render the audio on the calling
 * thread (no output queue) into a {@link CapturingAudioPlayer}, and pair each utterance with the
 * samples the player received for it. A {@link ScriptBreak} is exactly {@code round(seconds *
 * rate)} zero samples; a {@link ScriptMark} is a point label at the current offset. Pieces are
 * concatenated at exact sample offsets.
 *
 * <p>Timing: phones are not placed at FreeTTS's predicted segment ends, which drift past the real
 * audio (1.8–2.6 % over a paragraph, because each utterance's audio stops at its last pitchmark in
 * the middle of the final pause). {@link PitchmarkAligner} replays the unit concatenator's
 * assignment of LPC frames to units, so each phone boundary is the sample where the frames of that
 * phone really end and the last phone of each utterance ends exactly at the last sample written.
 * See {@code docs/speech-timing.md}.
 *
 * <p>Events go to the listener on the calling thread after each script item is synthesised, in
 * audio order; the listener is never called from inside FreeTTS (which swallows exceptions).
 *
 * <p>Not thread-safe: one FreeTTS voice, one thread speaking at a time. Allocating loads the voice
 * once (about 0.4 s); every later {@link #speak} reuses it. Deterministic: the same script gives
 * identical samples and labels.
 */
public final class FreeTTSSynthesizer implements Synthesizer {
    /** The voice used when none is named. */
    public static final String DEFAULT_VOICE = "kevin16";

    /** The FreeTTS voice directory holding the kevin voices. */
    static final String VOICE_DIRECTORY =
            "com.sun.speech.freetts.en.us.cmu_us_kal.KevinVoiceDirectory";

    /** A single break may not be longer than this (a script is bounded; see MAX_AUDIO_SECONDS). */
    static final double MAX_BREAK_SECONDS = 600;

    /** The most audio one script may produce: half an hour. */
    static final double MAX_AUDIO_SECONDS = 1800;

    private static final String PAUSE = "pau";

    private final String voiceName;
    private final int sampleRate;
    private Voice voice;
    private final CapturingAudioPlayer player = new CapturingAudioPlayer(this::utteranceWritten);
    private final ArrayDeque<Utterance> synthesised = new ArrayDeque<>();
    private Session session;

    /**
     * @param voiceName {@code kevin16} or {@code kevin}
     * @throws InvalidInputException if the voice is neither
     */
    public FreeTTSSynthesizer(String voiceName) {
        if ("kevin16".equals(voiceName)) {
            sampleRate = 16000;
        } else if ("kevin".equals(voiceName)) {
            sampleRate = 8000;
        } else {
            throw InvalidInputException.inField(
                    "command line",
                    "--voice",
                    "expected kevin16 or kevin, got '" + voiceName + "'");
        }
        this.voiceName = voiceName;
    }

    @Override
    public void allocate() {
        if (voice != null) {
            return;
        }
        Voice v = kevinVoice(voiceName);
        v.allocate();
        // Render audio on the calling thread: stop the output thread allocate() started and
        // leave the voice without a queue (Voice then outputs each utterance synchronously).
        if (v.getOutputQueue() != null) {
            v.getOutputQueue().close();
        }
        v.setOutputQueue(null);
        v.setAudioPlayer(player);
        v.getUtteranceProcessors().add(new UtteranceKeeper());
        voice = v;
    }

    /**
     * The voice, made by its directory class directly rather than found through {@code
     * VoiceManager}'s discovery (a system property, a voices.txt on the class path, a scan of jar
     * manifests): the same on every host, and the Android app's class path has no such files.
     */
    private static Voice kevinVoice(String name) {
        for (Voice v : new KevinVoiceDirectory().getVoices()) {
            if (name.equals(v.getName())) {
                return v;
            }
        }
        throw new IllegalStateException("FreeTTS's " + VOICE_DIRECTORY + " has no voice " + name);
    }

    /**
     * Wraps every stage of the voice (also any added since allocate) in a {@link FailureRecorder}.
     * Needed for more than the message: FreeTTS 1.2.2's {@code Voice.processUtterance} only prints
     * a stage's ProcessException and neither cancels nor posts the utterance, so {@code
     * Voice.speak} would wait for it forever.
     */
    private void guardStages() {
        @SuppressWarnings("unchecked")
        List<UtteranceProcessor> processors = voice.getUtteranceProcessors();
        synchronized (processors) {
            for (int i = 0; i < processors.size(); i++) {
                UtteranceProcessor p = processors.get(i);
                if (!(p instanceof FailureRecorder) && !(p instanceof UtteranceKeeper)) {
                    processors.set(i, new FailureRecorder(p));
                }
            }
        }
    }

    @Override
    public void deallocate() {
        if (voice != null) {
            voice.deallocate();
            voice = null;
        }
    }

    @Override
    public boolean isAllocated() {
        return voice != null;
    }

    @Override
    public String voiceName() {
        return voiceName;
    }

    @Override
    public int sampleRate() {
        return sampleRate;
    }

    /** The FreeTTS voice, for tests that need to look inside or break a stage; null if free. */
    Voice voice() {
        return voice;
    }

    @Override
    public org.mobiface.core.speech.Utterance speak(Script script, SpeakableListener listener) {
        if (voice == null) {
            throw new IllegalStateException("speak before allocate: " + voiceName);
        }
        Session s = new Session(script.sourceName(), listener);
        session = s;
        synthesised.clear();
        try {
            s.event(SpeakableEvent.Type.TOP_OF_QUEUE, 0, script.sourceName(), 0);
            s.event(SpeakableEvent.Type.SPEAKABLE_STARTED, 0, script.sourceName(), 0);
            s.flush();
            for (ScriptItem item : script.items()) {
                if (item instanceof ScriptText text) {
                    speakText(s, text);
                } else if (item instanceof ScriptBreak pause) {
                    appendBreak(s, pause);
                } else if (item instanceof ScriptMark mark) {
                    s.marks.add(new TimedLabel(mark.name(), s.length, s.length));
                    s.event(SpeakableEvent.Type.MARKER_REACHED, s.length, mark.name(), 0);
                }
                s.flush();
            }
            s.event(SpeakableEvent.Type.SPEAKABLE_ENDED, s.length, script.sourceName(), 0);
            s.flush();
            return new org.mobiface.core.speech.Utterance(
                    sampleRate,
                    Arrays.copyOf(s.pcm, s.length),
                    s.words,
                    s.phones,
                    s.marks,
                    s.expressions,
                    s.chunks);
        } finally {
            session = null;
            synthesised.clear();
        }
    }

    private void speakText(Session s, ScriptText text) {
        s.textFirst = -1;
        s.textLast = -1;
        synthesised.clear();
        guardStages();
        int itemStart = s.length;
        boolean ok;
        try {
            ok = voice.speak(text.text());
        } catch (RuntimeException e) { // FreeTTS catches most of its failures itself
            s.failure = e;
            ok = false;
        }
        if (s.overLimit) {
            throw InvalidInputException.at(
                    s.source,
                    text.line(),
                    text.column(),
                    "the script speaks for more than " + (int) MAX_AUDIO_SECONDS + " s");
        }
        if (!ok || s.failure != null) {
            s.flush();
            String message =
                    "FreeTTS failed to synthesise \""
                            + excerpt(text.text())
                            + "\""
                            + (s.failure == null ? "" : ": " + s.failure);
            s.event(SpeakableEvent.Type.SPEAKABLE_FAILED, s.length, message, 0);
            s.flush();
            throw new IllegalStateException(message, s.failure);
        }
        long start = s.textFirst < 0 ? itemStart : s.textFirst;
        long end = s.textFirst < 0 ? itemStart : s.textLast;
        s.expressions.add(new EmotionSpan(text.emotion(), text.intensity(), start, end));
    }

    private void appendBreak(Session s, ScriptBreak pause) {
        if (pause.seconds() > MAX_BREAK_SECONDS) {
            throw InvalidInputException.at(
                    s.source,
                    pause.line(),
                    pause.column(),
                    "break of "
                            + pause.seconds()
                            + " s is longer than "
                            + (int) MAX_BREAK_SECONDS
                            + " s");
        }
        int count = (int) Math.round(pause.seconds() * sampleRate);
        if (count == 0) {
            return;
        }
        if (s.length + (long) count > s.maxSamples) {
            throw InvalidInputException.at(
                    s.source,
                    pause.line(),
                    pause.column(),
                    "the script speaks for more than " + (int) MAX_AUDIO_SECONDS + " s");
        }
        int start = s.length;
        s.ensure(count);
        Arrays.fill(s.pcm, start, start + count, (short) 0);
        s.length += count;
        s.chunks.add(new TimedLabel("break", start, s.length));
        s.phones.add(new TimedLabel(PAUSE, start, s.length));
        s.event(SpeakableEvent.Type.PHONEME_STARTED, start, PAUSE, count);
    }

    /** Called by the player (on the calling thread, inside Voice.speak) once per utterance. */
    private void utteranceWritten(short[] samples, int count) {
        Session s = session;
        Utterance utterance = synthesised.poll();
        if (s == null || s.overLimit || s.failure != null) {
            return;
        }
        if (utterance == null) {
            s.failure = new IllegalStateException("audio arrived without its utterance");
            return;
        }
        if (player.getAudioFormat() != null
                && Math.round(player.getAudioFormat().getSampleRate()) != sampleRate) {
            s.failure =
                    new IllegalStateException(
                            "voice "
                                    + voiceName
                                    + " produced "
                                    + player.getAudioFormat().getSampleRate()
                                    + " Hz, expected "
                                    + sampleRate);
            return;
        }
        if (count == 0) {
            return; // FreeTTS spoke nothing for it (e.g. only punctuation)
        }
        if (s.length + (long) count > s.maxSamples) {
            s.overLimit = true;
            return;
        }
        PitchmarkAligner.Alignment a = PitchmarkAligner.align(utterance, count);
        int offset = s.length;
        s.ensure(count);
        System.arraycopy(samples, 0, s.pcm, offset, count);
        s.length += count;
        s.chunks.add(new TimedLabel("speech", offset, s.length));

        if (a.phones.length == 0) { // audio without segments: keep the phones gapless
            s.phones.add(new TimedLabel(PAUSE, offset, s.length));
            s.event(SpeakableEvent.Type.PHONEME_STARTED, offset, PAUSE, count);
            return;
        }
        int word = 0;
        for (int i = 0; i < a.phones.length; i++) {
            long start = offset + a.phoneStart(i);
            long end = offset + a.phoneEnds[i];
            while (word < a.words.length && a.wordFirstPhone[word] == i) {
                long wordEnd = offset + a.phoneEnds[a.wordLastPhone[word]];
                s.words.add(new TimedLabel(a.words[word], start, wordEnd));
                s.event(SpeakableEvent.Type.WORD_STARTED, start, a.words[word], wordEnd - start);
                word++;
            }
            s.phones.add(new TimedLabel(a.phones[i], start, end));
            s.event(SpeakableEvent.Type.PHONEME_STARTED, start, a.phones[i], end - start);
            if (!PAUSE.equals(a.phones[i])) {
                if (s.textFirst < 0) {
                    s.textFirst = start;
                }
                s.textLast = end;
            }
        }
    }

    private static String excerpt(String text) {
        return text.length() <= 60 ? text : text.substring(0, 57) + "...";
    }

    /** The state of one {@link #speak} call. */
    private final class Session {
        final String source;
        final SpeakableListener listener;
        final long maxSamples = (long) (MAX_AUDIO_SECONDS * sampleRate);
        short[] pcm = new short[1 << 16];
        int length;
        final List<TimedLabel> words = new ArrayList<>();
        final List<TimedLabel> phones = new ArrayList<>();
        final List<TimedLabel> marks = new ArrayList<>();
        final List<TimedLabel> chunks = new ArrayList<>();
        final List<EmotionSpan> expressions = new ArrayList<>();
        private final List<SpeakableEvent> pending = new ArrayList<>();
        long textFirst;
        long textLast;
        boolean overLimit;
        Throwable failure;

        Session(String source, SpeakableListener listener) {
            this.source = source;
            this.listener = listener;
        }

        void ensure(int more) {
            int needed = length + more;
            if (pcm.length < needed) {
                pcm = Arrays.copyOf(pcm, Math.max(needed, pcm.length * 2));
            }
        }

        void event(SpeakableEvent.Type type, long position, String text, long duration) {
            pending.add(new SpeakableEvent(type, position, text, duration, sampleRate));
        }

        /** Delivers the queued events, outside FreeTTS's call stack. */
        void flush() {
            if (listener != null) {
                for (SpeakableEvent e : pending) {
                    listener.speakableUpdate(e);
                }
            }
            pending.clear();
        }
    }

    /** The last processor: keeps each finished utterance for the player to pair with its audio. */
    private final class UtteranceKeeper implements UtteranceProcessor {
        @Override
        public void processUtterance(Utterance utterance) {
            Session s = session;
            if (s != null && (s.overLimit || s.failure != null)) {
                // Stop Voice.speak early: it checks the speakable before every stage.
                utterance.getSpeakable().cancelled();
                return;
            }
            synthesised.add(utterance);
        }

        @Override
        public String toString() {
            return "MobifaceUtteranceKeeper";
        }
    }

    /**
     * Runs a FreeTTS stage; on failure keeps the exception for {@link #speak} to throw and cancels
     * the speakable, which makes Voice skip the remaining stages, the audio output and the rest of
     * the text, and return instead of waiting. The exception is not rethrown: Voice would only
     * print it.
     */
    private final class FailureRecorder implements UtteranceProcessor {
        private final UtteranceProcessor stage;

        FailureRecorder(UtteranceProcessor stage) {
            this.stage = stage;
        }

        @Override
        public void processUtterance(Utterance utterance) {
            try {
                stage.processUtterance(utterance);
            } catch (ProcessException | RuntimeException e) {
                Session s = session;
                if (s != null && s.failure == null) {
                    s.failure = e;
                }
                utterance.getSpeakable().cancelled();
            }
        }

        @Override
        public String toString() {
            return stage.toString();
        }
    }
}
