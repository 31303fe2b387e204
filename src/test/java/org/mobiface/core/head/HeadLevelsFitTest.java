package org.mobiface.core.head;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.MorphAwareSimplifier;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.PoseDistances;

/**
 * The levels {@code simplify --fit} makes ({@link HeadLevels#fitted}, eyes tucked) pass every
 * {@link LevelChecks} check, and are closer to the master than the unfitted ones at every level.
 * (Fitted both, target-blind is ahead of morph-aware at 922: docs/simplification.md.)
 */
class HeadLevelsFitTest extends LevelChecks {
    @Override
    MorphAwareSimplifier.Result make(MorphMesh master, int n, boolean morphAware) {
        return HeadLevels.fitted(master, HeadLevels.simplify(master, n, morphAware));
    }

    /**
     * Measured as {@code simplify --report} measures (20,000 samples, seed 1): unfitted → fitted,
     * 922 1.499 → 1.432 %, 552 2.151 → 1.784, 304 4.486 → 3.090, 193 7.290 → 5.695, 137 7.492 →
     * 5.978. (At {@link #worstPose}'s 4,000 samples both 922 levels measure 1.41 %, the teeth's
     * floor there.)
     */
    private double reported(MorphMesh m) {
        return PoseDistances.worstHausdorff(PoseDistances.measure(master, m, 20000, 1));
    }

    @Test
    void fittingLowersTheWorstPoseAtEveryLevel() {
        for (int i = 0; i < HeadLevels.PAPER_LEVELS.length; i++) {
            int n = HeadLevels.PAPER_LEVELS[i];
            double fitted = reported(meshes.get(i));
            double plain =
                    reported(HeadLevels.tuckEyes(HeadLevels.simplify(master, n, true).mesh()));
            System.out.printf(
                    java.util.Locale.ROOT,
                    "HeadLevelsFitTest: %d triangles, worst-pose Hausdorff %.3f %% unfitted, %.3f %%"
                            + " fitted%n",
                    n,
                    plain,
                    fitted);
            assertTrue(fitted < plain, n + ": unfitted " + plain + " %, fitted " + fitted + " %");
        }
    }
}
