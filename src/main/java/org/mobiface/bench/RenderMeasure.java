package org.mobiface.bench;

import java.awt.image.BufferedImage;
import org.mobiface.core.anim.FaceAnimation;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.app.FrameTimings;
import org.mobiface.core.app.FrameTimings.Stage;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.Framing;
import org.mobiface.core.rig.RiggedAnimation;
import org.mobiface.emulator.DeviceProfile;
import org.mobiface.emulator.gl.BareMeshDraw;
import org.mobiface.emulator.gl.GlApi;
import org.mobiface.emulator.gl.OffscreenRenderer;

/**
 * {@code mobiface bench render}'s procedure for one device profile and GL path: the animation
 * cycled at 30 fps, bound to the model and rendered offscreen at the profile's screen size and
 * blend arithmetic; first untimed warm-up frames, then a pass timed as a whole (the loop's time per
 * frame), then a measuring pass that charges each stage ({@link FrameTimings}), then a bare JOGL
 * draw of the neutral mesh's VBO as the baseline of the same run. Not thread-safe (GL).
 */
public final class RenderMeasure {
    /** One row of the table. */
    public static final class Result {
        /** Mean ms per frame of the timed pass. */
        public final double loopMillis;

        /** Mean ms per frame of the bare draw. */
        public final double bareMillis;

        /** The measuring pass's stage times. */
        public final FrameTimings timings;

        /** What the driver reported. */
        public final String glInfo;

        Result(double loopMillis, double bareMillis, FrameTimings timings, String glInfo) {
            this.loopMillis = loopMillis;
            this.bareMillis = bareMillis;
            this.timings = timings;
            this.glInfo = glInfo;
        }
    }

    private RenderMeasure() {}

    /**
     * @param animFrames the animation's frame count at 30 fps; frames beyond it cycle
     */
    public static Result measure(
            DeviceProfile profile,
            GlApi api,
            MorphMesh model,
            FaceAnimation anim,
            int animFrames,
            int warmup,
            int frames) {
        boolean fixed = profile.blending() == DeviceProfile.Blending.FIXED;
        int w = profile.screenWidth();
        int h = profile.screenHeight();
        RiggedAnimation rig = new RiggedAnimation(anim, model);
        float[] modelWeights = new float[rig.targetCount()];
        BufferedImage image = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        FrameTimings timings = new FrameTimings();
        double loopMs;
        String gl;
        try (OffscreenRenderer r =
                OffscreenRenderer.open(model, api, w, h, 0.0, fixed, Framing.FACE)) {
            gl = r.glInfo().toString();
            frames(rig, modelWeights, r, image, animFrames, warmup, null);
            long t0 = System.nanoTime();
            frames(rig, modelWeights, r, image, animFrames, frames, null);
            loopMs = (System.nanoTime() - t0) / 1e6 / frames;
            frames(rig, modelWeights, r, image, animFrames, frames, timings);
        }
        double bareMs;
        try (BareMeshDraw bare = BareMeshDraw.open(model.base(), api, w, h)) {
            for (int i = 0; i < warmup; i++) {
                bare.drawFrame();
            }
            long t0 = System.nanoTime();
            for (int i = 0; i < frames; i++) {
                bare.drawFrame();
            }
            bareMs = (System.nanoTime() - t0) / 1e6 / frames;
        }
        return new Result(loopMs, bareMs, timings, gl);
    }

    /** Draws n frames; with timings (the measuring mode) each stage is charged. */
    private static void frames(
            RiggedAnimation rig,
            float[] modelWeights,
            OffscreenRenderer renderer,
            BufferedImage image,
            int animFrames,
            int n,
            FrameTimings timings) {
        for (int i = 0; i < n; i++) {
            long t0 = timings == null ? 0 : System.nanoTime();
            rig.evaluate(Performance.frameTime(i % animFrames, 30), modelWeights);
            if (timings != null) {
                timings.add(Stage.WEIGHTS, System.nanoTime() - t0);
            }
            renderer.render(modelWeights, image, timings);
            if (timings != null) {
                timings.frameDone();
            }
        }
    }
}
