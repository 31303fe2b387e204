package org.mobiface.core.anim;

/**
 * Viseme target weights over time, one implementation per {@link InterpolationMode}. Every
 * implementation writes weights in [0,1] whose sum is at most 1 (the rest viseme takes the
 * remainder). Implementations are immutable and thread-safe and allocate nothing in {@link
 * #evaluate}.
 */
sealed interface VisemeTrack permits KeyframeVisemeTrack, CoarticulatedVisemeTrack {
    /**
     * Writes the weights of all viseme targets at {@code t} seconds into {@code out[0..count)} and
     * returns the <i>contact share</i> in [0,1]: how much of the mouth the b/m/p/em and f/v phones
     * hold at t (1 inside such a phone under the contact gates, the keyframe weight of contact
     * phones under linear). {@link FaceAnimation} gives that share of each emotion to its
     * lips-together variant.
     */
    float evaluate(double t, float[] out);
}
