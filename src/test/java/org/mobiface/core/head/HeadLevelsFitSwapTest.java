package org.mobiface.core.head;

import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.MorphAwareSimplifier;
import org.mobiface.core.mesh.MorphMesh;

/**
 * The levels {@code simplify --fit --swap} makes (fitted, then their diagonals swapped, as the
 * command does; eyes tucked) pass every {@link LevelChecks} check, and morph-aware is ahead of
 * target-blind made the same way at every level, measured as the report measures.
 */
class HeadLevelsFitSwapTest extends LevelChecks {
    @Override
    MorphAwareSimplifier.Result make(MorphMesh master, int n, boolean morphAware) {
        return HeadLevels.fitted(master, HeadLevels.simplify(master, n, morphAware))
                .swap(master, morphAware);
    }

    @Test
    void morphAwareBeatsTargetBlind() {
        assertMorphAwareAhead(this::reported);
    }
}
