package org.mobiface.core.anim;

import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.mobiface.core.script.Emotion;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;

/**
 * Morph-target weights w(t) of a speaking face: viseme tracks from the viseme keyframes, emotion
 * tracks from the utterance's emotion spans, and a blink track, limited by a {@link BlendMode}.
 * docs/animation.md describes the modes, the blend rules and the blink model with their numbers.
 *
 * <p>Targets, in order: the viseme set's targets as given, then {@code anger}, {@code disgust},
 * {@code joy}, {@code fear}, {@code surprise}, {@code sadness}, then {@code blink}. Time is the
 * audio clock in seconds from the first sample.
 *
 * <p>Immutable after {@link #build}. {@link #evaluate} is thread-safe as long as each thread passes
 * its own output array, and allocates nothing: tracks are parallel primitive arrays searched by
 * bisection, with no cursor state.
 */
public final class FaceAnimation {
    /** Name of the blink target, after the emotions. */
    public static final String BLINK_TARGET = "blink";

    /**
     * Suffix of an emotion's lips-together variant ({@code surpriseClosed}): the emotion without
     * the action units that part the lips or move the lower lip (docs/animation.md, "Lip contacts
     * under emotion"). During a lip contact the contact share of each emotion's weight moves to it.
     */
    public static final String CLOSED_SUFFIX = "Closed";

    private final List<String> targetNames;
    private final int visemeCount;
    private final int count;
    private final double duration;
    private final VisemeTrack visemes;
    private final EnvelopeTrack[] emotions;
    private final EnvelopeTrack blink;
    private final BlendMode blend;

    private FaceAnimation(
            List<String> targetNames,
            int visemeCount,
            double duration,
            VisemeTrack visemes,
            EnvelopeTrack[] emotions,
            EnvelopeTrack blink,
            BlendMode blend) {
        this.targetNames = targetNames;
        this.visemeCount = visemeCount;
        this.count = targetNames.size();
        this.duration = duration;
        this.visemes = visemes;
        this.emotions = emotions;
        this.blink = blink;
        this.blend = blend;
    }

    /**
     * The animation of {@code u}.
     *
     * @param visemeKeys one per phone of {@code u}, with the phone's interval, labelled with the
     *     morph target its viseme drives or {@link AnimationOptions#silenceTarget()}
     * @param visemeTargets the target names of the viseme set in order, without the silence target
     * @throws IllegalArgumentException if the keys do not line up with the phones or the target
     *     names repeat, contain the silence target or an emotion/blink name
     * @throws org.mobiface.core.InvalidInputException if a key names an unknown target
     */
    public static FaceAnimation build(
            Utterance u,
            List<TimedLabel> visemeKeys,
            List<String> visemeTargets,
            AnimationOptions o) {
        List<String> names = new ArrayList<>(visemeTargets.size() + EmotionRamps.DRIVEN.length + 1);
        Map<String, Integer> index = new HashMap<>();
        for (String t : visemeTargets) {
            if (t.equals(o.silenceTarget())) {
                throw new IllegalArgumentException(
                        "viseme targets contain the silence target '" + t + "'");
            }
            add(names, index, t);
        }
        Map<String, Integer> visemeIndex = new HashMap<>(index);
        for (Emotion e : EmotionRamps.DRIVEN) {
            add(names, index, e.targetName());
        }
        add(names, index, BLINK_TARGET);
        for (Emotion e : EmotionRamps.DRIVEN) {
            add(names, index, closedTarget(e.targetName()));
        }

        VisemeSegments segments = VisemeSegments.of(u, visemeKeys, visemeIndex, o.silenceTarget());
        int v = visemeTargets.size();
        VisemeTrack visemes =
                switch (o.interpolation()) {
                    case LINEAR -> new KeyframeVisemeTrack(segments, v, false);
                    case SMOOTH -> new KeyframeVisemeTrack(segments, v, true);
                    case COARTICULATED -> new CoarticulatedVisemeTrack(segments, v);
                };
        EnvelopeTrack[] emotions = new EnvelopeTrack[EmotionRamps.DRIVEN.length];
        for (int i = 0; i < emotions.length; i++) {
            emotions[i] =
                    EmotionRamps.track(u.expressions(), EmotionRamps.DRIVEN[i], u.sampleRate());
        }
        double duration = u.durationSeconds();
        EnvelopeTrack blink =
                o.blink() ? BlinkSchedule.track(o.seed(), duration) : EnvelopeTrack.ZERO;
        return new FaceAnimation(
                Collections.unmodifiableList(names),
                v,
                duration,
                visemes,
                emotions,
                blink,
                o.blend());
    }

