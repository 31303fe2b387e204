package org.mobiface.core.app;

import java.util.function.LongSupplier;

/**
 * An audio line's play position as the listener hears it, from the position the line reports.
 *
 * <p>Lines report it badly in two ways, both measured on a real line by {@code RealSoundPathTest}
 * (BENCHMARKS.md, "A/V offset on a real audio line"):
 *
 * <ul>
 *   <li>At each start (the first, after a pause, after an underrun) some lines report a whole
 *       period as played at once and hold it while the first samples are heard: javax.sound's line
 *       through ALSA's PulseAudio plugin jumps to 0.1 s and stays there for about 90 ms, so lips on
 *       it lead the sound by up to 90 ms at the start of every utterance. Sound cannot be heard
 *       faster than real time, so this position advances at most {@link #SLACK} times the sample
 *       rate between two readings, and accrues nothing while the line is stopped.
 *   <li>Some lines report in blocks (a PulseAudio sink's, 50 ms on a null sink), so the position is
 *       a staircase under the sound. Between two reports this position runs on at the sample rate,
 *       for at most {@link #EXTRAPOLATION_NANOS} past the last report, so a line that stops
 *       reporting (an underrun) is not run past by more than one block.
 * </ul>
 *
 * It never goes back. Thread-safe: a feeder thread and the render thread both read it.
 */
public final class HeardPosition {
    /**
     * How much faster than real time the position may advance: a little, so that a device whose
     * sample clock runs slightly fast is followed instead of lagged behind.
     */
    public static final double SLACK = 1.02;

    /** Longest the position runs on past the line's last report: one 50 ms block. */
    static final long EXTRAPOLATION_NANOS = 50_000_000L;

    private final double framesPerNano;
    private final LongSupplier nanos;

    // Guarded by this.
    private double position = Double.NaN; // fractional: many short readings lose no frames
    private long lastReported = Long.MIN_VALUE;
    private long changedAt;
    private long at;
    private boolean running;

    /** A position for a line playing {@code sampleRate} frames per second, on System.nanoTime. */
    public HeardPosition(int sampleRate) {
        this(sampleRate, System::nanoTime);
    }

    /** As above, on another nanosecond clock (tests). */
    public HeardPosition(int sampleRate, LongSupplier nanos) {
        if (sampleRate <= 0) {
            throw new IllegalArgumentException("sample rate must be positive");
        }
        this.framesPerNano = sampleRate * SLACK / 1e9;
        this.nanos = nanos;
    }

    /** Playback starts (or restarts): real time counts from now. */
    public synchronized void started() {
        running = true;
        at = nanos.getAsLong();
    }

    /** Playback stops: no time accrues until {@link #started()}. */
    public synchronized void stopped() {
        running = false;
    }

    /**
     * The heard position for the line's reported one.
     *
     * @param reported the frames the line says it has played
     */
    public synchronized long of(long reported) {
        long now = nanos.getAsLong();
        if (Double.isNaN(position)) {
            position = reported; // the first reading: where the line is before anything played
        } else if (running) {
            if (reported != lastReported) {
                lastReported = reported;
                changedAt = now;
            }
            // Between two reports the sound goes on: a line that reports in blocks (PulseAudio
            // reports a null sink's 50 ms blocks) is read between its steps, for one step at most.
            double extrapolated =
                    reported
                            + Math.min(now - changedAt, EXTRAPOLATION_NANOS)
                                    * (framesPerNano / SLACK);
            double allowed = position + (now - at) * framesPerNano;
            position = Math.max(position, Math.min(extrapolated, allowed));
        } // stopped: what is heard stands still, whatever the line reports
        at = now;
        return (long) position;
    }
}
