package org.mobiface.core.head;

import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.MorphAwareSimplifier;
import org.mobiface.core.mesh.MorphMesh;

/**
 * The levels {@code simplify} makes by default ({@link HeadLevels#simplify}: the collapses alone,
 * which the shipped levels start from; eyes tucked) pass every {@link LevelChecks} check, and their
 * morph-aware error beats the target-blind one.
 */
class HeadLevelsCollapseTest extends LevelChecks {
    @Override
    MorphAwareSimplifier.Result make(MorphMesh master, int n, boolean morphAware) {
        return HeadLevels.simplify(master, n, morphAware);
    }

    /**
     * The morph-aware error is lower than the target-blind one at the same count, at every level;
     * every level's figures are printed. (Until the lips-together and upper-face targets of issue 9
     * and the jaw-open lip locks, the target-blind run had the lower worst-pose Hausdorff at 193
     * and 137: docs/simplification.md.)
     */
    @Test
    void morphAwareBeatsTargetBlind() {
        assertMorphAwareAhead(this::worstPose);
    }
}
