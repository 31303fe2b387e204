package org.mobiface.core.speech;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.script.ScriptBreak;
import org.mobiface.core.script.ScriptItem;
import org.mobiface.core.script.ScriptMark;

/**
 * Assembles an {@link Utterance} piece by piece on one sample clock, and queues the matching {@link
 * SpeakableEvent}s in audio order: the bookkeeping every engine adapter needs once its engine has
 * produced the samples and phone times of a piece of text. Pieces are appended at exact sample
 * offsets; a break is exactly {@code round(seconds * rate)} zero samples with one {@code pau}
 * phone; a mark is a point label at the current end.
 *
 * <p>Bounds: no single break longer than {@link #MAX_BREAK_SECONDS}, no more audio than {@link
 * #MAX_AUDIO_SECONDS} in all; both are reported as the user's error at the item.
 *
 * <p>Events are delivered to the listener by {@link #flush}, which an adapter calls outside its
 * engine's call stack. Not thread-safe: one builder per {@code speak} call.
 */
public final class UtteranceBuilder {
    /** A single break may not be longer than this. */
    public static final double MAX_BREAK_SECONDS = 600;

    /** The most audio one script may produce: half an hour. */
    public static final double MAX_AUDIO_SECONDS = 1800;

    /** The phone of silence, in every engine's alphabet. */
    public static final String PAUSE = "pau";

    private final int sampleRate;
    private final String source;
    private final SpeakableListener listener;
    private final long maxSamples;
    private short[] pcm = new short[1 << 16];
    private int length;
    private final List<TimedLabel> words = new ArrayList<>();
    private final List<TimedLabel> phones = new ArrayList<>();
    private final List<TimedLabel> marks = new ArrayList<>();
    private final List<TimedLabel> chunks = new ArrayList<>();
    private final List<EmotionSpan> expressions = new ArrayList<>();
    private final List<VoiceSpan> voices = new ArrayList<>();
    private final List<SpeakableEvent> pending = new ArrayList<>();

    /**
     * Starts the utterance of {@code source}: queues TOP_OF_QUEUE and SPEAKABLE_STARTED.
     *
     * @param listener may be null
     */
    public UtteranceBuilder(int sampleRate, String source, SpeakableListener listener) {
        this.sampleRate = sampleRate;
        this.source = source;
        this.listener = listener;
        this.maxSamples = (long) (MAX_AUDIO_SECONDS * sampleRate);
        event(SpeakableEvent.Type.TOP_OF_QUEUE, 0, source, 0);
        event(SpeakableEvent.Type.SPEAKABLE_STARTED, 0, source, 0);
    }

    public int sampleRate() {
        return sampleRate;
    }

    /** Samples so far: where the next piece starts. */
    public int length() {
        return length;
    }

    /** The phones so far (read-only view). */
    public List<TimedLabel> phones() {
        return java.util.Collections.unmodifiableList(phones);
    }

    /** Whether {@code count} more samples stay within the bound. */
    public boolean fits(long count) {
        return length + count <= maxSamples;
    }

    /**
     * @throws InvalidInputException if {@code count} more samples would exceed the bound
     */
    public void checkFits(ScriptItem item, long count) {
        if (!fits(count)) {
            throw tooLong(item);
        }
    }

    /** The user's error for a script that speaks longer than the bound, at {@code item}. */
    public InvalidInputException tooLong(ScriptItem item) {
        return InvalidInputException.at(
                source,
                item.line(),
                item.column(),
                "the script speaks for more than " + (int) MAX_AUDIO_SECONDS + " s");
    }

    /** Appends a break: zeros, one break chunk, one pause phone. */
    public void appendBreak(ScriptBreak pause) {
        if (pause.seconds() > MAX_BREAK_SECONDS) {
            throw InvalidInputException.at(
                    source,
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
        checkFits(pause, count);
        appendSilence(count);
    }

    /** Appends {@code count} zero samples as a break chunk with one pause phone. */
    public void appendSilence(int count) {
        int start = length;
        ensure(count);
        Arrays.fill(pcm, start, start + count, (short) 0);
        length += count;
        chunks.add(new TimedLabel("break", start, length));
        phone(PAUSE, start, length);
    }

    /** Puts a mark at the current end. */
    public void mark(ScriptMark mark) {
        mark(mark.name());
    }

    /** Puts a mark at the current end. */
    public void mark(String name) {
        marks.add(new TimedLabel(name, length, length));
        event(SpeakableEvent.Type.MARKER_REACHED, length, name, 0);
    }

    /**
     * Appends synthesised samples as one speech chunk; the caller then adds its phones (which must
     * tile the chunk) and words.
     *
     * @return the offset of the chunk's first sample
     */
    public int appendSpeech(short[] samples, int from, int count) {
        int offset = length;
        ensure(count);
        System.arraycopy(samples, from, pcm, offset, count);
        length += count;
        chunks.add(new TimedLabel("speech", offset, length));
        return offset;
    }

    /** Adds a word (absolute samples) and queues its event; call before its first phone. */
    public void word(String word, long start, long end) {
        words.add(new TimedLabel(word, start, end));
        event(SpeakableEvent.Type.WORD_STARTED, start, word, end - start);
    }

    /** Adds a phone (absolute samples) and queues its event. */
    public void phone(String name, long start, long end) {
        phones.add(new TimedLabel(name, start, end));
        event(SpeakableEvent.Type.PHONEME_STARTED, start, name, end - start);
    }

    public void expression(EmotionSpan span) {
        expressions.add(span);
    }

    /** Records who spoke {@code [start, end)}; joins a span of the same voice that ends there. */
    public void voice(VoiceSpan span) {
        if (span.end() == span.start()) {
            return;
        }
        if (!voices.isEmpty()) {
            VoiceSpan last = voices.get(voices.size() - 1);
            if (last.sameVoice(span) && last.end() == span.start()) {
                voices.set(voices.size() - 1, last.between(last.start(), span.end()));
                return;
            }
        }
        voices.add(span);
    }

    /** Queues SPEAKABLE_FAILED with the message, delivers the queue. */
    public void failed(String message) {
        event(SpeakableEvent.Type.SPEAKABLE_FAILED, length, message, 0);
        flush();
    }

    /** Queues SPEAKABLE_ENDED, delivers the queue and returns the utterance. */
    public Utterance finish() {
        event(SpeakableEvent.Type.SPEAKABLE_ENDED, length, source, 0);
        flush();
        return new Utterance(
                sampleRate,
                Arrays.copyOf(pcm, length),
                words,
                phones,
                marks,
                expressions,
                chunks,
                voices);
    }

    /** Delivers the queued events in order. */
    public void flush() {
        if (listener != null) {
            for (SpeakableEvent e : pending) {
                listener.speakableUpdate(e);
            }
        }
        pending.clear();
    }

    private void event(SpeakableEvent.Type type, long position, String text, long duration) {
        pending.add(new SpeakableEvent(type, position, text, duration, sampleRate));
    }

    private void ensure(int more) {
        int needed = length + more;
        if (pcm.length < needed) {
            pcm = Arrays.copyOf(pcm, Math.max(needed, pcm.length * 2));
        }
    }
}
