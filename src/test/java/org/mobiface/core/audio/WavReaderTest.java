package org.mobiface.core.audio;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;

/** Every sample format the reader accepts decodes to the same 16-bit values; bad files refused. */
class WavReaderTest {
    /** Full scale, half, zero, minus half, minus full scale (as 16-bit values). */
    private static final short[] EXPECTED = {32767, 16384, 0, -16384, -32768};

    private static final double[] VALUES = {32767 / 32768.0, 0.5, 0, -0.5, -1};

    private static final WavReader.Limits LIMITS = new WavReader.Limits(60);

    static byte[] wav(int tag, int channels, int rate, int bits, byte[] data, boolean extensible) {
        int fmt = extensible ? 40 : 16;
        ByteBuffer b =
                ByteBuffer.allocate(28 + fmt + data.length + 8 + 8).order(ByteOrder.LITTLE_ENDIAN);
        b.put("RIFF".getBytes()).putInt(20 + fmt + data.length + 16).put("WAVE".getBytes());
        b.put("LIST".getBytes()).putInt(4).put("INFO".getBytes()); // a chunk to skip
        b.put("fmt ".getBytes()).putInt(fmt).putShort((short) (extensible ? 0xFFFE : tag));
        b.putShort((short) channels).putInt(rate).putInt(rate * channels * bits / 8);
        b.putShort((short) (channels * bits / 8)).putShort((short) bits);
        if (extensible) {
            b.putShort((short) 22).putShort((short) bits).putInt(0);
            b.putShort((short) tag).put(new byte[14]);
        }
        b.put("data".getBytes()).putInt(data.length).put(data);
        return java.util.Arrays.copyOf(b.array(), b.position());
    }

    private static byte[] encode(int tag, int bits, double[] values) {
        ByteBuffer b = ByteBuffer.allocate(values.length * bits / 8).order(ByteOrder.LITTLE_ENDIAN);
        for (double v : values) {
            if (tag == 3 && bits == 32) {
                b.putFloat((float) v);
            } else if (tag == 3) {
                b.putDouble(v);
            } else if (bits == 8) {
                b.put((byte) Math.max(0, Math.min(255, Math.round(v * 128 + 128))));
            } else if (bits == 16) {
                b.putShort((short) Math.max(-32768, Math.min(32767, Math.round(v * 32768))));
            } else if (bits == 24) {
                int s = (int) Math.max(-8388608, Math.min(8388607, Math.round(v * 8388608)));
                b.put((byte) s).put((byte) (s >> 8)).put((byte) (s >> 16));
            } else {
                b.putInt(
                        (int)
                                Math.max(
                                        Integer.MIN_VALUE,
                                        Math.min(Integer.MAX_VALUE, Math.round(v * 2147483648.0))));
            }
        }
        return b.array();
    }

    private static PcmRecording read(byte[] file, int channel) throws IOException {
        return WavReader.read(new ByteArrayInputStream(file), "t.wav", channel, LIMITS);
    }

    @Test
    void everyIntegerAndFloatFormatGivesTheSameSamples() throws IOException {
        int[][] formats = {{1, 16}, {1, 24}, {1, 32}, {3, 32}, {3, 64}};
        for (int[] f : formats) {
            for (boolean ext : new boolean[] {false, true}) {
                PcmRecording r =
                        read(
                                wav(f[0], 1, 44100, f[1], encode(f[0], f[1], VALUES), ext),
                                WavReader.MIX);
                assertArrayEquals(EXPECTED, r.samples(), f[0] + "/" + f[1] + " ext " + ext);
                assertEquals(44100, r.sampleRate());
                assertEquals("mono", r.channelChoice());
            }
        }
        // 8-bit unsigned has 8 bits of resolution: 127/128 is its full scale.
        PcmRecording r8 = read(wav(1, 1, 8000, 8, encode(1, 8, VALUES), false), WavReader.MIX);
        assertArrayEquals(new short[] {32512, 16384, 0, -16384, -32768}, r8.samples());
    }

    @Test
    void floatsOutsideTheRangeAreClipped() throws IOException {
        PcmRecording r =
                read(
                        wav(3, 1, 8000, 32, encode(3, 32, new double[] {2.5, -3}), false),
                        WavReader.MIX);
        assertArrayEquals(new short[] {32767, -32768}, r.samples());
    }

