package org.mobiface.export.gltf;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.List;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.rig.RiggedAnimation;
import org.mobiface.core.rig.RoleMapping;
import org.mobiface.core.speech.EmotionSpan;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;

/**
 * Samples a {@link Performance} into a {@link MorphAnimation} of one model's own targets: one key
 * per frame at {@code t = k / fps} (the frames of {@code mobiface timeline} and {@code render}),
 * the weights the renderer would blend at that frame. The animation's {@code extras} name the
 * speech WAV that goes beside the file (glTF has no ratified audio), and carry the words and
 * emotion spans for captions.
 *
 * <p>The per-frame step is the core's {@link RiggedAnimation} (evaluate, then bind to the model's
 * own targets), the same as render and the emulator use. Stateless, thread-safe.
 */
public final class PerformanceAnimation {
    private PerformanceAnimation() {}

    /**
     * @param name the animation's name (the script's)
     * @param audioUri the WAV's file name relative to the glTF, or null
     * @param warnings receives a line if the model lacks some of the animation's targets
     */
    public static MorphAnimation sample(
            Performance performance,
            MorphMesh model,
            int fps,
            String name,
            String audioUri,
            List<String> warnings) {
        return sample(performance, model, null, fps, name, audioUri, warnings);
    }

    /**
     * As {@link #sample(Performance, MorphMesh, int, String, String, List)}, with the user's role
     * mapping ({@code --roles}; null: the built-in tables only).
     */
    public static MorphAnimation sample(
            Performance performance,
            MorphMesh model,
            RoleMapping mapping,
            int fps,
            String name,
            String audioUri,
            List<String> warnings) {
        RiggedAnimation rigged = new RiggedAnimation(performance.animation(), model, mapping);
        String warning = rigged.warning("the model");
        if (warning != null) {
            warnings.add(warning);
        }
        int keys = Math.max(1, performance.frameCount(fps));
        int targets = rigged.targetCount();
        float[] times = new float[keys];
        float[] weights = new float[keys * targets];
        float[] modelWeights = new float[targets];
        for (int k = 0; k < keys; k++) {
            double t = Performance.frameTime(k, fps);
            rigged.evaluate(t, modelWeights);
            times[k] = (float) t;
            System.arraycopy(modelWeights, 0, weights, k * targets, targets);
        }
        return new MorphAnimation(
                name, times, weights, targets, extras(performance, fps, audioUri));
    }

    private static ObjectNode extras(Performance p, int fps, String audioUri) {
        Utterance u = p.utterance();
        int rate = u.sampleRate();
        ObjectNode e = JsonNodeFactory.instance.objectNode();
        if (audioUri != null) {
            e.putObject("audio")
                    .put("uri", audioUri)
                    .put("mimeType", "audio/wav")
                    .put("sampleRate", rate)
                    .put("duration", u.durationSeconds());
        }
        e.putObject("mobiface")
                .put("fps", fps)
                .put("visemeSet", p.visemeSet().toString())
                .put("interpolation", p.options().interpolation().cliName())
                .put("blend", p.options().blend().cliName())
                .put("seed", p.options().seed());
        ArrayNode words = e.putArray("words");
        for (TimedLabel w : u.words()) {
            words.addObject()
                    .put("word", w.label())
                    .put("start", w.startSeconds(rate))
                    .put("end", w.endSeconds(rate));
        }
        ArrayNode expressions = e.putArray("expressions");
        for (EmotionSpan s : u.expressions()) {
            expressions
                    .addObject()
                    .put("emotion", s.emotion().targetName())
                    .put("start", s.start() / (double) rate)
                    .put("end", s.end() / (double) rate)
                    .put("intensity", s.intensity());
        }
        return e;
    }
}
