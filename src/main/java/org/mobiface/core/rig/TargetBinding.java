package org.mobiface.core.rig;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;

/**
 * Routes an animation's weights (named roles such as {@code viseme3}, {@code joy}, {@code blink},
 * in the animation's order) to a model's morph targets through the model's {@link TargetRoles}: our
 * own names map one to one, an ARKit or VRM avatar's targets by the recipes of the role tables (joy
 * = cheekSquint + mouthSmile, ...). Built once; {@link #apply} runs per frame and allocates
 * nothing. A model weight fed by several roles is their sum clamped to [0,1].
 *
 * <p>Immutable and thread-safe.
 */
public final class TargetBinding {
    private final int[] first; // per animation target: start in modelIndex/factor
    private final int[] modelIndex;
    private final float[] factor;
    private final int modelTargets;
    private final List<String> missing;

    public TargetBinding(List<String> animationTargets, MorphMesh model) {
        this(animationTargets, model, null);
    }

    /**
     * @param mapping the user's role mapping file, or null
     */
    public TargetBinding(List<String> animationTargets, MorphMesh model, RoleMapping mapping) {
        List<String> names = new ArrayList<>();
        for (MorphTarget t : model.targets()) {
            names.add(t.name());
        }
        TargetRoles roles = TargetRoles.resolve(names, mapping);
        this.modelTargets = names.size();
        this.first = new int[animationTargets.size() + 1];
        List<TargetRoles.WeightedTarget> all = new ArrayList<>();
        List<String> absent = new ArrayList<>();
        for (int i = 0; i < animationTargets.size(); i++) {
            first[i] = all.size();
            String role = animationTargets.get(i);
            if (roles.has(role)) {
                all.addAll(roles.ingredients(role));
            } else {
                absent.add(role);
            }
        }
        first[animationTargets.size()] = all.size();
        this.modelIndex = new int[all.size()];
        this.factor = new float[all.size()];
        for (int k = 0; k < all.size(); k++) {
            modelIndex[k] = all.get(k).target();
            factor[k] = all.get(k).weight();
        }
        this.missing = Collections.unmodifiableList(absent);
    }

    /** Animation targets the model has no target or recipe for. */
    public List<String> missing() {
        return missing;
    }

    /**
     * A one-line warning naming the animation targets the model lacks, or null when all bind.
     *
     * @param modelName how to call the model in the message, e.g. {@code "the face model"}
     */
    public String warning(String modelName) {
        if (missing.isEmpty()) {
            return null;
        }
        return modelName
                + " has no morph target "
                + String.join(", ", missing)
                + (missing.size() == 1 ? "; its weight is" : "; their weights are")
                + " ignored";
    }

    /** Number of model weights {@link #apply} writes. */
    public int modelTargetCount() {
        return modelTargets;
    }

    /** Writes the model's weights for the animation's. */
    public void apply(float[] animationWeights, float[] modelWeights) {
        java.util.Arrays.fill(modelWeights, 0, modelTargets, 0f);
        for (int i = 0; i + 1 < first.length; i++) {
            float w = animationWeights[i];
            if (w == 0f) {
                continue;
            }
            for (int k = first[i]; k < first[i + 1]; k++) {
                modelWeights[modelIndex[k]] += w * factor[k];
            }
        }
        for (int m = 0; m < modelTargets; m++) {
            float v = modelWeights[m];
            modelWeights[m] = v < 0f ? 0f : (v > 1f ? 1f : v);
        }
    }
}