    @Test
    void channelsAreMixedOrOneIsChosen() throws IOException {
        // Frames (L, R): (0.5, -0.5), (0.5, 0.5).
        byte[] data = encode(1, 16, new double[] {0.5, -0.5, 0.5, 0.5});
        byte[] file = wav(1, 2, 16000, 16, data, false);
        PcmRecording mix = read(file, WavReader.MIX);
        assertArrayEquals(new short[] {0, 16384}, mix.samples());
        assertEquals("2 channels mixed down to mono", mix.channelChoice());
        PcmRecording right = read(file, 1);
        assertArrayEquals(new short[] {-16384, 16384}, right.samples());
        assertEquals("channel 2 of 2", right.channelChoice());
        InvalidInputException e = assertThrows(InvalidInputException.class, () -> read(file, 2));
        assertEquals(
                "t.wav: --channel: channel 3 asked for, but the file has 2 channels",
                e.getMessage());
    }

    @Test
    void anOpenEndedDataChunkIsReadToTheEnd() throws IOException {
        byte[] file = wav(1, 1, 16000, 16, encode(1, 16, VALUES), false);
        ByteBuffer.wrap(file).order(ByteOrder.LITTLE_ENDIAN).putInt(file.length - 10 - 4, -1);
        assertArrayEquals(EXPECTED, read(file, WavReader.MIX).samples());
    }

    @Test
    void badFilesAreOneLineNamingTheFile() {
        byte[] good = wav(1, 1, 16000, 16, encode(1, 16, VALUES), false);
        byte[] noFmt = "RIFF\0\0\0\0WAVEdata\0\0\0\0".getBytes();
        byte[] rate = wav(1, 1, 500, 16, new byte[4], false);
        byte[] bits = wav(1, 1, 16000, 12, new byte[4], false);
        byte[] rifx = good.clone();
        rifx[3] = 'X';
        String[][] cases = {
            {"t.wav: byte 0: not a WAV file (expected 'RIFF', found 'ID3?')"},
            {"t.wav: empty file, not a WAV file"},
            {"t.wav: byte 12: 'data' chunk before the 'fmt ' chunk"},
            {"t.wav: byte 32: sample rate 500 Hz; expected 1000 to 384000"},
            {"t.wav: byte 32: 12-bit integer samples; expected 8, 16, 24 or 32"},
            {"t.wav: byte 0: a RIFX file; only little-endian RIFF WAVE is read"},
            {"t.wav: the WAV file has no samples"},
        };
        byte[][] files = {
            {'I', 'D', '3', 4, 0},
            {},
            noFmt,
            rate,
            bits,
            rifx,
            wav(1, 1, 16000, 16, new byte[0], false),
        };
        for (int i = 0; i < files.length; i++) {
            byte[] f = files[i];
            InvalidInputException e =
                    assertThrows(InvalidInputException.class, () -> read(f, WavReader.MIX));
            assertEquals(cases[i][0], e.getMessage());
        }
    }

    @Test
    void tooLongIsRefusedFromTheHeaderAndWhileReading() {
        // The header says 61 s at 8 kHz; the file holds 4 bytes.
        byte[] f = wav(1, 1, 8000, 16, new byte[4], false);
        ByteBuffer.wrap(f).order(ByteOrder.LITTLE_ENDIAN).putInt(f.length - 8, 61 * 8000 * 2);
        InvalidInputException e =
                assertThrows(InvalidInputException.class, () -> read(f, WavReader.MIX));
        assertTrue(e.getMessage().startsWith("t.wav: more than 60 s of audio"), e.getMessage());
        // Open-ended data with 61 s really there.
        byte[] g = wav(1, 1, 8000, 16, new byte[61 * 8000 * 2], false);
        ByteBuffer.wrap(g).order(ByteOrder.LITTLE_ENDIAN).putInt(g.length - 61 * 8000 * 2 - 4, 0);
        e = assertThrows(InvalidInputException.class, () -> read(g, WavReader.MIX));
        assertTrue(e.getMessage().startsWith("t.wav: more than 60 s of audio"), e.getMessage());
    }
}
