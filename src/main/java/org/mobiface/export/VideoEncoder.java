package org.mobiface.export;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * Encodes RGBA frames and a WAV into an MP4 (H.264 video, AAC audio) with ffmpeg from PATH. Frames
 * are piped raw to ffmpeg's stdin (no PNG round trip); the file appears under its name only once
 * ffmpeg has finished successfully. Not thread-safe: one thread writes the frames in order.
 */
public final class VideoEncoder implements AutoCloseable {
    private final Path target;
    private final Path tmp;
    private final Process process;
    private final OutputStream stdin;
    private final Thread drain;
    private final ByteArrayOutputStream log = new ByteArrayOutputStream();
    private final int frameBytes;
    private long frames;
    private boolean finished;

    /** The ffmpeg executable: {@code MOBIFACE_FFMPEG} or {@code ffmpeg} on the PATH. */
    public static String ffmpeg() {
        String env = System.getenv("MOBIFACE_FFMPEG");
        return env == null || env.isEmpty() ? "ffmpeg" : env;
    }

    /** True when ffmpeg can be started. */
    public static boolean available() {
        try {
            Process p =
                    new ProcessBuilder(ffmpeg(), "-version")
                            .redirectErrorStream(true)
                            .redirectOutput(ProcessBuilder.Redirect.DISCARD)
                            .start();
            return p.waitFor(20, TimeUnit.SECONDS) && p.exitValue() == 0;
        } catch (IOException e) {
            return false;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return false;
        }
    }

    /**
     * Starts ffmpeg.
     *
     * @param width even, as yuv420p needs
     * @param height even
     * @param wav the audio track
     */
    public VideoEncoder(Path mp4, int width, int height, int fps, Path wav) throws IOException {
        if (width % 2 != 0 || height % 2 != 0) {
            throw new IllegalArgumentException(
                    "H.264 in yuv420p needs even sizes: " + width + "x" + height);
        }
        this.target = mp4.toAbsolutePath();
        OutputPaths.checkFile(target);
        this.tmp = target.resolveSibling("." + target.getFileName() + ".tmp.mp4");
        this.frameBytes = width * height * 4;
        List<String> cmd = new ArrayList<>();
        cmd.add(ffmpeg());
        cmd.addAll(
                Arrays.asList(
                        "-y",
                        "-v",
                        "error",
                        "-f",
                        "rawvideo",
                        "-pix_fmt",
                        "rgba",
                        "-s",
                        width + "x" + height,
                        "-framerate",
                        Integer.toString(fps),
                        "-i",
                        "pipe:0",
                        "-i",
                        wav.toAbsolutePath().toString(),
                        "-map",
                        "0:v:0",
                        "-map",
                        "1:a:0",
                        "-c:v",
                        "libx264",
                        "-preset",
                        "veryfast",
                        "-crf",
                        "18",
                        "-pix_fmt",
                        "yuv420p",
                        "-c:a",
                        "aac",
                        "-b:a",
                        "96k",
                        "-movflags",
                        "+faststart",
                        "-f",
                        "mp4",
                        tmp.toString()));
        this.process = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        this.stdin = process.getOutputStream();
        InputStream out = process.getInputStream();
        this.drain = new Thread(() -> drain(out), "ffmpeg-log");
        drain.setDaemon(true);
        drain.start();
    }

    private void drain(InputStream out) {
        byte[] buf = new byte[4096];
        try {
            for (int n; (n = out.read(buf)) > 0; ) {
                synchronized (log) {
                    if (log.size() < 65536) {
                        log.write(buf, 0, n);
                    }
                }
            }
        } catch (IOException ignored) {
            // ffmpeg ended; its exit code tells.
        }
    }

    /** One frame, RGBA, rows from the top. */
    public void writeFrame(byte[] rgba) throws IOException {
        if (rgba.length != frameBytes) {
            throw new IllegalArgumentException(
                    "frame has " + rgba.length + " bytes, expected " + frameBytes);
        }
        try {
            stdin.write(rgba);
        } catch (IOException e) {
            throw new IOException("ffmpeg stopped reading frames: " + ffmpegLog(), e);
        }
        frames++;
    }

    public long framesWritten() {
        return frames;
    }

    /** Waits for ffmpeg and moves the MP4 into place. */
    public void finish() throws IOException {
        stdin.close();
        int rc;
        try {
            if (!process.waitFor(10, TimeUnit.MINUTES)) {
                process.destroyForcibly();
                throw new IOException("ffmpeg did not finish within 10 minutes");
            }
            drain.join(5000);
            rc = process.exitValue();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException("interrupted while ffmpeg was encoding", e);
        }
        if (rc != 0) {
            Files.deleteIfExists(tmp);
            throw new IOException("ffmpeg failed (exit " + rc + "): " + ffmpegLog());
        }
        try {
            AtomicFiles.moveOver(tmp, target);
        } finally {
            Files.deleteIfExists(tmp);
        }
        finished = true;
    }

    private String ffmpegLog() {
        synchronized (log) {
            return log.toString().trim().replace('\n', ' ');
        }
    }

    /** Stops ffmpeg and removes the partial file unless {@link #finish()} succeeded. */
    @Override
    public void close() throws IOException {
        if (!finished) {
            process.destroyForcibly();
            try {
                process.waitFor(10, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            Files.deleteIfExists(tmp);
        }
    }
}
