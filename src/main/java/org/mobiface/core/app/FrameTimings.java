package org.mobiface.core.app;

import java.util.Locale;

/**
 * Where the time of a frame goes: weights, blend, upload, draw, read-back. The render loop and the
 * renderers add nanoseconds per stage; benchmarks and the HUD read the averages. Not thread-safe:
 * one render thread writes it.
 */
public final class FrameTimings {
    /** The stages of a frame, in order. */
    public enum Stage {
        WEIGHTS,
        BLEND,
        UPLOAD,
        DRAW,
        READBACK
    }

    private final long[] nanos = new long[Stage.values().length];
    private long frames;

    public void add(Stage stage, long elapsedNanos) {
        nanos[stage.ordinal()] += elapsedNanos;
    }

    public void frameDone() {
        frames++;
    }

    public long frames() {
        return frames;
    }

    /** Mean milliseconds per frame spent in a stage. */
    public double meanMillis(Stage stage) {
        return frames == 0 ? 0 : nanos[stage.ordinal()] / 1e6 / frames;
    }

    /** Mean milliseconds per frame over all stages. */
    public double meanTotalMillis() {
        long sum = 0;
        for (long n : nanos) {
            sum += n;
        }
        return frames == 0 ? 0 : sum / 1e6 / frames;
    }

    public void reset() {
        java.util.Arrays.fill(nanos, 0);
        frames = 0;
    }

    @Override
    public String toString() {
        StringBuilder sb = new StringBuilder();
        for (Stage s : Stage.values()) {
            sb.append(
                    String.format(
                            Locale.ROOT,
                            "%s %.3f ms, ",
                            s.name().toLowerCase(Locale.ROOT),
                            meanMillis(s)));
        }
        sb.append(
                String.format(
                        Locale.ROOT, "total %.3f ms over %d frames", meanTotalMillis(), frames));
        return sb.toString();
    }
}
