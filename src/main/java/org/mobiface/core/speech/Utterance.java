package org.mobiface.core.speech;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Objects;

/**
 * The result of speaking a script: 16-bit mono PCM at one sample rate, and the words, phones, marks
 * and emotion spans, all on the same audio clock (samples from the first sample of the audio).
 *
 * <p>{@code chunks} are the pieces the audio was concatenated from, in order and without gaps: one
 * per utterance the engine synthesised (label {@code "speech"}) and one per break (label {@code
 * "break"}). Phones and words never straddle a chunk boundary.
 *
 * <p>Immutable and thread-safe: {@link #samples()} returns a copy; use {@link #sample(int)} or
 * {@link #copySamples} on hot paths.
 */
public final class Utterance {
    private final int sampleRate;
    private final short[] pcm;
    private final List<TimedLabel> words;
    private final List<TimedLabel> phones;
    private final List<TimedLabel> marks;
    private final List<EmotionSpan> expressions;
    private final List<TimedLabel> chunks;
    private final List<VoiceSpan> voices;

    /** An utterance of an engine that does not say who spoke: phones are read as CMU. */
    public Utterance(
            int sampleRate,
            short[] pcm,
            List<TimedLabel> words,
            List<TimedLabel> phones,
            List<TimedLabel> marks,
            List<EmotionSpan> expressions,
            List<TimedLabel> chunks) {
        this(sampleRate, pcm, words, phones, marks, expressions, chunks, new ArrayList<>());
    }

    /**
     * @param voices who spoke which stretch, in order (empty when unknown: phones are then CMU)
     */
    public Utterance(
            int sampleRate,
            short[] pcm,
            List<TimedLabel> words,
            List<TimedLabel> phones,
            List<TimedLabel> marks,
            List<EmotionSpan> expressions,
            List<TimedLabel> chunks,
            List<VoiceSpan> voices) {
        if (sampleRate <= 0) {
            throw new IllegalArgumentException("sample rate must be positive: " + sampleRate);
        }
        this.sampleRate = sampleRate;
        this.pcm = Objects.requireNonNull(pcm, "pcm").clone();
        this.words = frozen(words, "words");
        this.phones = frozen(phones, "phones");
        this.marks = frozen(marks, "marks");
        this.expressions = Collections.unmodifiableList(new ArrayList<>(expressions));
        this.chunks = frozen(chunks, "chunks");
        for (VoiceSpan v : voices) {
            if (v.end() > pcm.length) {
                throw new IllegalArgumentException(
                        "voice " + v + " ends after the audio (" + pcm.length + " samples)");
            }
        }
        this.voices = Collections.unmodifiableList(new ArrayList<>(voices));
    }

    private List<TimedLabel> frozen(List<TimedLabel> list, String what) {
        for (TimedLabel t : list) {
            if (t.end() > pcm.length) {
                throw new IllegalArgumentException(
                        what + " " + t + " ends after the audio (" + pcm.length + " samples)");
            }
        }
        return Collections.unmodifiableList(new ArrayList<>(list));
    }

    public int sampleRate() {
        return sampleRate;
    }

    /** Number of audio samples. */
    public int length() {
        return pcm.length;
    }

    /** Length of the audio in seconds. */
    public double durationSeconds() {
        return pcm.length / (double) sampleRate;
    }

    public short sample(int index) {
        return pcm[index];
    }

    /** A copy of the PCM samples. */
    public short[] samples() {
        return pcm.clone();
    }

    /** Copies {@code count} samples from {@code from} into {@code dst} at {@code dstOffset}. */
    public void copySamples(int from, short[] dst, int dstOffset, int count) {
        System.arraycopy(pcm, from, dst, dstOffset, count);
    }

    /** Words as the engine spoke them (its normalised spelling), in order. */
    public List<TimedLabel> words() {
        return words;
    }

    /** Phones in the engine's phone set ({@code pau} for silence), in order, without gaps. */
    public List<TimedLabel> phones() {
        return phones;
    }

    /** Marks of the script, each with {@code start == end}. */
    public List<TimedLabel> marks() {
        return marks;
    }

    /** Emotion spans of the script (neutral text included), in order. */
    public List<EmotionSpan> expressions() {
        return expressions;
    }

    /**
     * Who spoke which stretch (engine, voice, language, phone alphabet), in order; may be empty.
     */
    public List<VoiceSpan> voices() {
        return voices;
    }

    /**
     * The alphabet of the phone starting at {@code sample}: that of the voice span holding it, CMU
     * when no span does (an engine that records no voices is FreeTTS-like).
     */
    public PhoneAlphabet alphabetAt(long sample) {
        for (VoiceSpan v : voices) {
            if (sample >= v.start() && sample < v.end()) {
                return v.alphabet();
            }
        }
        return PhoneAlphabet.CMU;
    }

    /** The concatenated pieces of audio, {@code "speech"} or {@code "break"}, covering it all. */
    public List<TimedLabel> chunks() {
        return chunks;
    }
}
