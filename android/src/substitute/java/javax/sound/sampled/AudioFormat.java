package javax.sound.sampled;

/**
 * The part of javax.sound.sampled's AudioFormat that FreeTTS's synthesis classes and the project's
 * FreeTTS adapter touch, supplied by the Android app because Android has no javax.sound: FreeTTS
 * builds one per utterance ({@code LPCResult}: sample rate, 16 bits, mono, signed, big-endian) and
 * hands it to the audio player, which reads it back. Linear PCM only; nothing here plays sound.
 * Compiled for Java 8 on its own (a javax.sound source cannot be compiled next to the JDK's
 * java.desktop module) and dexed into the APK only. Immutable.
 */
public class AudioFormat {
    /** The PCM encodings FreeTTS names. */
    public static class Encoding {
        public static final Encoding PCM_SIGNED = new Encoding("PCM_SIGNED");
        public static final Encoding PCM_UNSIGNED = new Encoding("PCM_UNSIGNED");

        private final String name;

        public Encoding(String name) {
            this.name = name;
        }

        @Override
        public String toString() {
            return name;
        }
    }

    protected Encoding encoding;
    protected float sampleRate;
    protected int sampleSizeInBits;
    protected int channels;
    protected int frameSize;
    protected float frameRate;
    protected boolean bigEndian;

    public AudioFormat(
            float sampleRate, int sampleSizeInBits, int channels, boolean signed, boolean bigEndian) {
        this.encoding = signed ? Encoding.PCM_SIGNED : Encoding.PCM_UNSIGNED;
        this.sampleRate = sampleRate;
        this.sampleSizeInBits = sampleSizeInBits;
        this.channels = channels;
        this.frameSize = (sampleSizeInBits + 7) / 8 * channels;
        this.frameRate = sampleRate;
        this.bigEndian = bigEndian;
    }

    public Encoding getEncoding() {
        return encoding;
    }

    public float getSampleRate() {
        return sampleRate;
    }

    public int getSampleSizeInBits() {
        return sampleSizeInBits;
    }

    public int getChannels() {
        return channels;
    }

    public int getFrameSize() {
        return frameSize;
    }

    public float getFrameRate() {
        return frameRate;
    }

    public boolean isBigEndian() {
        return bigEndian;
    }

    @Override
    public String toString() {
        return encoding
                + " "
                + sampleRate
                + " Hz, "
                + sampleSizeInBits
                + " bit, "
                + (channels == 1 ? "mono" : channels + " channels")
                + (bigEndian ? ", big-endian" : ", little-endian");
    }
}
