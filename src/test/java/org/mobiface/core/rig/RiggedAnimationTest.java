package org.mobiface.core.rig;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.FaceAnimation;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.mesh.AllocationMeter;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.script.ScriptParser;
import org.mobiface.core.speech.ScriptedSynthesizer;
import org.mobiface.core.viseme.VisemeSets;

class RiggedAnimationTest {
    private static FaceAnimation animation() {
        ScriptedSynthesizer synth = new ScriptedSynthesizer();
        synth.allocate();
        return Performance.of(
                        synth.speak(
                                ScriptParser.parse("t", "<speech><joy>Hello there.</joy></speech>"),
                                null),
                        VisemeSets.builtin(VisemeSets.DEFAULT),
                        AnimationOptions.defaults())
                .animation();
    }

    /** TargetBindingTest's one-triangle model with the given targets, in that order. */
    private static MorphMesh model(List<String> targets) {
        return TargetBindingTest.model(targets.toArray(new String[0]));
    }

    @Test
    void evaluatesTheAnimationAndBindsItToTheModelsOwnOrder() {
        FaceAnimation anim = animation();
        List<String> reversed = new ArrayList<>(anim.targetNames());
        Collections.reverse(reversed);
        reversed.remove("blink"); // one role the model lacks
        RiggedAnimation rig = new RiggedAnimation(anim, model(reversed));
        assertEquals(reversed.size(), rig.targetCount());
        assertEquals(List.of("blink"), rig.missing());
        assertEquals(
                "the face model has no morph target blink; its weight is ignored",
                rig.warning("the face model"));
        float[] a = new float[anim.targetCount()];
        float[] m = new float[rig.targetCount()];
        for (int k = 0; k < 40; k++) {
            double t = Performance.frameTime(k, 30);
            anim.evaluate(t, a);
            rig.evaluate(t, m);
            for (int i = 0; i < m.length; i++) {
                float expected = Math.max(0f, Math.min(1f, a[anim.targetIndex(reversed.get(i))]));
                assertEquals(expected, m[i], 0f, reversed.get(i) + " at " + t);
            }
        }
    }

    @Test
    void anApplicationsOwnWeightsAreBoundTheSameWay() {
        List<String> roles = Arrays.asList("joy", "viseme1");
        RiggedAnimation rig =
                new RiggedAnimation(
                        roles,
                        (t, out) -> {
                            out[0] = (float) t;
                            out[1] = 0.25f;
                        },
                        model(List.of("viseme1", "joy")),
                        null);
        float[] m = new float[2];
        rig.evaluate(0.5, m);
        assertArrayEquals(new float[] {0.25f, 0.5f}, m);
    }

    @Test
    void evaluateAllocatesNothing() {
        FaceAnimation anim = animation();
        RiggedAnimation rig = new RiggedAnimation(anim, model(anim.targetNames()));
        float[] m = new float[rig.targetCount()];
        Runnable frames =
                () -> {
                    for (int k = 0; k < 6000; k++) {
                        rig.evaluate(k % 60 / 30.0, m);
                    }
                };
        frames.run(); // warm up
        long bytes = AllocationMeter.bytesAllocatedBy(frames);
        assertTrue(bytes < 1024, "allocated " + bytes + " bytes in 6000 frames");
    }
}
