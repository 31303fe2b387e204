package org.mobiface.core.head;

import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.MorphAwareSimplifier;
import org.mobiface.core.mesh.MorphMesh;

/**
 * The levels {@code simplify --fit} makes ({@link HeadLevels#fitted}, eyes tucked) pass every
 * {@link LevelChecks} check, and are closer to the master than the unfitted ones at every level.
 * (Fitted both, target-blind in the neutral, target-blind is ahead of morph-aware at 922, 1.292
 * against 1.432 %: docs/simplification.md.)
 */
class HeadLevelsFitTest extends LevelChecks {
    @Override
    MorphAwareSimplifier.Result make(MorphMesh master, int n, boolean morphAware) {
        return HeadLevels.fitted(master, HeadLevels.simplify(master, n, morphAware), morphAware);
    }

    /*
     * Measured as simplify --report measures (reported: 20,000 samples, seed 1): unfitted →
     * fitted, 922 1.499 → 1.432 %, 552 2.151 → 1.784, 304 4.486 → 3.090, 193 7.290 → 5.695, 137
     * 7.492 → 5.978. (At worstPose's 4,000 samples both 922 levels measure 1.41 %, the teeth's
     * floor there.)
     */

    @Test
    void fittingLowersTheWorstPoseAtEveryLevel() {
        assertCloserThanCollapsed(true);
    }
}