    /**
     * The lips-together variant of an emotion target: {@code surprise} -> {@code surpriseClosed}.
     */
    public static String closedTarget(String emotionTarget) {
        return emotionTarget + CLOSED_SUFFIX;
    }

    private static void add(List<String> names, Map<String, Integer> index, String name) {
        if (index.put(name, names.size()) != null) {
            throw new IllegalArgumentException("target '" + name + "' appears twice");
        }
        names.add(name);
    }

    /**
     * The viseme targets, then the six emotions, then {@code blink}, then the six emotions'
     * lips-together variants ({@link #closedTarget}) in the same order.
     */
    public List<String> targetNames() {
        return targetNames;
    }

    public int targetCount() {
        return count;
    }

    /** Index of the named target in {@link #targetNames()}, or -1. */
    public int targetIndex(String name) {
        return targetNames.indexOf(name);
    }

    /** Length of the utterance's audio in seconds; {@link #evaluate} clamps time to it. */
    public double durationSeconds() {
        return duration;
    }

    /**
     * Writes the {@link #targetCount()} weights at {@code seconds} (clamped to [0, duration]; NaN
     * is 0) into {@code out[0..targetCount())}. Every weight is in [0,1]; the sums obey the {@link
     * BlendMode}. Allocates nothing and does not check its arguments.
     */
    public void evaluate(double seconds, float[] out) {
        evaluate(seconds, out, -1, 0f);
    }

    /**
     * As {@link #evaluate(double, float[])}, with one emotion raised over the script's (the
     * emulator's preview keys): after the blend rule, {@code overlayEmotion} (an index into {@link
     * #targetNames()}, one of the six emotions, or -1 for none) becomes at least {@code level} and
     * the other emotions give way by {@code 1 − level}, so the preview reads clearly even under
     * speech. Under {@link BlendMode#PAPER} the paper's rule is applied once more afterwards, so
     * the sum of all weights stays at most 1 with the preview too. Allocates nothing.
     */
    public void evaluate(double seconds, float[] out, int overlayEmotion, float level) {
        double t = seconds > 0 ? Math.min(seconds, duration) : 0;
        float contact = Math.min(1f, visemes.evaluate(t, out));
        int e0 = visemeCount;
        int n = emotions.length;
        for (int i = 0; i < n; i++) {
            out[e0 + i] = emotions[i].valueAt(t);
        }
        out[e0 + n] = blink.valueAt(t);
        blend.apply(out, visemeCount, n, e0 + n + 1, contact);
        if (overlayEmotion >= e0 && overlayEmotion < e0 + n && level > 0f) {
            float p = Math.min(1f, level);
            for (int i = e0; i < e0 + n; i++) {
                if (i != overlayEmotion) {
                    out[i] *= 1f - p;
                }
            }
            out[overlayEmotion] = Math.max(out[overlayEmotion], p);
            if (blend == BlendMode.PAPER) {
                blend.apply(out, visemeCount, n, e0 + n + 1, contact);
            }
        }
        // Speech owns the lips during a contact: the contact share of each emotion moves to its
        // lips-together variant, which keeps the brows, eyes and mouth corners. The two weights
        // add up to the emotion's, so every sum the blend mode bounds stays as it was.
        int closed = e0 + n + 1;
        for (int i = 0; i < n; i++) {
            float w = out[e0 + i];
            float c = contact * w;
            out[closed + i] = c;
            out[e0 + i] = w - c;
        }
    }
}
