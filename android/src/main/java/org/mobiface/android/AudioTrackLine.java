package org.mobiface.android;

import android.media.AudioFormat;
import android.media.AudioManager;
import android.media.AudioTrack;
import org.mobiface.core.app.AudioLine;

/**
 * The Android twin of the desktop's javax.sound line: an {@link AudioTrack} in streaming mode,
 * 16-bit mono PCM at the utterance's rate. Its playback head is the master clock: {@link
 * #framePosition()} is {@code getPlaybackHeadPosition()}, the frames the hardware has really
 * played, which the core's speech player turns into animation seconds. {@link #stop()} pauses the
 * track (the head and the buffered samples stay), {@link #start()} plays on from there, {@link
 * #close()} releases it.
 *
 * <p>Thread-safe as AudioTrack is: the player's feeder thread writes while the UI thread pauses.
 */
public final class AudioTrackLine implements AudioLine {
    private final AudioTrack track;

    /** Opens a track for 16-bit mono PCM at the rate; the buffer holds about 100 ms. */
    public AudioTrackLine(int sampleRate) {
        this(openTrack(sampleRate));
    }

    /** A line over a track made elsewhere (tests). */
    AudioTrackLine(AudioTrack track) {
        this.track = track;
    }

    @SuppressWarnings("deprecation") // the stream-type constructor is the one API 26 and 35 share
    private static AudioTrack openTrack(int sampleRate) {
        int min =
                AudioTrack.getMinBufferSize(
                        sampleRate, AudioFormat.CHANNEL_OUT_MONO, AudioFormat.ENCODING_PCM_16BIT);
        int bytes = Math.max(Math.max(2048, min), sampleRate / 10 * 2);
        return new AudioTrack(
                AudioManager.STREAM_MUSIC,
                sampleRate,
                AudioFormat.CHANNEL_OUT_MONO,
                AudioFormat.ENCODING_PCM_16BIT,
                bytes,
                AudioTrack.MODE_STREAM);
    }

    /** The track (tests look at its state). */
    AudioTrack track() {
        return track;
    }

    @Override
    public int write(byte[] data, int offset, int length) {
        int n = track.write(data, offset, length);
        return Math.max(0, n); // an error code (track released) writes nothing
    }

    @Override
    public void start() {
        track.play();
    }

    @Override
    public void stop() {
        track.pause();
    }

    @Override
    public void flush() {
        track.flush();
    }

    @Override
    public long framePosition() {
        // An unsigned 32-bit count of frames (wraps after 74 h at 16 kHz).
        return track.getPlaybackHeadPosition() & 0xFFFFFFFFL;
    }

    @Override
    public void close() {
        track.release();
    }
}
