package org.mobiface.core.app;

/**
 * An audio line for tests on machines without a sound device: it accepts everything written and
 * "plays" only when the test advances it, and only while started, like a real line.
 */
final class FakeAudioLine implements AudioLine {
    private long written;
    private long played;
    private boolean started;
    private boolean closed;

    @Override
    public synchronized int write(byte[] data, int offset, int length) {
        written += length / 2;
        return length;
    }

    @Override
    public synchronized void start() {
        started = true;
    }

    @Override
    public synchronized void stop() {
        started = false;
    }

    @Override
    public synchronized void flush() {
        written = played;
    }

    /** The device plays up to n more frames if it is running. */
    synchronized void play(long n) {
        if (started) {
            played = Math.min(written, played + n);
        }
    }

    synchronized boolean isStarted() {
        return started;
    }

    synchronized long written() {
        return written;
    }

    @Override
    public synchronized long framePosition() {
        return played;
    }

    @Override
    public synchronized void close() {
        closed = true;
    }

    synchronized boolean isClosed() {
        return closed;
    }
}
