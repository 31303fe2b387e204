package org.mobiface.core.head;

import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.MorphAwareSimplifier;
import org.mobiface.core.mesh.MorphMesh;

/**
 * The levels {@code simplify --fit --swap} makes (fitted, then their diagonals swapped, as the
 * command does; eyes tucked) pass every {@link LevelChecks} check and are closer to the master than
 * the collapses alone at every level. (Target-blind made the same way, fitted in the neutral, is
 * ahead at 193, 5.344 against 5.695 %: docs/simplification.md, "Swapping, measured".)
 */
class HeadLevelsFitSwapTest extends LevelChecks {
    @Override
    MorphAwareSimplifier.Result make(MorphMesh master, int n, boolean morphAware) {
        return HeadLevels.fitted(master, HeadLevels.simplify(master, n, morphAware), morphAware)
                .swap(master, morphAware);
    }

    /**
     * Measured as the report measures: collapsed → fitted and swapped, 922 1.499 → 1.237 %, 552
     * 2.151 → 1.784, 304 4.486 → 3.095, 193 7.290 → 5.695, 137 7.492 → 5.978.
     */
    @Test
    void closerThanTheCollapsesAloneAtEveryLevel() {
        assertCloserThanCollapsed(true);
    }
}
