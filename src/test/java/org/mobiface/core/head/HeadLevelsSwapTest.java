package org.mobiface.core.head;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.MorphAwareSimplifier;
import org.mobiface.core.mesh.MorphMesh;

/**
 * The levels {@code simplify --swap} makes (the shipped levels with their quads' diagonals swapped
 * toward the master's surface, {@link MorphAwareSimplifier.Result#swap}; judged in every pose
 * morph-aware, in the neutral target-blind; eyes tucked) pass every {@link LevelChecks} check, and
 * are no farther from the master than the unswapped ones at any level.
 */
class HeadLevelsSwapTest extends LevelChecks {
    @Override
    MorphAwareSimplifier.Result make(MorphMesh master, int n, boolean morphAware) {
        return HeadLevels.simplify(master, n, morphAware).swap(master, morphAware);
    }

    /**
     * Measured as the report measures: unswapped → swapped, 922 1.499 → 1.410 %, 552 2.151 → 2.151,
     * 304 4.486 → 4.356, 193 7.290 → 6.742, 137 7.492 → 7.492.
     */
    @Test
    void swappingLowersTheWorstPoseOrKeepsIt() {
        double[][] d = reportedAgainstShipped();
        for (int i = 0; i < d.length; i++) {
            assertTrue(
                    d[i][1] <= d[i][0],
                    HeadLevels.PAPER_LEVELS[i] + ": " + d[i][0] + " %, swapped " + d[i][1]);
        }
        assertTrue(d[0][1] < d[0][0], "922 is lower: the nose's wing in disgust");
    }
}
