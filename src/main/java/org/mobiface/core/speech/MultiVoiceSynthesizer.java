package org.mobiface.core.speech;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import org.mobiface.core.script.Script;
import org.mobiface.core.script.ScriptItem;
import org.mobiface.core.script.ScriptText;

/**
 * Speaks a script whose text switches language ({@code xml:lang}) with one voice per language,
 * engines mixed, on one sample clock: the script is cut into runs of consecutive items for one
 * voice (a break or mark goes with the text before it, or the first text when it comes first), each
 * run is spoken by its voice, and the runs are appended at exact offsets, so the second run starts
 * on the sample where the first ends.
 *
 * <p>Rates: when all runs share a voice the script goes to that voice unchanged, at its own rate.
 * When voices differ, everything is brought to the highest of their rates ({@link Resampler}; for
 * FreeTTS kevin16 with espeak-ng that is 22,050 Hz): speech chunk by chunk, breaks as fresh zero
 * runs, labels mapped by the same rounding so that every chunk's last phone still ends at its
 * audio's end. Going up loses nothing of the 16 kHz voice; going down would lose espeak-ng's top
 * band.
 *
 * <p>A script that yields no speech at all (only punctuation, symbols the voices skip, or breaks)
 * is refused as the user's error: never an empty timeline, a zero-frame video or a 44-byte WAV.
 *
 * <p>Voices are allocated when a script first needs them, so a script in one language never loads
 * another engine. Not thread-safe; deallocating frees every voice it allocated.
 */
public final class MultiVoiceSynthesizer implements Synthesizer {
    /** Chooses the voice for a language; returns the same instance for the same voice. */
    public interface VoiceResolver {
        /**
         * @param language the text's {@code xml:lang} (lower-case), or null when it has none
         * @throws org.mobiface.core.InvalidInputException when no voice speaks it
         */
        Synthesizer voiceFor(String language);
    }

    private final VoiceResolver resolver;
    private final Map<Synthesizer, Boolean> allocated = new IdentityHashMap<>();
    private boolean open;

    public MultiVoiceSynthesizer(VoiceResolver resolver) {
        this.resolver = resolver;
    }

    @Override
    public void allocate() {
        open = true;
    }

    @Override
    public void deallocate() {
        for (Synthesizer s : allocated.keySet()) {
            s.deallocate();
        }
        allocated.clear();
        open = false;
    }

    @Override
    public boolean isAllocated() {
        return open;
    }

    /** The voice of text without a language. */
    @Override
    public String voiceName() {
        return resolver.voiceFor(null).voiceName();
    }

    /** The rate of the voice of text without a language (a mixed script may come out higher). */
    @Override
    public int sampleRate() {
        return resolver.voiceFor(null).sampleRate();
    }

    @Override
    public Utterance speak(Script script, SpeakableListener listener) {
        if (!open) {
            throw new IllegalStateException("speak before allocate");
        }
        List<Synthesizer> voices = new ArrayList<>();
        List<List<ScriptItem>> runs = runs(script, voices);
        if (runs.size() == 1) {
            return SpeakableText.requireSpeech(
                    script, ready(voices.get(0)).speak(script, listener));
        }
        int rate = 0;
        for (Synthesizer v : voices) {
            rate = Math.max(rate, ready(v).sampleRate());
        }
        UtteranceBuilder b = new UtteranceBuilder(rate, script.sourceName(), listener);
        b.flush();
        for (int r = 0; r < runs.size(); r++) {
            Utterance u = voices.get(r).speak(script.withItems(runs.get(r)), null);
            append(b, u, runs.get(r).get(0));
            b.flush();
        }
        return SpeakableText.requireSpeech(script, b.finish());
    }

    private Synthesizer ready(Synthesizer s) {
        if (!allocated.containsKey(s)) {
            s.allocate();
            allocated.put(s, Boolean.TRUE);
        }
        return s;
    }

    /** Cuts the items into runs for one voice each; {@code voices} receives the run's voice. */
    private List<List<ScriptItem>> runs(Script script, List<Synthesizer> voices) {
        List<List<ScriptItem>> runs = new ArrayList<>();
        List<ScriptItem> leading = new ArrayList<>();
        for (ScriptItem item : script.items()) {
            if (item instanceof ScriptText text) {
                Synthesizer v = resolver.voiceFor(text.language());
                if (runs.isEmpty() || voices.get(voices.size() - 1) != v) {
                    runs.add(new ArrayList<>());
                    voices.add(v);
                }
                List<ScriptItem> run = runs.get(runs.size() - 1);
                run.addAll(leading);
                leading.clear();
                run.add(item);
            } else if (runs.isEmpty()) {
                leading.add(item);
            } else {
                runs.get(runs.size() - 1).add(item);
            }
        }
        if (runs.isEmpty()) { // breaks and marks only
            runs.add(leading);
            voices.add(resolver.voiceFor(null));
        }
        return runs;
    }

    /** Appends a run's utterance at the builder's end, at the builder's rate. */
    private static void append(UtteranceBuilder b, Utterance u, ScriptItem first) {
        int from = u.sampleRate();
        int to = b.sampleRate();
        long offset = b.length();
        b.checkFits(first, Resampler.position(u.length(), from, to));
        List<TimedLabel> phones = u.phones();
        List<TimedLabel> words = u.words();
        List<TimedLabel> marks = u.marks();
        int p = 0;
        int w = 0;
        int m = 0;
        short[] samples = u.samples();
        for (TimedLabel chunk : u.chunks()) {
            while (m < marks.size() && marks.get(m).start() <= chunk.start()) {
                b.mark(marks.get(m++).label());
            }
            long start = Resampler.position(chunk.start(), from, to);
            long end = Resampler.position(chunk.end(), from, to);
            if (chunk.label().equals("break")) {
                b.appendSilence((int) (end - start));
                while (p < phones.size() && phones.get(p).end() <= chunk.end()) {
                    p++; // the break's own pause phone, made again by appendSilence
                }
                continue;
            }
            short[] piece = new short[(int) chunk.length()];
            System.arraycopy(samples, (int) chunk.start(), piece, 0, piece.length);
            b.appendSpeech(
                    Resampler.resample(piece, piece.length, chunk.start(), from, to),
                    0,
                    (int) (end - start));
            while (p < phones.size() && phones.get(p).end() <= chunk.end()) {
                TimedLabel phone = phones.get(p++);
                long ps = offset + Resampler.position(phone.start(), from, to);
                long pe = offset + Resampler.position(phone.end(), from, to);
                while (w < words.size() && words.get(w).start() <= phone.start()) {
                    TimedLabel word = words.get(w++);
                    b.word(
                            word.label(),
                            offset + Resampler.position(word.start(), from, to),
                            offset + Resampler.position(word.end(), from, to));
                }
                if (pe > ps) {
                    b.phone(phone.label(), ps, pe);
                }
            }
        }
        while (m < marks.size()) {
            b.mark(marks.get(m++).label());
        }
        for (EmotionSpan e : u.expressions()) {
            b.expression(
                    new EmotionSpan(
                            e.emotion(),
                            e.intensity(),
                            offset + Resampler.position(e.start(), from, to),
                            offset + Resampler.position(e.end(), from, to)));
        }
        for (VoiceSpan v : u.voices()) {
            b.voice(
                    v.between(
                            offset + Resampler.position(v.start(), from, to),
                            offset + Resampler.position(v.end(), from, to)));
        }
    }
}
