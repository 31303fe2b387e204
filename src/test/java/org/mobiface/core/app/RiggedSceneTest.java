package org.mobiface.core.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.rig.TargetBindingTest;
import org.mobiface.core.viseme.VisemeSets;

class RiggedSceneTest {
    private static TalkingHeadMidlet head() {
        return new TalkingHeadMidlet(
                VisemeSets.builtin(VisemeSets.DEFAULT),
                AnimationOptions.defaults(),
                u -> new WallClock(() -> 0L),
                () -> 0L);
    }

    @Test
    void aLevelSwitchHappensOnTheNextFrameBeforeItsWeightsAndWarnsOnlyForTheFirstLevel() {
        TalkingHeadMidlet head = head();
        List<String> all = new ArrayList<>(head.targetNames());
        MorphMesh fine = TargetBindingTest.model(all.toArray(new String[0]));
        Collections.reverse(all);
        all.remove("blink");
        MorphMesh coarse = TargetBindingTest.model(all.toArray(new String[0]));
        List<String> events = new ArrayList<>();
        RiggedScene scene =
                new RiggedScene(
                        head,
                        Arrays.asList(fine, coarse),
                        1,
                        (level, model) -> events.add("level " + level),
                        warning -> events.add("warn " + warning));
        assertEquals(fine.targets().size(), scene.targetCount(), "fits the longest level");
        assertEquals(-1, scene.level());
        float[] w = new float[scene.targetCount()];
        scene.weightsAt(0, w);
        assertEquals(1, scene.level());
        assertEquals(
                List.of(
                        "level 1",
                        "warn the face model has no morph target blink; its weight is ignored"),
                events);
        scene.requestLevel(scene.wantedLevel() + 1); // wraps round to the finest
        assertEquals(1, scene.level(), "not before the next frame");
        scene.weightsAt(0, w);
        assertEquals(0, scene.level());
        assertEquals("level 0", events.get(events.size() - 1));
        assertEquals(3, events.size(), "no second warning");
    }

    @Test
    void refusesNoLevelsAndAStartOutsideThem() {
        MorphMesh m = TargetBindingTest.model("viseme1");
        assertThrows(
                IllegalArgumentException.class,
                () -> new RiggedScene(head(), List.of(), 0, (l, x) -> {}, w -> {}));
        assertThrows(
                IllegalArgumentException.class,
                () -> new RiggedScene(head(), List.of(m), 1, (l, x) -> {}, w -> {}));
    }
}
