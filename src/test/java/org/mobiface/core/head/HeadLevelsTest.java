package org.mobiface.core.head;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.MorphAwareSimplifier;
import org.mobiface.core.mesh.MorphMesh;

/**
 * The shipped levels ({@link HeadLevels#simplify}, eyes tucked) pass every {@link LevelChecks}
 * check, and their morph-aware error beats the target-blind one.
 */
class HeadLevelsTest extends LevelChecks {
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
        for (int i = 0; i < HeadLevels.PAPER_LEVELS.length; i++) {
            int n = HeadLevels.PAPER_LEVELS[i];
            double a = worstPose(meshes.get(i));
            double b = worstPose(HeadLevels.tuckEyes(make(master, n, false).mesh()));
            System.out.printf(
                    java.util.Locale.ROOT,
                    "HeadLevelsTest: %d triangles, worst-pose Hausdorff morph-aware %.3f %%,"
                            + " target-blind %.3f %% of the diagonal, blind/aware %.2f%n",
                    n,
                    a,
                    b,
                    b / a);
            assertTrue(a < b, n + ": morph-aware " + a + " % vs target-blind " + b + " %");
        }
    }
}
