package org.mobiface.core.audio;

import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.util.Locale;
import org.mobiface.core.InvalidInputException;

/**
 * Reads a RIFF WAVE file into one channel of 16-bit PCM ({@link PcmRecording}).
 *
 * <p>Accepted: format tag 1 (integer PCM: 8-bit unsigned, 16-, 24- and 32-bit signed), 3 (IEEE
 * float, 32 or 64 bit) and 0xFFFE (WAVE_FORMAT_EXTENSIBLE with one of those sub-formats), any rate
 * from {@value #MIN_RATE} to {@value #MAX_RATE} Hz, 1 to {@value #MAX_CHANNELS} channels. Chunks
 * other than {@code fmt } and {@code data} are skipped. A {@code data} size of 0 or 0xFFFFFFFF, or
 * one running past the end (what a pipe writer such as ffmpeg leaves), means "up to the end of the
 * file". Several channels are mixed down (the mean, as Rhubarb Lip Sync does) unless one is chosen;
 * floats are clipped to [-1, 1] and every sample is rounded to 16 bits.
 *
 * <p>Bounded: at most {@link Limits#maxSeconds} of audio, checked from the header before anything
 * is decoded, and never more bytes read than that needs; everything wrong is an {@link
 * InvalidInputException} naming the file and, where there is one, the field or byte offset. Uses
 * only java.io, so it is part of the platform-neutral core. Thread-safe (no state).
 */
public final class WavReader {
    static final int MIN_RATE = 1000;
    static final int MAX_RATE = 384_000;
    static final int MAX_CHANNELS = 32;

    /** Mix all channels down to mono (the default). */
    public static final int MIX = -1;

    private WavReader() {}

    /** How much audio a reader accepts. */
    public static final class Limits {
        final double maxSeconds;

        public Limits(double maxSeconds) {
            if (!(maxSeconds > 0)) {
                throw new IllegalArgumentException("maxSeconds must be positive: " + maxSeconds);
            }
            this.maxSeconds = maxSeconds;
        }

        public double maxSeconds() {
            return maxSeconds;
        }
    }

    /**
     * @param name the file name for messages
     * @param channel a 0-based channel to keep, or {@link #MIX}
     */
    public static PcmRecording read(InputStream in, String name, int channel, Limits limits)
            throws IOException {
        Cursor c = new Cursor(in, name);
        String riff;
        try {
            riff = c.fourCC();
        } catch (EOFException e) {
            throw InvalidInputException.of(name, "empty file, not a WAV file");
        }
        if (!riff.equals("RIFF")) {
            throw InvalidInputException.inField(
                    name,
                    "byte 0",
                    riff.equals("RIFX") || riff.equals("RF64")
                            ? "a " + riff + " file; only little-endian RIFF WAVE is read"
                            : "not a WAV file (expected 'RIFF', found " + printable(riff) + ")");
        }
        c.u32();
        String wave = c.fourCC();
        if (!wave.equals("WAVE")) {
            throw InvalidInputException.inField(
                    name,
                    "byte 8",
                    "not a WAV file (expected 'WAVE', found " + printable(wave) + ")");
        }
        Format f = null;
        while (true) {
            long at = c.offset;
            String id;
            try {
                id = c.fourCC();
            } catch (EOFException e) {
                throw InvalidInputException.of(
                        name,
                        f == null
                                ? "WAV file without a 'fmt ' chunk"
                                : "WAV file without a 'data' chunk");
            }
            long size = c.u32();
            if (id.equals("fmt ")) {
                f = format(c, name, at, size);
            } else if (id.equals("data")) {
                if (f == null) {
                    throw InvalidInputException.inField(
                            name, "byte " + at, "'data' chunk before the 'fmt ' chunk");
                }
                return data(c, name, f, size, channel, limits);
            } else {
                c.skip(size + (size & 1));
            }
        }
    }

    private static final class Format {
        int tag;
        int channels;
        int rate;
        int bits;
        int blockAlign;
    }

