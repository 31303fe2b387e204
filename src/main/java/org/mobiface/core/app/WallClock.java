package org.mobiface.core.app;

import java.util.function.LongSupplier;

/**
 * The wall clock as a pausable animation clock: used when there is no audio device. Thread-safe.
 */
public final class WallClock implements AnimationClock {
    private final LongSupplier nanos;
    private long startedAt;
    private long frozenNanos;
    private boolean running;

    public WallClock() {
        this(System::nanoTime);
    }

    /** A clock over another nanosecond source (tests step it by hand). */
    public WallClock(LongSupplier nanos) {
        this.nanos = nanos;
    }

    @Override
    public synchronized double seconds() {
        long elapsed = running ? nanos.getAsLong() - startedAt : frozenNanos;
        return elapsed / 1e9;
    }

    @Override
    public synchronized void start() {
        startedAt = nanos.getAsLong();
        frozenNanos = 0;
        running = true;
    }

    @Override
    public synchronized void pause() {
        if (running) {
            frozenNanos = nanos.getAsLong() - startedAt;
            running = false;
        }
    }

    @Override
    public synchronized void resume() {
        if (!running) {
            startedAt = nanos.getAsLong() - frozenNanos;
            running = true;
        }
    }

    @Override
    public synchronized boolean isRunning() {
        return running;
    }
}
