package org.mobiface.export;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.io.JsonStringEncoder;
import java.io.IOException;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.math.BigDecimal;
import java.math.RoundingMode;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.List;
import org.mobiface.core.anim.FaceAnimation;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.rig.TargetBinding;
import org.mobiface.core.speech.EmotionSpan;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.speech.VoiceSpan;

/**
 * Writes a {@link Performance} as mobiface's own timeline formats: the JSON of DESIGN.md and a TSV
 * of viseme cues. Rhubarb Lip Sync's formats are in {@link org.mobiface.export.rhubarb}.
 *
 * <p>Output is deterministic: times are seconds on the audio clock rounded to microseconds, weights
 * and mouth values rounded to 4 decimals, keys in a fixed order. Not thread-safe.
 */
public final class TimelineWriter {
    private static final JsonFactory JSON = new JsonFactory();
    // A frame's text around its numbers (see writeFrames).
    private static final char[] FRAME_START = "{\"time\":".toCharArray();
    private static final char[] WEIGHTS_KEY = ",\"weights\":".toCharArray();
    private static final char[] MOUTH_OPEN = ",\"mouth\":{\"open\":".toCharArray();
    private static final char[] MOUTH_WIDTH = ",\"width\":".toCharArray();

    private final FixedDecimal decimal = new FixedDecimal();

    private final Performance performance;
    private final int fps;
    private final MouthProbe mouth;
    private List<String> modelTargets; // null: frames keyed by the animation's own targets
    private TargetBinding binding;

    /**
     * @param mouth measures the mouth for the weights of a frame, or null to leave it out
     */
    public TimelineWriter(Performance performance, int fps, MouthProbe mouth) {
        if (fps <= 0) {
            throw new IllegalArgumentException("fps must be positive: " + fps);
        }
        this.performance = performance;
        this.fps = fps;
        this.mouth = mouth;
    }

    /**
     * Keys the frames' weights by a model's own target names (an avatar's {@code jawOpen}, {@code
     * viseme_aa}, VRM {@code aa}) instead of the animation's roles, through the binding a renderer
     * would use, so the timeline drives that avatar in another engine. {@code mouth} is still
     * measured from the animation's weights.
     */
    public TimelineWriter keyedBy(List<String> modelTargetNames, TargetBinding modelBinding) {
        if (modelTargetNames.size() != modelBinding.modelTargetCount()) {
            throw new IllegalArgumentException("names and binding disagree");
        }
        this.modelTargets = modelTargetNames;
        this.binding = modelBinding;
        return this;
    }

    /** Measures mouth opening and width (FAPU-normalised) of the face blended with weights. */
    public interface MouthProbe {
        /**
         * @param targetNames names of the weights, in order
         * @param weights one per target name
         * @param openWidth receives {open, width}
         */
        void measure(List<String> targetNames, float[] weights, double[] openWidth);
    }

    /**
     * The full timeline as JSON. Who spoke is recorded from the utterance's voice spans: {@code
     * engine} and {@code voice} (joined with {@code +} when a script switched voices) and {@code
     * voices[] {engine, voice, language, start, end}}; {@code voice} falls back to the argument for
     * an utterance that records none.
     */
    public void writeJson(OutputStream out, String voice) throws IOException {
        Utterance u = performance.utterance();
        int rate = u.sampleRate();
        // Through a Writer: the char-based generator copies raw text (each frame's weights) into
        // its buffer and the JDK's UTF-8 encoder converts it in bulk, where the byte-based one
        // encodes raw text char by char (a quarter of the rest of the pipeline). Same bytes.
        try (JsonGenerator g =
                JSON.createGenerator(new OutputStreamWriter(out, StandardCharsets.UTF_8))) {
            g.setPrettyPrinter(new LineJsonPrinter());
            g.writeStartObject();
            g.writeNumberField("sampleRate", rate);
            g.writeFieldName("duration");
            seconds(g, u.length(), rate);
            g.writeNumberField("fps", fps);
            g.writeStringField("visemeSet", performance.visemeSet().name());
            g.writeStringField("interpolation", performance.options().interpolation().cliName());
            g.writeStringField("blend", performance.options().blend().cliName());
            g.writeNumberField("seed", performance.options().seed());
            writeVoices(g, u, voice);
            g.writeNumberField("frameCount", performance.frameCount(fps));

            writeLabels(g, "words", "word", u.words(), rate);
            writeLabels(g, "phonemes", "phone", u.phones(), rate);
            writeLabels(g, "visemes", "viseme", performance.visemeCues(), rate);

            g.writeArrayFieldStart("expressions");
            for (EmotionSpan e : u.expressions()) {
                g.writeStartObject();
                g.writeStringField("emotion", e.emotion().targetName());
                g.writeFieldName("start");
                seconds(g, e.start(), rate);
                g.writeFieldName("end");
                seconds(g, e.end(), rate);
                g.writeFieldName("intensity");
                number(g, e.intensity(), 4);
                g.writeEndObject();
            }
            g.writeEndArray();

            g.writeArrayFieldStart("marks");
            for (TimedLabel m : u.marks()) {
                g.writeStartObject();
                g.writeStringField("name", m.label());
                g.writeFieldName("time");
                seconds(g, m.start(), rate);
                g.writeEndObject();
            }
            g.writeEndArray();

            writeFrames(g);
            g.writeEndObject();
        }
    }

