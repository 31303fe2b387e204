package org.mobiface.speech.freetts;

import com.sun.speech.freetts.ProcessException;
import com.sun.speech.freetts.Utterance;
import com.sun.speech.freetts.UtteranceProcessor;
import com.sun.speech.freetts.Voice;
import com.sun.speech.freetts.en.us.cmu_us_kal.KevinVoiceDirectory;
import java.util.ArrayDeque;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.FutureTask;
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
import org.mobiface.core.speech.UtteranceBuilder;
import org.mobiface.core.speech.VoiceSpan;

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
    /** The engine's name in an utterance's voice spans and in timelines. */
    public static final String ENGINE = "freetts";

    /** The voice used when none is named. */
    public static final String DEFAULT_VOICE = "kevin16";

    /** The FreeTTS voice directory holding the kevin voices. */
    static final String VOICE_DIRECTORY =
            "com.sun.speech.freetts.en.us.cmu_us_kal.KevinVoiceDirectory";

    /** A single break may not be longer than this (a script is bounded; see MAX_AUDIO_SECONDS). */
    static final double MAX_BREAK_SECONDS = UtteranceBuilder.MAX_BREAK_SECONDS;

    /** The most audio one script may produce: half an hour. */
    static final double MAX_AUDIO_SECONDS = UtteranceBuilder.MAX_AUDIO_SECONDS;

    private static final String PAUSE = UtteranceBuilder.PAUSE;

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
        Voice v = Preallocated.take(voiceName);
        if (v == null) {
            v = kevinVoice(voiceName);
            v.allocate();
        }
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
     * Starts allocating a voice on a daemon thread, for a command that will speak with it: the next
     * {@link #allocate()} of that voice, on any thread, takes it (waiting for it if need be)
     * instead of allocating its own. FreeTTS's allocation (reading the lexicon and the voice's
     * data, about half a second in a cold JVM) then overlaps whatever the command does before it
     * speaks: parsing its command line and script, loading a model, opening GL. At most one voice
     * waits; a voice nobody takes costs only its memory and the thread's work.
     *
     * @throws InvalidInputException if the voice is neither kevin16 nor kevin
     */
    public static void preallocate(String voiceName) {
        new FreeTTSSynthesizer(voiceName); // checks the name
        Preallocated.start(voiceName);
    }

    /** The one voice {@link #preallocate} made or is making. */
    private static final class Preallocated {
        private static String name;
        private static FutureTask<Voice> task;

        static synchronized void start(String voiceName) {
            if (task != null) {
                return;
            }
            name = voiceName;
            task =
                    new FutureTask<>(
                            () -> {
                                Voice v = kevinVoice(voiceName);
                                v.allocate();
                                return v;
                            });
            Thread t = new Thread(task, "mobiface-freetts-allocate");
            t.setDaemon(true);
            t.start();
        }

        /** The preallocated voice if it is this one (once), else null; a failure counts as none. */
        static Voice take(String voiceName) {
            FutureTask<Voice> mine;
            synchronized (Preallocated.class) {
                if (task == null || !voiceName.equals(name)) {
                    return null;
                }
                mine = task;
                task = null;
                name = null;
            }
            try {
                return mine.get();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return null;
            } catch (ExecutionException e) {
                return null; // allocate on the caller's thread instead, where the error shows
            }
        }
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
        Session s = new Session(new UtteranceBuilder(sampleRate, script.sourceName(), listener));
        session = s;
        synthesised.clear();
        try {
            s.b.flush();
            for (ScriptItem item : script.items()) {
                if (item instanceof ScriptText text) {
                    speakText(s, script, text);
                } else if (item instanceof ScriptBreak pause) {
                    s.b.appendBreak(pause);
                } else if (item instanceof ScriptMark mark) {
                    s.b.mark(mark);
                }
                s.b.flush();
            }
            s.b.voice(new VoiceSpan(ENGINE, voiceName, "en", PhoneAlphabet.CMU, 0, s.b.length()));
            return s.b.finish();
        } finally {
            session = null;
            synthesised.clear();
        }
    }

    private void speakText(Session s, Script script, ScriptText text) {
        EnglishLetters.check(script, text, voiceName);
        SpeakableText.checkWordLengths(script, text);
        s.textFirst = -1;
        s.textLast = -1;
        synthesised.clear();
        guardStages();
        int itemStart = s.b.length();
        boolean ok;
        try {
            ok = voice.speak(text.text());
        } catch (RuntimeException e) { // FreeTTS catches most of its failures itself
            s.failure = e;
            ok = false;
        }
        if (s.overLimit) {
            throw s.b.tooLong(text);
        }
        if (!ok || s.failure != null) {
            s.b.flush();
            String message =
                    "FreeTTS failed to synthesise \""
                            + excerpt(text.text())
                            + "\""
                            + (s.failure == null ? "" : ": " + s.failure);
            s.b.failed(message);
            throw new IllegalStateException(message, s.failure);
        }
        long start = s.textFirst < 0 ? itemStart : s.textFirst;
        long end = s.textFirst < 0 ? itemStart : s.textLast;
        s.b.expression(new EmotionSpan(text.emotion(), text.intensity(), start, end));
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
        if (!s.b.fits(count)) {
            s.overLimit = true;
            return;
        }
        PitchmarkAligner.Alignment a = PitchmarkAligner.align(utterance, count);
        int offset = s.b.appendSpeech(samples, 0, count);

        if (a.phones.length == 0) { // audio without segments: keep the phones gapless
            s.b.phone(PAUSE, offset, s.b.length());
            return;
        }
        int word = 0;
        for (int i = 0; i < a.phones.length; i++) {
            long start = offset + a.phoneStart(i);
            long end = offset + a.phoneEnds[i];
            while (word < a.words.length && a.wordFirstPhone[word] == i) {
                long wordEnd = offset + a.phoneEnds[a.wordLastPhone[word]];
                s.b.word(a.words[word], start, wordEnd);
                word++;
            }
            s.b.phone(a.phones[i], start, end);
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
    private static final class Session {
        final UtteranceBuilder b;
        long textFirst;
        long textLast;
        boolean overLimit;
        Throwable failure;

        Session(UtteranceBuilder b) {
            this.b = b;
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
