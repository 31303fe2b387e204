package org.mobiface.core.rig;

import java.util.List;
import org.mobiface.core.anim.FaceAnimation;
import org.mobiface.core.mesh.MorphMesh;

/**
 * An animation bound to one model: the per-frame step every host shares. {@link #evaluate} asks the
 * animation for its role weights at time t ({@code viseme3}, {@code joy}, {@code blink}, ...) and
 * routes them through a {@link TargetBinding} into the model's own target weights, ready for a
 * blender or a renderer. The render command, the benchmarks, the emulator and an Android host all
 * draw frame k as {@code evaluate(k / fps, modelWeights)}; none of them binds by hand.
 *
 * <p>The source of role weights is usually a {@link FaceAnimation}; an application that overlays
 * something of its own (the talking head's emotion preview) passes its {@link Weights} instead.
 *
 * <p>{@link #evaluate} allocates nothing (the role weights go into a scratch array made here). Not
 * thread-safe because of that array: one instance per render thread.
 */
public final class RiggedAnimation {
    /** Role weights at a time, in the order of the role names given with it. */
    @FunctionalInterface
    public interface Weights {
        /** Writes the weights for {@code seconds} on the audio clock into {@code out}. */
        void evaluate(double seconds, float[] out);
    }

    private final Weights source;
    private final List<String> roles;
    private final TargetBinding binding;
    private final float[] roleWeights;

    /** The animation bound to the model by the model's own names or the built-in role tables. */
    public RiggedAnimation(FaceAnimation animation, MorphMesh model) {
        this(animation, model, null);
    }

    /**
     * @param mapping the user's role mapping file, or null
     */
    public RiggedAnimation(FaceAnimation animation, MorphMesh model, RoleMapping mapping) {
        this(animation.targetNames(), animation::evaluate, model, mapping);
    }

    /**
     * @param roles the names of the weights {@code source} writes, in its order
     * @param mapping the user's role mapping file, or null
     */
    public RiggedAnimation(
            List<String> roles, Weights source, MorphMesh model, RoleMapping mapping) {
        this.source = source;
        this.roles = roles;
        this.binding = new TargetBinding(roles, model, mapping);
        this.roleWeights = new float[roles.size()];
    }

    /** Number of model weights {@link #evaluate} writes: the model's target count. */
    public int targetCount() {
        return binding.modelTargetCount();
    }

    /** The animation's role names, the order its weights come in. */
    public List<String> roles() {
        return roles;
    }

    /**
     * Writes the model's target weights for time {@code seconds} into {@code modelWeights} (at
     * least {@link #targetCount()} long). Allocates nothing and checks no arguments.
     */
    public void evaluate(double seconds, float[] modelWeights) {
        source.evaluate(seconds, roleWeights);
        binding.apply(roleWeights, modelWeights);
    }

    /** Roles the model has no target or recipe for (their weights are ignored). */
    public List<String> missing() {
        return binding.missing();
    }

    /**
     * The binding's one-line warning naming the roles the model lacks, or null when all bind.
     *
     * @param modelName how to call the model in the message, e.g. {@code "the face model"}
     */
    public String warning(String modelName) {
        return binding.warning(modelName);
    }
}