    private static Format format(Cursor c, String name, long at, long size) throws IOException {
        if (size < 16 || size > 1 << 16) {
            throw InvalidInputException.inField(
                    name, "byte " + at, "'fmt ' chunk of " + size + " bytes (expected 16 to 40)");
        }
        Format f = new Format();
        f.tag = c.u16();
        f.channels = c.u16();
        long rate = c.u32();
        c.u32(); // byte rate: derived, not trusted
        f.blockAlign = c.u16();
        f.bits = c.u16();
        long rest = size - 16;
        if (f.tag == 0xFFFE) {
            if (rest < 24) {
                throw InvalidInputException.inField(
                        name, "byte " + (at + 8), "WAVE_FORMAT_EXTENSIBLE without its extension");
            }
            c.u16(); // cbSize
            c.u16(); // valid bits (the container size is what we decode)
            c.u32(); // channel mask
            f.tag = c.u16(); // the sub-format GUID starts with the format tag
            c.skip(14);
            rest -= 24;
        }
        c.skip(rest + (size & 1));
        String field = "byte " + (at + 8);
        if (f.tag != 1 && f.tag != 3) {
            throw InvalidInputException.inField(
                    name,
                    field,
                    "audio format "
                            + f.tag
                            + (f.tag == 2 || f.tag == 0x11
                                    ? " (ADPCM)"
                                    : f.tag == 0x55 ? " (MP3)" : "")
                            + "; expected PCM (1) or IEEE float (3)");
        }
        if (f.channels < 1 || f.channels > MAX_CHANNELS) {
            throw InvalidInputException.inField(
                    name, field, f.channels + " channels; expected 1 to " + MAX_CHANNELS);
        }
        if (rate < MIN_RATE || rate > MAX_RATE) {
            throw InvalidInputException.inField(
                    name,
                    field,
                    "sample rate " + rate + " Hz; expected " + MIN_RATE + " to " + MAX_RATE);
        }
        f.rate = (int) rate;
        boolean ok =
                f.tag == 1
                        ? f.bits == 8 || f.bits == 16 || f.bits == 24 || f.bits == 32
                        : f.bits == 32 || f.bits == 64;
        if (!ok) {
            throw InvalidInputException.inField(
                    name,
                    field,
                    f.bits
                            + "-bit "
                            + (f.tag == 1 ? "integer" : "float")
                            + " samples; expected "
                            + (f.tag == 1 ? "8, 16, 24 or 32" : "32 or 64"));
        }
        int frame = f.channels * f.bits / 8;
        if (f.blockAlign != frame) {
            throw InvalidInputException.inField(
                    name,
                    field,
                    "block align "
                            + f.blockAlign
                            + " does not match "
                            + f.channels
                            + " x "
                            + f.bits
                            + " bits");
        }
        return f;
    }

    private static PcmRecording data(
            Cursor c, String name, Format f, long size, int channel, Limits limits)
            throws IOException {
        if (channel != MIX && (channel < 0 || channel >= f.channels)) {
            throw InvalidInputException.inField(
                    name,
                    "--channel",
                    "channel "
                            + (channel + 1)
                            + " asked for, but the file has "
                            + f.channels
                            + (f.channels == 1 ? " channel" : " channels"));
        }
        long maxFrames = (long) Math.floor(limits.maxSeconds * f.rate);
        boolean toEnd = size == 0 || size == 0xFFFFFFFFL;
        long frames = toEnd ? maxFrames + 1 : size / f.blockAlign;
        if (!toEnd && frames > maxFrames) {
            throw tooLong(name, frames / (double) f.rate, limits);
        }
        int capacity = (int) Math.min(frames, 1 << 20);
        short[] out = new short[Math.max(capacity, 1)];
        int n = 0;
        byte[] buf = new byte[f.blockAlign * 4096];
        long remaining = frames;
        int bytesPerSample = f.bits / 8;
        while (remaining > 0) {
            int want = (int) Math.min(remaining, buf.length / f.blockAlign) * f.blockAlign;
            int got = c.readUpTo(buf, want);
            int whole = got / f.blockAlign;
            if (n + whole > maxFrames) {
                throw tooLong(name, (n + whole) / (double) f.rate, limits);
            }
            if (n + whole > out.length) {
                out =
                        java.util.Arrays.copyOf(
                                out,
                                (int) Math.min(Math.max(out.length * 2L, n + whole), maxFrames));
            }
            for (int k = 0; k < whole; k++) {
                int base = k * f.blockAlign;
                double v;
                if (channel == MIX) {
                    double sum = 0;
                    for (int ch = 0; ch < f.channels; ch++) {
                        sum += sample(buf, base + ch * bytesPerSample, f);
                    }
                    v = sum / f.channels;
                } else {
                    v = sample(buf, base + channel * bytesPerSample, f);
                }
                out[n++] = toShort(v);
            }
            remaining -= whole;
            if (got < want) {
                break; // end of file: a truncated or open-ended data chunk keeps what is there
            }
        }
        if (n == 0) {
            throw InvalidInputException.of(name, "the WAV file has no samples");
        }
        String choice =
                f.channels == 1
                        ? "mono"
                        : channel == MIX
                                ? f.channels + " channels mixed down to mono"
                                : "channel " + (channel + 1) + " of " + f.channels;
        return new PcmRecording(name, f.rate, java.util.Arrays.copyOf(out, n), f.channels, choice);
    }

