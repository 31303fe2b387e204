package org.mobiface.core.head;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Set;
import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.MorphMesh;

/**
 * Why the shipped levels lock the lips over the teeth ({@link HeadLevels#lipOverTeeth}), one of the
 * constraints whose price {@link ConstraintPrice} measures (docs/simplification.md, "What the
 * animation constraints cost"): made the same way without them, a tooth vertex comes out through
 * the skin in some pose at 304 or 193 triangles (at both, in the levels of 24 December 2026), where
 * with them none does. If a change to the simplifier makes the locks unnecessary, this fails, and
 * the locks, which cost 1.7 points of the worst pose at 193 (7.290 against 5.608 %), can go.
 */
class LipLocksTest {
    @Test
    void withoutTheLipLocksAToothComesThroughTheSkin() {
        MorphMesh master = DefaultHead.generate();
        StringBuilder unlocked = new StringBuilder();
        for (int n : new int[] {304, 193}) {
            MorphMesh shipped = teethOf(master, n, "shipped");
            assertEquals(Set.of(), ConstraintPrice.outside(shipped, "teeth"), n + ", locked");
            Set<Integer> out = ConstraintPrice.outside(teethOf(master, n, "no-lip-locks"), "teeth");
            if (!out.isEmpty()) {
                unlocked.append(n).append(": ").append(out).append(' ');
            }
        }
        assertTrue(unlocked.length() > 0, "no tooth leaves the skin without the lip locks");
    }

    private static MorphMesh teethOf(MorphMesh master, int n, String variant) {
        return HeadLevels.tuckEyes(ConstraintPrice.level(master, n, variant).mesh());
    }
}
