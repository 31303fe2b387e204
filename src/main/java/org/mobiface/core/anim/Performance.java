package org.mobiface.core.anim;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.PhonemeToViseme;
import org.mobiface.core.viseme.VisemeSet;

/**
 * One spoken script, ready to animate: the utterance, its visemes in one set, and the animation
 * that turns them, with the emotions and blinks, into morph-target weights at any time. This is the
 * value the stages after speech share (timeline writers, the emulator, video export).
 *
 * <p>Immutable and thread-safe (evaluate the animation with one output array per thread).
 */
public final class Performance {
    private final Utterance utterance;
    private final VisemeSet visemeSet;
    private final AnimationOptions options;
    private final List<TimedLabel> visemeKeyframes;
    private final List<TimedLabel> visemeCues;
    private final FaceAnimation animation;

    private Performance(
            Utterance utterance,
            VisemeSet visemeSet,
            AnimationOptions options,
            List<TimedLabel> keyframes,
            List<TimedLabel> cues,
            FaceAnimation animation) {
        this.utterance = utterance;
        this.visemeSet = visemeSet;
        this.options = options;
        this.visemeKeyframes = keyframes;
        this.visemeCues = cues;
        this.animation = animation;
    }

    /**
     * Maps the utterance's phones to the set's visemes (a keyframe at each phone start, the paper's
     * rule) and builds the animation over the set's morph targets.
     */
    public static Performance of(Utterance utterance, VisemeSet set, AnimationOptions options) {
        List<TimedLabel> keyframes = PhonemeToViseme.keyframes(utterance, set);
        List<TimedLabel> targetKeys = new ArrayList<>(keyframes.size());
        for (int i = 0; i < keyframes.size(); i++) {
            targetKeys.add(targetKey(set, keyframes.get(i)));
        }
        List<String> targets = new ArrayList<>();
        for (String v : set.visemes()) {
            if (!v.equals(set.silence())) {
                String t = set.targetName(v);
                if (!targets.contains(t)) {
                    targets.add(t);
                }
            }
        }
        AnimationOptions opts =
                options.toBuilder().silenceTarget(set.targetName(set.silence())).build();
        FaceAnimation animation = FaceAnimation.build(utterance, targetKeys, targets, opts);
        return new Performance(
                utterance,
                set,
                opts,
                Collections.unmodifiableList(keyframes),
                PhonemeToViseme.cues(utterance.phones(), keyframes),
                animation);
    }

    /**
     * A keyframe relabelled with its viseme's target: a method of its own, as a loop run once per
     * utterance stays in the interpreter for about a hundred utterances (see VisemeSegments).
     */
    private static TimedLabel targetKey(VisemeSet set, TimedLabel k) {
        return new TimedLabel(set.targetName(k.label()), k.start(), k.end());
    }

    public Utterance utterance() {
        return utterance;
    }

    public VisemeSet visemeSet() {
        return visemeSet;
    }

    public AnimationOptions options() {
        return options;
    }

    /** One viseme per phone, at the phone's start and end (label: the viseme's name). */
    public List<TimedLabel> visemeKeyframes() {
        return visemeKeyframes;
    }

    /** Runs of phones with the same viseme merged (label: the viseme's name). */
    public List<TimedLabel> visemeCues() {
        return visemeCues;
    }

    public FaceAnimation animation() {
        return animation;
    }

    /** Frames of a video of the utterance at fps: {@code round(duration × fps)}. */
    public int frameCount(int fps) {
        return (int) Math.round(utterance.durationSeconds() * fps);
    }

    /** Time of frame k at fps, on the audio clock. */
    public static double frameTime(int k, int fps) {
        return k / (double) fps;
    }
}