    private static InvalidInputException tooLong(String name, double seconds, Limits limits) {
        return InvalidInputException.of(
                name,
                String.format(
                        Locale.ROOT,
                        "more than %.0f s of audio (%.0f s or more); split the recording",
                        limits.maxSeconds,
                        seconds));
    }

    /** One sample as a double in [-1, 1] (floats outside are clipped later). */
    private static double sample(byte[] b, int i, Format f) {
        if (f.tag == 3) {
            if (f.bits == 32) {
                int bits =
                        (b[i] & 0xFF)
                                | (b[i + 1] & 0xFF) << 8
                                | (b[i + 2] & 0xFF) << 16
                                | b[i + 3] << 24;
                float v = Float.intBitsToFloat(bits);
                return Float.isNaN(v) ? 0 : v;
            }
            long bits = 0;
            for (int k = 7; k >= 0; k--) {
                bits = bits << 8 | (b[i + k] & 0xFF);
            }
            double v = Double.longBitsToDouble(bits);
            return Double.isNaN(v) ? 0 : v;
        }
        switch (f.bits) {
            case 8:
                return ((b[i] & 0xFF) - 128) / 128.0;
            case 16:
                return (short) ((b[i] & 0xFF) | b[i + 1] << 8) / 32768.0;
            case 24:
                return ((b[i] & 0xFF) | (b[i + 1] & 0xFF) << 8 | b[i + 2] << 16) / 8388608.0;
            default:
                return ((b[i] & 0xFF)
                                | (b[i + 1] & 0xFF) << 8
                                | (b[i + 2] & 0xFF) << 16
                                | b[i + 3] << 24)
                        / 2147483648.0;
        }
    }

    private static short toShort(double v) {
        long s = Math.round(v * 32768.0);
        return (short) Math.max(-32768, Math.min(32767, s));
    }

    private static String printable(String fourCC) {
        StringBuilder sb = new StringBuilder("'");
        for (char ch : fourCC.toCharArray()) {
            sb.append(ch >= 32 && ch < 127 ? ch : '?');
        }
        return sb.append('\'').toString();
    }

    /** Little-endian reads with a byte offset for messages. */
    private static final class Cursor {
        final InputStream in;
        final String name;
        long offset;

        Cursor(InputStream in, String name) {
            this.in = in;
            this.name = name;
        }

        int u8() throws IOException {
            int b = in.read();
            if (b < 0) {
                throw new EOFException();
            }
            offset++;
            return b;
        }

        int u16() throws IOException {
            try {
                return u8() | u8() << 8;
            } catch (EOFException e) {
                throw truncated();
            }
        }

        long u32() throws IOException {
            try {
                return (u8() | (long) u8() << 8 | (long) u8() << 16 | (long) u8() << 24);
            } catch (EOFException e) {
                throw truncated();
            }
        }

        /** Four bytes as Latin-1 text; EOFException when the file ends before the first. */
        String fourCC() throws IOException {
            char[] ch = new char[4];
            ch[0] = (char) u8();
            try {
                for (int i = 1; i < 4; i++) {
                    ch[i] = (char) u8();
                }
            } catch (EOFException e) {
                throw truncated();
            }
            return new String(ch);
        }

        void skip(long n) throws IOException {
            long left = n;
            while (left > 0) {
                long s = in.skip(left);
                if (s <= 0) {
                    if (in.read() < 0) {
                        throw truncated();
                    }
                    s = 1;
                }
                left -= s;
            }
            offset += n;
        }

        /** Reads until {@code want} bytes or the end (a loop: Android 26 has no readNBytes). */
        int readUpTo(byte[] buf, int want) throws IOException {
            int n = 0;
            while (n < want) {
                int r = in.read(buf, n, want - n);
                if (r < 0) {
                    break;
                }
                n += r;
            }
            offset += n;
            return n;
        }

        InvalidInputException truncated() {
            return InvalidInputException.inField(
                    name, "byte " + offset, "the WAV file ends in the middle of its header");
        }
    }
}
