package org.mobiface.core.app;

import java.util.function.LongSupplier;
import org.mobiface.core.app.FrameTimings.Stage;

/**
 * The GameCanvas-style loop the host owns: each tick reads the animation time from the clock, has
 * the scene evaluate the weights for that time, has the renderer blend, upload, draw and flush,
 * then sleeps to stay under the profile's frame-rate cap. A tick that starts more than one frame
 * period late counts the frames it skipped as dropped; time still comes from the clock, so the lips
 * stay on the sound.
 *
 * <p>Runs on the thread that owns the GL context; not thread-safe except {@link #stop()}.
 */
public final class RenderLoop {
    /** What to draw at time t: the application side, which knows nothing of GL. */
    public interface Scene {
        int targetCount();

        /** Writes the morph-target weights for animation time t (seconds). */
        void weightsAt(double seconds, float[] out);
    }

    /** Blends, uploads and draws one frame for the weights; adds its stage times. */
    public interface FrameRenderer {
        void render(float[] weights, FrameTimings timings);
    }

    private final AnimationClock clock;
    private final Scene scene;
    private final FrameRenderer renderer;
    private final long periodNanos;
    private final LongSupplier nanos;
    private final Sleeper sleeper;
    private final float[] weights;
    private final FrameTimings timings = new FrameTimings();
    private long nextDeadline = Long.MIN_VALUE;
    private long dropped;
    private double lastTime;
    private volatile boolean stopped;

    /** Sleeps for a number of nanoseconds (tests replace it). */
    @FunctionalInterface
    public interface Sleeper {
        void sleepNanos(long n) throws InterruptedException;
    }

    public RenderLoop(AnimationClock clock, Scene scene, FrameRenderer renderer, int fpsCap) {
        this(
                clock,
                scene,
                renderer,
                fpsCap,
                System::nanoTime,
                n -> Thread.sleep(n / 1_000_000, (int) (n % 1_000_000)));
    }

    public RenderLoop(
            AnimationClock clock,
            Scene scene,
            FrameRenderer renderer,
            int fpsCap,
            LongSupplier nanos,
            Sleeper sleeper) {
        if (fpsCap <= 0) {
            throw new IllegalArgumentException("fps cap must be positive");
        }
        this.clock = clock;
        this.scene = scene;
        this.renderer = renderer;
        this.periodNanos = 1_000_000_000L / fpsCap;
        this.nanos = nanos;
        this.sleeper = sleeper;
        this.weights = new float[scene.targetCount()];
    }

    /** One frame: time, weights, render, then pacing. Returns the animation time drawn. */
    public double tick() throws InterruptedException {
        long now = nanos.getAsLong();
        if (nextDeadline == Long.MIN_VALUE) {
            nextDeadline = now;
        }
        long late = now - nextDeadline;
        if (late > periodNanos) {
            long missed = late / periodNanos;
            dropped += missed;
            nextDeadline += missed * periodNanos;
        }
        long t0 = nanos.getAsLong();
        double t = clock.seconds();
        scene.weightsAt(t, weights);
        timings.add(Stage.WEIGHTS, nanos.getAsLong() - t0);
        renderer.render(weights, timings);
        timings.frameDone();
        lastTime = t;
        nextDeadline += periodNanos;
        long wait = nextDeadline - nanos.getAsLong();
        if (wait > 0) {
            sleeper.sleepNanos(wait);
        }
        return t;
    }

    /** Ticks until {@link #stop()} or until {@code until} says so. */
    public void run(java.util.function.BooleanSupplier keepGoing) throws InterruptedException {
        while (!stopped && keepGoing.getAsBoolean()) {
            tick();
        }
    }

    public void stop() {
        stopped = true;
    }

    public long framesDrawn() {
        return timings.frames();
    }

    public long framesDropped() {
        return dropped;
    }

    public double lastTime() {
        return lastTime;
    }

    public FrameTimings timings() {
        return timings;
    }
}
