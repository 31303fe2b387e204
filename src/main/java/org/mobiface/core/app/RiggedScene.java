package org.mobiface.core.app;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.function.Consumer;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.rig.RiggedAnimation;
import org.mobiface.core.rig.RoleMapping;

/**
 * The render loop's scene for a host that draws a model: the talking head's weights bound to the
 * model at its current level of detail, so the loop's weights are the model's own. A host supplies
 * the levels and a renderer per level; it asks for another level from any thread (the emulator's L
 * key) and the switch happens on the render thread at the start of the next frame, before that
 * frame's weights, so that the weights and the renderer always belong to the same model.
 *
 * <p>Thread-safe as described: {@link #requestLevel} from any thread, the rest on the render
 * thread. {@link #weightsAt} allocates nothing except when it switches level.
 */
public final class RiggedScene implements RenderLoop.Scene {
    /**
     * Told on the render thread that the scene moves to another level; the host swaps renderers.
     */
    @FunctionalInterface
    public interface LevelChange {
        void toLevel(int level, MorphMesh model);
    }

    private final TalkingHeadMidlet head;
    private final List<MorphMesh> levels;
    private final LevelChange onChange;
    private final Consumer<String> warnings;
    private final int targetCount;
    private volatile int wanted;

    // Render thread only.
    private int level = -1;
    private RiggedAnimation rig;
    private volatile RoleMapping mapping;

    /**
     * @param levels the model at each level of detail, finest first (at least one)
     * @param startLevel the level of the first frame
     * @param onChange told before the first frame of every level, the first one included
     * @param warnings the binding's one-line warning (roles the model lacks), for the first level
     */
    public RiggedScene(
            TalkingHeadMidlet head,
            List<MorphMesh> levels,
            int startLevel,
            LevelChange onChange,
            Consumer<String> warnings) {
        if (levels.isEmpty()) {
            throw new IllegalArgumentException("no model");
        }
        if (startLevel < 0 || startLevel >= levels.size()) {
            throw new IllegalArgumentException("no level " + startLevel);
        }
        this.head = head;
        this.levels = Collections.unmodifiableList(new ArrayList<>(levels));
        this.onChange = onChange;
        this.warnings = warnings;
        this.wanted = startLevel;
        int n = 0;
        for (MorphMesh m : levels) {
            n = Math.max(n, m.targets().size());
        }
        this.targetCount = n; // the longest level's; a shorter one ignores the tail
    }

    /**
     * The user's role mapping ({@code --roles}), tried before the built-in tables for every level;
     * set before the first frame.
     */
    public void bindWith(RoleMapping roles) {
        this.mapping = roles;
    }

    /** The longest level's target count: the loop's weight array fits every level. */
    @Override
    public int targetCount() {
        return targetCount;
    }

    public int levelCount() {
        return levels.size();
    }

    /** Asks for a level (wrapping round); it is drawn from the next frame on. Any thread. */
    public void requestLevel(int wantedLevel) {
        wanted = Math.floorMod(wantedLevel, levels.size());
    }

    /** The level asked for last (the one drawn from the next frame on). */
    public int wantedLevel() {
        return wanted;
    }

    /** The level being drawn, -1 before the first frame. Render thread. */
    public int level() {
        return level;
    }

    /** Switches to the wanted level now if it is not the current one. Render thread. */
    public void applyLevel() {
        int w = wanted;
        if (w == level) {
            return;
        }
        MorphMesh model = levels.get(w);
        onChange.toLevel(w, model);
        rig = new RiggedAnimation(head.targetNames(), head::weightsAt, model, mapping);
        if (level < 0) {
            String warning = rig.warning("the face model");
            if (warning != null) {
                warnings.accept(warning);
            }
        }
        level = w;
    }

    /** The model's weights at {@code seconds}, after a level switch if one was asked for. */
    @Override
    public void weightsAt(double seconds, float[] out) {
        applyLevel();
        rig.evaluate(seconds, out);
    }
}