    private void writeVoices(JsonGenerator g, Utterance u, String fallback) throws IOException {
        if (u.voices().isEmpty()) {
            if (fallback != null) {
                g.writeStringField("voice", fallback);
            }
            return;
        }
        java.util.Set<String> engines = new java.util.LinkedHashSet<>();
        java.util.Set<String> voices = new java.util.LinkedHashSet<>();
        for (VoiceSpan v : u.voices()) {
            engines.add(v.engine());
            voices.add(v.voice());
        }
        g.writeStringField("engine", String.join("+", engines));
        g.writeStringField("voice", String.join("+", voices));
        g.writeArrayFieldStart("voices");
        for (VoiceSpan v : u.voices()) {
            g.writeStartObject();
            g.writeStringField("engine", v.engine());
            g.writeStringField("voice", v.voice());
            g.writeStringField("language", v.language());
            g.writeFieldName("start");
            seconds(g, v.start(), u.sampleRate());
            g.writeFieldName("end");
            seconds(g, v.end(), u.sampleRate());
            g.writeEndObject();
        }
        g.writeEndArray();
    }

    private void writeFrames(JsonGenerator g) throws IOException {
        FaceAnimation anim = performance.animation();
        List<String> names = anim.targetNames();
        float[] w = new float[anim.targetCount()];
        float[] mw = binding == null ? w : new float[binding.modelTargetCount()];
        List<String> keys = binding == null ? names : modelTargets;
        // Each frame goes out as one raw value, the text the generator and LineJsonPrinter wrote
        // for an object inside the frames array ({"time":..,"weights":{"name":0.25,..},"mouth":
        // {"open":..,"width":..}}: names quoted as JSON strings, no spaces); the generator still
        // writes the array's separators and indentation around it. A generator call per weight
        // (entry separator, name, value separator, number, each through the pretty printer) was
        // most of a frame's cost after synthesis, and a dozen per frame for the rest of it were
        // another 15 % of the frames' time.
        char[][] keyNames = new char[mw.length][];
        char[][] keyZeros = new char[mw.length][];
        int capacity = 96; // the time, the braces and the mouth
        for (int i = 0; i < keyNames.length; i++) {
            // {"a":..,"b":..}: each key with the separator before it, the first with the brace;
            // and the same with the weight 0 after it, what most weights of a frame are.
            String quoted = new String(JsonStringEncoder.getInstance().quoteAsString(keys.get(i)));
            String key = (i == 0 ? "{" : ",") + '"' + quoted + "\":";
            keyNames[i] = key.toCharArray();
            keyZeros[i] = (key + '0').toCharArray();
            capacity += keyNames[i].length + 8;
        }
        Text frame = new Text(capacity);
        double[] openWidth = new double[2];
        int frames = performance.frameCount(fps);
        g.writeArrayFieldStart("frames");
        for (int k = 0; k < frames; k++) {
            double t = Performance.frameTime(k, fps);
            anim.evaluate(t, w);
            if (binding != null) {
                binding.apply(w, mw);
            }
            frame.length = 0;
            frame.add(FRAME_START, FRAME_START.length);
            frame.add(decimal.chars(), decimal.format(t, 6));
            frame.add(WEIGHTS_KEY, WEIGHTS_KEY.length);
            if (mw.length == 0) {
                frame.add('{');
            }
            for (int i = 0; i < mw.length; i++) {
                // Most weights of a frame are 0, written here as FixedDecimal writes ±0: going
                // through it for them, even with the zero test inside, made the frames 15 % slower.
                if (mw[i] == 0) {
                    frame.add(keyZeros[i], keyZeros[i].length);
                } else {
                    frame.add(keyNames[i], keyNames[i].length);
                    frame.add(decimal.chars(), decimal.format(mw[i], 4));
                }
            }
            frame.add('}');
            if (mouth != null) {
                mouth.measure(names, w, openWidth);
                frame.add(MOUTH_OPEN, MOUTH_OPEN.length);
                frame.add(decimal.chars(), decimal.format(openWidth[0], 4));
                frame.add(MOUTH_WIDTH, MOUTH_WIDTH.length);
                frame.add(decimal.chars(), decimal.format(openWidth[1], 4));
                frame.add('}');
            }
            frame.add('}');
            g.writeRawValue(frame.chars, 0, frame.length);
        }
        g.writeEndArray();
    }

