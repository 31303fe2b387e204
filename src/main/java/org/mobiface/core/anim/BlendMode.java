package org.mobiface.core.anim;

import java.util.Locale;
import org.mobiface.core.InvalidInputException;

/**
 * How viseme, emotion and blink weights are limited once each track is evaluated
 * (docs/animation.md, "Blend rules").
 *
 * <ul>
 *   <li>{@link #PAPER}: the paper's rule, every weight and the sum of all weights in [0,1]; when
 *       the sum exceeds 1 every weight is scaled by the same factor.
 *   <li>{@link #LAYERED}: speech over emotion, the default. Viseme weights sum to at most 1,
 *       emotion weights sum to at most 1 and are attenuated by half the speech drive, blink is
 *       independent.
 * </ul>
 *
 * <p>Immutable and thread-safe; {@link #apply} allocates nothing.
 */
public enum BlendMode {
    PAPER,
    LAYERED;

    /**
     * Share of the emotion removed where speech drives the mouth fully. Emotion targets move the
     * mouth too (joy widens it, surprise drops the jaw); on top of a full viseme they would double
     * the motion. Removing all of it would flatten the brows and eyes while talking, so half goes.
     */
    static final float SPEECH_ATTENUATION = 0.5f;

    /** The lower-case name used on the command line and in files. */
    public String cliName() {
        return name().toLowerCase(Locale.ROOT);
    }

    /**
     * The mode named {@code paper} or {@code layered} (case-insensitive).
     *
     * @throws InvalidInputException naming {@code --blend} for any other name
     */
    public static BlendMode fromName(String name) {
        if (name != null) {
            String n = name.trim();
            for (BlendMode m : values()) {
                if (m.cliName().equalsIgnoreCase(n)) {
                    return m;
                }
            }
        }
        throw InvalidInputException.inField(name, "--blend", "expected paper or layered");
    }

    /**
     * Limits the raw weights in place: {@code w[0..visemes)} visemes, then {@code emotions} emotion
     * weights, then the rest (blink). Every raw weight is already in [0,1] and the viseme sum at
     * most 1 (up to float rounding); the last step clamps each weight to [0,1] again so rounding
     * never leaks out.
     *
     * @param contact the share of the viseme weights the lip contacts hold ({@link
     *     VisemeTrack#evaluate}); under {@link #PAPER} that share is served before the others
     */
    void apply(float[] w, int visemes, int emotions, int count, float contact) {
        switch (this) {
            case PAPER -> {
                // All weights share one budget: scale them all alike, keeping their proportions,
                // except that a lip contact is a constraint, not a weight: the visemes keep the
                // contact share c of their own scale (factor f + (1 − f)·c, so at a full contact
                // they stay whole) and the other weights share what is left of the budget.
                double sum = 0;
                double speech = 0;
                for (int i = 0; i < count; i++) {
                    sum += w[i];
                    if (i < visemes) {
                        speech = sum;
                    }
                }
                if (sum > 1) {
                    // A millionth of headroom so float rounding cannot push the sum past 1.
                    double budget = 1 - 1e-6;
                    double f = budget / sum;
                    double fv = Math.min(f + (1 - f) * contact, speech > 0 ? budget / speech : 1);
                    double rest = sum - speech;
                    double fo = rest > 0 ? Math.max(0, budget - fv * speech) / rest : 0;
                    scale(w, 0, visemes, fv);
                    scale(w, visemes, count, fo);
                }
            }
            case LAYERED -> {
                double speech = 0;
                for (int i = 0; i < visemes; i++) {
                    speech += w[i];
                }
                if (speech > 1) {
                    scale(w, 0, visemes, 1 / speech);
                    speech = 1;
                }
                double emotion = 0;
                for (int i = visemes; i < visemes + emotions; i++) {
                    emotion += w[i];
                }
                double factor = (emotion > 1 ? 1 / emotion : 1) * (1 - SPEECH_ATTENUATION * speech);
                if (factor != 1) {
                    scale(w, visemes, visemes + emotions, factor);
                }
            }
        }
        for (int i = 0; i < count; i++) {
            float x = w[i];
            w[i] = x > 1f ? 1f : (x >= 0f ? x : 0f); // NaN-safe: NaN becomes 0
        }
    }

    private static void scale(float[] w, int from, int to, double factor) {
        for (int i = from; i < to; i++) {
            w[i] = (float) (w[i] * factor);
        }
    }
}
