package org.mobiface.speech.recorded;

import java.io.BufferedInputStream;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.audio.PcmRecording;
import org.mobiface.core.audio.WavReader;
import org.mobiface.export.VideoEncoder;

/**
 * Opens a recording for lip-sync: a WAV file is read by the core's {@link WavReader}; anything else
 * that ffmpeg can decode (FLAC, OGG/Vorbis/Opus, MP3, ...) is decoded by ffmpeg to 16-bit WAV on a
 * pipe, all channels kept so the channel choice is the same for every format.
 *
 * <p>Bounds: at most {@value #MAX_SECONDS} s of audio and {@value #MAX_FILE_BYTES} bytes of file.
 * Every failure the user can fix (no file, not audio, too long, no ffmpeg for a non-WAV file) is an
 * {@link InvalidInputException} with one line. Thread-safe (no state).
 */
public final class RecordingFiles {
    /** The longest recording accepted: half an hour, as for synthesised scripts. */
    public static final double MAX_SECONDS = 1800;

    /** The largest file accepted (a half-hour 48 kHz stereo 32-bit WAV is 691 MB). */
    public static final long MAX_FILE_BYTES = 1L << 30;

    private RecordingFiles() {}

    /**
     * @param channel 1-based channel to keep, or 0 to mix all channels down
     */
    public static PcmRecording read(Path file, int channel) throws IOException {
        String name = file.toString();
        if (Files.isDirectory(file)) {
            throw InvalidInputException.of(name, "is a folder, expected an audio file");
        }
        long size;
        try {
            size = Files.size(file);
        } catch (NoSuchFileException e) {
            throw InvalidInputException.of(name, "no such file");
        }
        if (size > MAX_FILE_BYTES) {
            throw InvalidInputException.of(
                    name,
                    "the file is "
                            + size
                            + " bytes, more than the "
                            + MAX_FILE_BYTES
                            + " accepted; split the recording");
        }
        WavReader.Limits limits = new WavReader.Limits(MAX_SECONDS);
        int index = channel <= 0 ? WavReader.MIX : channel - 1;
        byte[] head = new byte[4];
        int got;
        try (InputStream in = Files.newInputStream(file)) {
            got = in.readNBytes(head, 0, 4);
        }
        boolean riff =
                got == 4 && head[0] == 'R' && head[1] == 'I' && head[2] == 'F' && head[3] == 'F';
        if (riff || got < 4 || !looksDecodable(name)) {
            try (InputStream in = new BufferedInputStream(Files.newInputStream(file), 1 << 16)) {
                return WavReader.read(in, name, index, limits);
            }
        }
        return WavReader.read(new ByteArrayInputStream(decode(file, name)), name, index, limits);
    }

    /** Names ffmpeg is asked to decode; anything else must be WAV. */
    static boolean looksDecodable(String name) {
        String n = name.toLowerCase(Locale.ROOT);
        return n.endsWith(".flac")
                || n.endsWith(".ogg")
                || n.endsWith(".oga")
                || n.endsWith(".opus")
                || n.endsWith(".mp3")
                || n.endsWith(".m4a");
    }

    private static byte[] decode(Path file, String name) throws IOException {
        if (!VideoEncoder.available()) {
            throw InvalidInputException.of(
                    name,
                    "not a WAV file, and ffmpeg, which would decode it, is not installed"
                            + " (apt-get install ffmpeg, or convert it to WAV)");
        }
        List<String> cmd = new ArrayList<>();
        cmd.add(VideoEncoder.ffmpeg());
        cmd.add("-nostdin");
        cmd.add("-v");
        cmd.add("error");
        cmd.add("-i");
        cmd.add(file.toAbsolutePath().toString());
        cmd.add("-t");
        cmd.add(String.valueOf((long) MAX_SECONDS + 1));
        cmd.add("-vn");
        cmd.add("-acodec");
        cmd.add("pcm_s16le");
        cmd.add("-f");
        cmd.add("wav");
        cmd.add("-");
        Path err = Files.createTempFile("mobiface-ffmpeg", ".txt");
        try {
            Process p = new ProcessBuilder(cmd).redirectError(err.toFile()).start();
            p.getOutputStream().close();
            byte[] wav;
            try (InputStream out = p.getInputStream()) {
                wav = out.readNBytes((int) Math.min(Integer.MAX_VALUE - 8, 4 * MAX_FILE_BYTES / 4));
            }
            try {
                if (!p.waitFor(60, TimeUnit.SECONDS)) {
                    p.destroyForcibly();
                    throw InvalidInputException.of(name, "ffmpeg did not finish decoding it");
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                p.destroyForcibly();
                throw new IOException("interrupted while decoding " + name, e);
            }
            if (p.exitValue() != 0 || wav.length == 0) {
                String why = Files.readString(err).trim();
                int nl = why.lastIndexOf('\n');
                throw InvalidInputException.of(
                        name,
                        "not audio that ffmpeg can decode"
                                + (why.isEmpty() ? "" : " (" + why.substring(nl + 1) + ")"));
            }
            return wav;
        } finally {
            Files.deleteIfExists(err);
        }
    }
}