    /** A growing char buffer for one frame's text. */
    private static final class Text {
        char[] chars;
        int length;

        Text(int capacity) {
            chars = new char[capacity];
        }

        void add(char c) {
            if (length == chars.length) {
                chars = Arrays.copyOf(chars, 2 * length);
            }
            chars[length++] = c;
        }

        void add(char[] text, int count) {
            if (length + count > chars.length) {
                chars = Arrays.copyOf(chars, 2 * (length + count));
            }
            System.arraycopy(text, 0, chars, length, count);
            length += count;
        }
    }

    /**
     * mobiface's own TSV: a {@code #} line saying what the file is (so nobody takes it for
     * Rhubarb's TSV), a header row, then one row per viseme cue: {@code start, end, viseme}.
     */
    public void writeTsv(OutputStream out) throws IOException {
        int rate = performance.utterance().sampleRate();
        Writer w = new OutputStreamWriter(out, StandardCharsets.UTF_8);
        w.write(
                "# mobiface viseme cues, set "
                        + performance.visemeSet()
                        + ": start and end in seconds on the audio clock, one row per cue"
                        + " (Rhubarb's TSV is --format rhubarb-tsv)\n");
        w.write("start\tend\tviseme\n");
        for (TimedLabel v : performance.visemeCues()) {
            w.write(
                    seconds(v.start(), rate).toPlainString()
                            + "\t"
                            + seconds(v.end(), rate).toPlainString()
                            + "\t"
                            + v.label()
                            + "\n");
        }
        w.flush();
    }

    /** {@code "array": [{"key": label, "start": .., "end": ..}, ..]}. */
    private void writeLabels(
            JsonGenerator g, String array, String key, List<TimedLabel> labels, int rate)
            throws IOException {
        g.writeArrayFieldStart(array);
        for (int i = 0; i < labels.size(); i++) {
            writeLabel(g, key, labels.get(i), rate);
        }
        g.writeEndArray();
    }

    /**
     * One element of {@link #writeLabels}: a method of its own, as a loop run once per timeline
     * stays in HotSpot's interpreter for about a hundred timelines, a method called per element is
     * compiled within the first.
     */
    private void writeLabel(JsonGenerator g, String key, TimedLabel t, int rate)
            throws IOException {
        g.writeStartObject();
        g.writeStringField(key, t.label());
        writeInterval(g, t, rate);
        g.writeEndObject();
    }

    private void writeInterval(JsonGenerator g, TimedLabel t, int rate) throws IOException {
        g.writeFieldName("start");
        seconds(g, t.start(), rate);
        g.writeFieldName("end");
        seconds(g, t.end(), rate);
    }

    private static BigDecimal seconds(long samples, int rate) {
        return BigDecimal.valueOf(samples)
                .divide(BigDecimal.valueOf(rate), 6, RoundingMode.HALF_EVEN)
                .stripTrailingZeros();
    }

    /** Seconds on the audio clock, rounded to microseconds (half-even), as a JSON number. */
    private void seconds(JsonGenerator g, long samples, int rate) throws IOException {
        int length = decimal.ratio(samples, rate, 6);
        g.writeNumber(decimal.chars(), 0, length);
    }

    /** {@code v} rounded half-even to {@code decimals} places, trailing zeros stripped. */
    private void number(JsonGenerator g, double v, int decimals) throws IOException {
        int length = decimal.format(v, decimals);
        g.writeNumber(decimal.chars(), 0, length);
    }
}
