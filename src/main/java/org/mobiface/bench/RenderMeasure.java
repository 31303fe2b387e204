package org.mobiface.bench;

import java.awt.image.BufferedImage;
import java.lang.management.ManagementFactory;
import org.mobiface.core.anim.FaceAnimation;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.app.FrameTimings;
import org.mobiface.core.app.FrameTimings.Stage;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.FaceCamera;
import org.mobiface.core.render.Framing;
import org.mobiface.core.rig.RiggedAnimation;
import org.mobiface.emulator.DeviceProfile;
import org.mobiface.emulator.gl.BareMeshDraw;
import org.mobiface.emulator.gl.GlApi;
import org.mobiface.emulator.gl.OffscreenRenderer;

/**
 * {@code mobiface bench render}'s procedure for one device profile and GL path: the animation
 * cycled at 30 fps, bound to the model and rendered offscreen at the profile's screen size and
 * blend arithmetic, against a bare JOGL draw of the neutral mesh's VBO ({@link BareMeshDraw}) as
 * the baseline, through the loop's camera (the face framing) so both put the mesh on the same
 * pixels, both open at once. First untimed warm-up frames of each; then the timed pass, which
 * alternates blocks of {@value #BLOCK} loop frames with blocks of as many bare frames and sums each
 * side's blocks (the loop's and the bare draw's time per frame), so that a change in the machine's
 * load during the pass (other processes share the cores) falls on both sides of the ratio alike;
 * then a measuring pass of the loop that charges each stage ({@link FrameTimings}). Beside the wall
 * clock, each side's blocks are charged the process's CPU time (all threads, llvmpipe's rasteriser
 * threads included): the work a frame costs, which other processes on the machine disturb far less
 * than its wall time. Not thread-safe (GL).
 */
public final class RenderMeasure {
    /** One row of the table. */
    public static final class Result {
        /** Mean ms per frame of the timed pass. */
        public final double loopMillis;

        /** Mean ms per frame of the bare draw. */
        public final double bareMillis;

        /**
         * Mean ms of the process's CPU time (every thread: the render loop's, llvmpipe's rasteriser
         * threads') per frame of the timed pass; NaN where the JVM does not tell.
         */
        public final double loopCpuMillis;

        /** The same for the bare draw's frames. */
        public final double bareCpuMillis;

        /** The measuring pass's stage times. */
        public final FrameTimings timings;

        /** What the driver reported. */
        public final String glInfo;

        Result(
                double loopMillis,
                double bareMillis,
                double loopCpuMillis,
                double bareCpuMillis,
                FrameTimings timings,
                String glInfo) {
            this.loopMillis = loopMillis;
            this.bareMillis = bareMillis;
            this.loopCpuMillis = loopCpuMillis;
            this.bareCpuMillis = bareCpuMillis;
            this.timings = timings;
            this.glInfo = glInfo;
        }
    }

    /** Frames per block of the alternating timed pass. */
    static final int BLOCK = 10;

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
        long loopNanos = 0;
        long bareNanos = 0;
        long loopCpu = 0;
        long bareCpu = 0;
        String gl;
        FaceCamera camera = FaceCamera.of(model, Framing.FACE, 0.0);
        try (OffscreenRenderer r =
                        OffscreenRenderer.open(model, api, w, h, 0.0, fixed, Framing.FACE);
                BareMeshDraw bare = BareMeshDraw.open(model.base(), camera, api, w, h)) {
            gl = r.glInfo().toString();
            int next = frames(rig, modelWeights, r, image, animFrames, 0, warmup, null);
            for (int i = 0; i < warmup; i++) {
                bare.drawFrame();
            }
            for (int done = 0; done < frames; done += BLOCK) {
                int n = Math.min(BLOCK, frames - done);
                long c0 = processCpuNanos();
                long t0 = System.nanoTime();
                next = frames(rig, modelWeights, r, image, animFrames, next, n, null);
                long t1 = System.nanoTime();
                long c1 = processCpuNanos();
                for (int i = 0; i < n; i++) {
                    bare.drawFrame();
                }
                bareNanos += System.nanoTime() - t1;
                bareCpu += processCpuNanos() - c1;
                loopNanos += t1 - t0;
                loopCpu += c1 - c0;
            }
            frames(rig, modelWeights, r, image, animFrames, next, frames, timings);
        }
        double loopMs = loopNanos / 1e6 / frames;
        double bareMs = bareNanos / 1e6 / frames;
        boolean cpu = processCpuNanos() >= 0;
        return new Result(
                loopMs,
                bareMs,
                cpu ? loopCpu / 1e6 / frames : Double.NaN,
                cpu ? bareCpu / 1e6 / frames : Double.NaN,
                timings,
                gl);
    }

    /** CPU time of the whole process so far (all threads), or -1 where the JVM does not tell. */
    private static long processCpuNanos() {
        java.lang.management.OperatingSystemMXBean os =
                ManagementFactory.getOperatingSystemMXBean();
        return os instanceof com.sun.management.OperatingSystemMXBean sun
                ? sun.getProcessCpuTime()
                : -1;
    }

    /**
     * Draws n frames from animation frame {@code first} on (cycling); with timings (the measuring
     * mode) each stage is charged. Returns the animation frame after the last one drawn.
     */
    private static int frames(
            RiggedAnimation rig,
            float[] modelWeights,
            OffscreenRenderer renderer,
            BufferedImage image,
            int animFrames,
            int first,
            int n,
            FrameTimings timings) {
        for (int i = first; i < first + n; i++) {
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
        return (first + n) % animFrames;
    }
}
