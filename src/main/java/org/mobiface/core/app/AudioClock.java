package org.mobiface.core.app;

import org.mobiface.core.speech.Utterance;

/**
 * Plays an utterance on an {@link AudioLine} and is the animation clock while it does: {@link
 * #seconds()} is the line's frame position divided by the sample rate, so animation time is the
 * time of the sample being heard. After the last sample it keeps counting on the wall clock, so an
 * animation can finish its release ramps.
 *
 * <p>The host supplies the line: javax.sound's on the desktop ({@code emulator.SpeechPlayer}), an
 * {@code AudioTrack} on Android, a fake one in tests.
 *
 * <p>Pause stops the line (the sound and the position freeze); resume restarts it. Thread-safe: a
 * feeder thread writes the samples; any thread may pause, resume or read the time.
 */
public final class AudioClock implements AnimationClock {
    private final AudioLine line;
    private final int sampleRate;
    private final byte[] pcm;
    private final WallClock afterEnd = new WallClock();
    private final long startPosition;
    private volatile boolean running;
    private volatile boolean closed;
    private Thread feeder;

    /** Plays {@code utterance} on {@code line} once {@link #start()}ed. */
    public AudioClock(AudioLine line, Utterance utterance) {
        this.line = line;
        this.sampleRate = utterance.sampleRate();
        int n = utterance.length();
        this.pcm = new byte[n * 2];
        for (int i = 0; i < n; i++) {
            short s = utterance.sample(i);
            pcm[2 * i] = (byte) s;
            pcm[2 * i + 1] = (byte) (s >> 8);
        }
        this.startPosition = line.framePosition();
    }

    /** Samples in the utterance. */
    public long totalFrames() {
        return pcm.length / 2;
    }

    /** Sample frames played so far. */
    public long playedFrames() {
        return Math.min(totalFrames(), line.framePosition() - startPosition);
    }

    @Override
    public double seconds() {
        long played = playedFrames();
        if (played >= totalFrames() && afterEnd.isRunning()) {
            return totalFrames() / (double) sampleRate + afterEnd.seconds();
        }
        return played / (double) sampleRate;
    }

    @Override
    public synchronized void start() {
        if (feeder != null) {
            throw new IllegalStateException("already started");
        }
        running = true;
        line.start();
        feeder = new Thread(this::feed, "mobiface-audio");
        feeder.setDaemon(true);
        feeder.start();
    }

    private void feed() {
        int chunk = Math.max(512, sampleRate / 50 * 2);
        int off = 0;
        while (off < pcm.length && !closed) {
            if (!running) {
                synchronized (this) {
                    while (!running && !closed) {
                        try {
                            wait();
                        } catch (InterruptedException e) {
                            return;
                        }
                    }
                }
                continue;
            }
            int n = line.write(pcm, off, Math.min(chunk, pcm.length - off));
            off += n;
        }
        // Wait for the line to play out what it buffered, then keep time on the wall clock.
        while (!closed && playedFrames() < totalFrames()) {
            try {
                Thread.sleep(2);
            } catch (InterruptedException e) {
                return;
            }
        }
        synchronized (this) {
            if (!closed) {
                afterEnd.start();
                if (!running) {
                    afterEnd.pause();
                }
            }
        }
    }

    @Override
    public synchronized void pause() {
        if (running) {
            running = false;
            line.stop();
            afterEnd.pause();
        }
    }

    @Override
    public synchronized void resume() {
        if (!running && feeder != null && !closed) {
            running = true;
            line.start();
            afterEnd.resume();
            notifyAll();
        }
    }

    @Override
    public boolean isRunning() {
        return running;
    }

    /** True once every sample has been played. */
    public boolean finished() {
        return playedFrames() >= totalFrames();
    }

    @Override
    public synchronized void close() {
        if (!closed) {
            closed = true;
            running = false;
            notifyAll();
            line.stop();
            line.flush();
            line.close();
        }
    }
}
