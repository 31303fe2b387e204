package org.mobiface.export;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.io.JsonStringEncoder;
import com.fasterxml.jackson.core.io.SerializedString;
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
    private static final SerializedString TIME = new SerializedString("time");
    private static final SerializedString WEIGHTS = new SerializedString("weights");
    private static final SerializedString MOUTH = new SerializedString("mouth");
    private static final SerializedString OPEN = new SerializedString("open");
    private static final SerializedString WIDTH = new SerializedString("width");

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

            g.writeArrayFieldStart("words");
            for (TimedLabel w : u.words()) {
                g.writeStartObject();
                g.writeStringField("word", w.label());
                writeInterval(g, w, rate);
                g.writeEndObject();
            }
            g.writeEndArray();

            g.writeArrayFieldStart("phonemes");
            for (TimedLabel p : u.phones()) {
                g.writeStartObject();
                g.writeStringField("phone", p.label());
                writeInterval(g, p, rate);
                g.writeEndObject();
            }
            g.writeEndArray();

            g.writeArrayFieldStart("visemes");
            for (TimedLabel v : performance.visemeCues()) {
                g.writeStartObject();
                g.writeStringField("viseme", v.label());
                writeInterval(g, v, rate);
                g.writeEndObject();
            }
            g.writeEndArray();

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
        // The weights object goes out as one raw value, the text the generator and LineJsonPrinter
        // write for an object inside a frame ({"name":0.25,...}: names quoted as JSON strings, no
        // spaces). A generator call per weight (entry separator, name, value separator, number,
        // each through the pretty printer) was most of a frame's cost after synthesis.
        char[][] keyNames = new char[mw.length][];
        int capacity = 2;
        for (int i = 0; i < keyNames.length; i++) {
            // {"a":..,"b":..}: each key with the separator before it, the first with the brace.
            String quoted = new String(JsonStringEncoder.getInstance().quoteAsString(keys.get(i)));
            keyNames[i] = ((i == 0 ? "{" : ",") + '"' + quoted + "\":").toCharArray();
            capacity += keyNames[i].length;
        }
        char[] weights = new char[capacity + 8 * mw.length];
        double[] openWidth = new double[2];
        int frames = performance.frameCount(fps);
        g.writeArrayFieldStart("frames");
        for (int k = 0; k < frames; k++) {
            double t = Performance.frameTime(k, fps);
            anim.evaluate(t, w);
            g.writeStartObject();
            g.writeFieldName(TIME);
            number(g, t, 6);
            g.writeFieldName(WEIGHTS);
            if (binding != null) {
                binding.apply(w, mw);
            }
            int length = 0;
            if (mw.length == 0) {
                weights[length++] = '{';
            }
            for (int i = 0; i < mw.length; i++) {
                // Most weights of a frame are 0, written here as FixedDecimal writes ±0: going
                // through it for them, even with the zero test inside, made the frames 15 % slower.
                int n = mw[i] == 0 ? 0 : decimal.format(mw[i], 4);
                char[] key = keyNames[i];
                if (weights.length < length + key.length + n + 2) {
                    weights = Arrays.copyOf(weights, 2 * (length + key.length + n + 2));
                }
                System.arraycopy(key, 0, weights, length, key.length);
                length += key.length;
                if (n == 0) {
                    weights[length++] = '0';
                } else {
                    char[] digits = decimal.chars();
                    for (int d = 0; d < n; d++) {
                        weights[length++] = digits[d];
                    }
                }
            }
            weights[length++] = '}';
            g.writeRawValue(weights, 0, length);
            if (mouth != null) {
                mouth.measure(names, w, openWidth);
                g.writeFieldName(MOUTH);
                g.writeStartObject();
                g.writeFieldName(OPEN);
                number(g, openWidth[0], 4);
                g.writeFieldName(WIDTH);
                number(g, openWidth[1], 4);
                g.writeEndObject();
            }
            g.writeEndObject();
        }
        g.writeEndArray();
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
