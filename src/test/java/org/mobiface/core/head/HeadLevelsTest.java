package org.mobiface.core.head;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.MorphAwareSimplifier;
import org.mobiface.core.mesh.MorphMesh;

/**
 * The shipped levels ({@link HeadLevels#shipped}: the collapses, then their quads' diagonals
 * swapped toward the master's surface where the texture stays, as {@code simplify --swap} makes
 * them; judged in every pose morph-aware, in the neutral target-blind; eyes tucked) pass every
 * {@link LevelChecks} check, are no farther from the master than the collapses alone at any level,
 * and morph-aware is ahead of target-blind made the same way at every level, measured as the report
 * measures.
 */
class HeadLevelsTest extends LevelChecks {
    @Override
    MorphAwareSimplifier.Result make(MorphMesh master, int n, boolean morphAware) {
        return HeadLevels.shipped(master, n, morphAware);
    }

    /**
     * Blind ÷ aware, as the report measures (20,000 samples): 922 1.422 / 1.410 %, 552 2.567 /
     * 2.151, 304 4.722 / 4.356, 193 8.293 / 7.290, 137 8.302 / 7.492.
     */
    @Test
    void morphAwareBeatsTargetBlind() {
        assertMorphAwareAhead(this::reported);
    }

    /**
     * Measured as the report measures: collapsed → shipped, 922 1.499 → 1.410 %, 552 2.151 → 2.151,
     * 304 4.486 → 4.356, 193 7.290 → 7.290, 137 7.492 → 7.492.
     */
    @Test
    void swappingLowersTheWorstPoseOrKeepsIt() {
        double[][] d = assertCloserThanCollapsed(false);
        assertTrue(d[0][1] < d[0][0], "922 is lower: the nose's wing in disgust");
    }
}
