package org.mobiface.core.app;

/**
 * The part of an audio output line the player needs: javax.sound's SourceDataLine on a real device
 * (the desktop's {@code emulator.SpeechPlayer}), an Android AudioTrack, a fake one in tests.
 * Positions are in sample frames played so far, the clock DESIGN.md makes the master.
 */
public interface AudioLine {
    /** Writes 16-bit little-endian mono PCM; blocks while the line's buffer is full. */
    int write(byte[] data, int offset, int length);

    /** Starts or restarts playback from where it stopped. */
    void start();

    /** Stops playback, keeping the position and the buffered data. */
    void stop();

    /** Discards buffered data. */
    void flush();

    /** Sample frames really played since the line was opened. */
    long framePosition();

    void close();
}
