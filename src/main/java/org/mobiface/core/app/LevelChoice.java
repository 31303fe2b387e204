package org.mobiface.core.app;

import java.util.List;
import org.mobiface.core.format.BinaryModelFormat;
import org.mobiface.core.mesh.MorphMesh;

/**
 * Which level of detail a device draws: the largest level whose triangles and memory both fit the
 * device's budgets (the paper's handset: the low levels). Memory is what the model costs loaded
 * ({@link BinaryModelFormat#memoryBytes}). The desktop's device profiles and an Android app's
 * budgets use the same rule. Stateless.
 */
public final class LevelChoice {
    private LevelChoice() {}

    /** Whether a model is within a device's triangle and memory budgets. */
    public static boolean fits(MorphMesh model, int triangleBudget, long memoryBudget) {
        return model.base().triangleCount() <= triangleBudget
                && BinaryModelFormat.memoryBytes(model) <= memoryBudget;
    }

    /**
     * @param finestFirst the levels, finest first
     * @return the index of the first (finest) level within both budgets, or -1 when none fits
     */
    public static int largestWithin(
            List<MorphMesh> finestFirst, int triangleBudget, long memoryBudget) {
        for (int k = 0; k < finestFirst.size(); k++) {
            if (fits(finestFirst.get(k), triangleBudget, memoryBudget)) {
                return k;
            }
        }
        return -1;
    }
}
