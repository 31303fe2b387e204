package org.mobiface.core.rig;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;

public class TargetBindingTest {
    /** A one-triangle model whose targets each move vertex 0 by +Z. */
    public static MorphMesh model(String... targets) {
        Mesh base =
                new Mesh(
                        new float[] {0, 0, 0, 1, 0, 0, 0, 1, 0},
                        new float[] {0, 0, 1, 0, 0, 1, 0, 0, 1},
                        new float[6],
                        List.of(new MeshPart("skin", "skin", new int[] {0, 1, 2})),
                        List.of(
                                new Material(
                                        "skin", new float[] {1, 1, 1, 1}, new float[3], 0, null)),
                        Collections.emptyList());
        MorphTarget[] ts = new MorphTarget[targets.length];
        for (int i = 0; i < targets.length; i++) {
            ts[i] = new MorphTarget(targets[i], new int[] {0}, new float[] {0, 0, 1}, new float[3]);
        }
        return new MorphMesh(base, Arrays.asList(ts), Collections.emptyList());
    }

    @Test
    void routesByNameAndListsWhatTheModelLacks() {
        TargetBinding b =
                new TargetBinding(
                        List.of("viseme1", "joy", "blink"), model("blink", "viseme1", "anger"));
        assertEquals(List.of("joy"), b.missing());
        float[] out = {9, 9, 9};
        b.apply(new float[] {0.25f, 0.5f, 1f}, out);
        assertArrayEquals(new float[] {1f, 0.25f, 0f}, out);
    }

    @Test
    void anArkitAvatarGetsEmotionsFromItsBlendShapesByTheFacsRecipe() {
        TargetBinding b =
                new TargetBinding(
                        List.of("joy", "blink"),
                        model(
                                "cheekSquintLeft",
                                "cheekSquintRight",
                                "mouthSmileLeft",
                                "mouthSmileRight",
                                "eyeBlinkLeft",
                                "eyeBlinkRight"));
        assertEquals(List.of(), b.missing());
        float[] out = new float[6];
        b.apply(new float[] {0.5f, 1f}, out);
        assertArrayEquals(new float[] {0.3f, 0.3f, 0.5f, 0.5f, 1f, 1f}, out, 1e-6f);
    }

    @Test
    void theWarningNamesTheMissingTargetsOnce() {
        MorphMesh m = model("viseme1", "anger");
        assertEquals(
                "the head has no morph target joy, blink; their weights are ignored",
                new TargetBinding(List.of("viseme1", "joy", "blink"), m).warning("the head"));
        assertEquals(
                "the head has no morph target joy; its weight is ignored",
                new TargetBinding(List.of("joy", "anger"), m).warning("the head"));
        assertEquals(null, new TargetBinding(List.of("viseme1"), m).warning("the head"));
    }
}
