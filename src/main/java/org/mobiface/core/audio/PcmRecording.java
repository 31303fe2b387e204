package org.mobiface.core.audio;

import java.util.Objects;

/**
 * A recording read from a file, reduced to what lip-sync needs: one channel of 16-bit PCM at the
 * file's own sample rate, and a sentence saying how the channel was obtained (the one channel, a
 * chosen channel, or all channels mixed down).
 *
 * <p>Immutable and thread-safe: {@link #samples()} returns a copy.
 */
public final class PcmRecording {
    private final String source;
    private final int sampleRate;
    private final short[] pcm;
    private final int fileChannels;
    private final String channelChoice;

    public PcmRecording(
            String source, int sampleRate, short[] pcm, int fileChannels, String channelChoice) {
        if (sampleRate <= 0) {
            throw new IllegalArgumentException("sample rate must be positive: " + sampleRate);
        }
        this.source = Objects.requireNonNull(source, "source");
        this.sampleRate = sampleRate;
        this.pcm = pcm.clone();
        this.fileChannels = fileChannels;
        this.channelChoice = Objects.requireNonNull(channelChoice, "channelChoice");
    }

    /** The file or stream name, for messages. */
    public String source() {
        return source;
    }

    public int sampleRate() {
        return sampleRate;
    }

    public int length() {
        return pcm.length;
    }

    public double durationSeconds() {
        return pcm.length / (double) sampleRate;
    }

    /** A copy of the mono samples. */
    public short[] samples() {
        return pcm.clone();
    }

    /** Channels in the file (before the choice or mix-down). */
    public int fileChannels() {
        return fileChannels;
    }

    /** E.g. {@code "mono"}, {@code "2 channels mixed down to mono"}, {@code "channel 2 of 2"}. */
    public String channelChoice() {
        return channelChoice;
    }

    /** The samples as floats in [-1, 1). */
    public float[] toFloat() {
        float[] f = new float[pcm.length];
        for (int i = 0; i < pcm.length; i++) {
            f[i] = pcm[i] / 32768f;
        }
        return f;
    }
}
