package org.mobiface.emulator;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.DataInputStream;
import java.io.File;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mobiface.cli.CliProcess;

/**
 * The real javax.sound path (docs/emulator.md): SpeechPlayer plays the paper's sample through a
 * real {@code SourceDataLine} into a PulseAudio null sink whose monitor is recorded
 * (../shared/AUDIO.md). The test starts its own daemon in its own runtime folder (its own socket,
 * state, home) and stops only that process. In the recording, after a warm-up marker, the
 * utterance's PCM comes back sample for sample, then silence for the pause in the middle, then the
 * rest sample for sample; and every reading of the animation clock during playback is within one
 * frame at 15 fps of the recorded audio position, and within one at 30 fps when the line did not
 * underrun (both on the child JVM's clock: the recording is read from pacat's pipe and time-stamped
 * as it arrives). Mean, median, 95th percentile and worst offset are printed and written to
 * target/real-sound-path.txt.
 *
 * <p>Every sample is exact: nothing is missed or repeated at any start of playback (the first, the
 * one after the pause, a restart after an underrun on a loaded machine). That needs the null sink
 * loaded with {@code norewinds=1}: by default PulseAudio's null sink renders 2 s blocks and rewinds
 * them when a stream starts, and its monitor, which has already captured the block, then misses or
 * repeats up to a few milliseconds (0 to 101 samples measured before). The search for each restart
 * still looks {@link #START_LOSS_LIMIT} samples either side, so a failure says how far off it was.
 *
 * <p>Clock readings are bracketed by two timestamps; a reading whose bracket exceeds {@link
 * RealSoundProbe#BRACKET_NANOS} (the thread was descheduled between them, so it belongs to no
 * single instant) is left out and counted.
 */
class RealSoundPathTest {
    @TempDir Path dir;

    @Test
    void theLinePlaysThePcmExactlyAndTheClockFollowsIt() throws Exception {
        Path run = Files.createDirectories(dir.resolve("run"));
        Files.setPosixFilePermissions(run, PosixFilePermissions.fromString("rwx------"));
        Path socket = run.resolve("native");
        Path out = Files.createDirectories(dir.resolve("out"));
        ProcessBuilder pb =
                new ProcessBuilder(
                                "pulseaudio",
                                "-n",
                                "--daemonize=no",
                                "--exit-idle-time=-1",
                                "--use-pid-file=no",
                                "--load=module-null-sink sink_name=nullsink rate="
                                        + RealSoundProbe.RATE
                                        + " format=s16le channels=1 norewinds=1",
                                "--load=module-native-protocol-unix auth-anonymous=1 socket="
                                        + socket)
                        .redirectErrorStream(true)
                        .redirectOutput(dir.resolve("pulseaudio.log").toFile())
                        .redirectInput(new File("/dev/null"));
        // Its own home, runtime and state folders: nothing shared with another daemon. As root it
        // warns that it is not meant for root (into its log, which is not checked).
        pb.environment().put("HOME", dir.toString());
        pb.environment().put("XDG_RUNTIME_DIR", run.toString());
        pb.environment().put("PULSE_RUNTIME_PATH", run.resolve("pulse").toString());
        pb.environment().put("PULSE_STATE_PATH", dir.resolve("state").toString());
        Process pulse = pb.start();
        try {
            for (int i = 0; i < 400 && !Files.exists(socket); i++) {
                assertTrue(pulse.isAlive(), "pulseaudio ended: " + log());
                Thread.sleep(50);
            }
            assertTrue(Files.exists(socket), "no pulseaudio socket: " + log());
            CliProcess p =
                    CliProcess.java(
                            RealSoundProbe.class,
                            List.of(),
                            Path.of("."),
                            Map.of(
                                    "PULSE_SERVER", "unix:" + socket,
                                    "HOME", dir.toString(),
                                    "XDG_RUNTIME_DIR", run.toString()),
                            300,
                            out.toString());
            assertEquals(0, p.exitCode, p.stderr);
        } finally {
            pulse.destroy();
            if (!pulse.waitFor(20, TimeUnit.SECONDS)) {
                pulse.destroyForcibly();
            }
        }
        check(out);
    }

    private String log() throws IOException {
        return Files.readString(dir.resolve("pulseaudio.log"));
    }

    private static short[] samples(Path f) throws IOException {
        ByteBuffer b = ByteBuffer.wrap(Files.readAllBytes(f)).order(ByteOrder.LITTLE_ENDIAN);
        short[] s = new short[b.remaining() / 2];
        b.asShortBuffer().get(s);
        return s;
    }

    private static boolean matches(short[] a, int at, short[] b, int from, int n) {
        if (at < 0 || at + n > a.length || from + n > b.length) {
            return false;
        }
        for (int i = 0; i < n; i++) {
            if (a[at + i] != b[from + i]) {
                return false;
            }
        }
        return true;
    }

    /** How far either side of a restart the walk looks for where the utterance goes on (8 ms). */
    static final int START_LOSS_LIMIT = 128;

    private static void check(Path out) throws IOException {
        short[] pcm = samples(out.resolve("utterance.raw"));
        short[] rec = samples(out.resolve("recording.raw"));
        // The warm-up marker: a +-8000 square wave; the utterance comes after its last sample.
        // (A loaded machine may lose the marker itself: it only warms the sink up; the utterance
        // is found by its own samples.)
        int markerEnd = -1;
        for (int i = 0; i < rec.length; i++) {
            if (rec[i] == 8000 || rec[i] == -8000) {
                markerEnd = i;
            }
        }
        int f = 0;
        while (pcm[f] == 0) {
            f++;
        }
        int probe = 256;
        // Where the utterance starts in the recording, and how much of its start is missing.
        int first = nonZeroFrom(rec, markerEnd + 1);
        int s = find(rec, first, pcm, f, START_LOSS_LIMIT + probe, probe);
        assertTrue(s >= 0, "the utterance's start is in the recording (within 8 ms of its start)");
        int startLoss = s - f;
        // Walk the recording: runs of exact samples, each followed by silence and a restart (the
        // pause, and any underrun a loaded machine causes) that must miss and repeat nothing.
        List<int[]> runs = new ArrayList<>(); // {recording index, pcm index, length}
        int pi = s;
        int ri = first;
        int lost = startLoss;
        int repeated = 0;
        int longestSilence = 0;
        while (true) {
            int r = ri;
            int q = pi;
            while (q < pcm.length && r < rec.length && rec[r] == pcm[q]) {
                q++;
                r++;
            }
            runs.add(new int[] {ri, pi, q - pi});
            if (q >= pcm.length) {
                break;
            }
            assertTrue(r < rec.length, "the recording ends at sample " + q + " of " + pcm.length);
            int resume = nonZeroFrom(rec, r);
            int next =
                    find(
                            rec,
                            resume,
                            pcm,
                            Math.max(0, q - START_LOSS_LIMIT),
                            2 * START_LOSS_LIMIT + 1,
                            probe);
            assertTrue(
                    next >= 0,
                    "after sample "
                            + q
                            + " the playback does not go on within 8 ms: "
                            + runs.size());
            // Zero samples of the utterance at the resume point look like the pause's silence.
            while (next > q && pcm[q] == 0) {
                q++;
            }
            lost += Math.max(0, next - q);
            repeated += Math.max(0, q - next);
            longestSilence = Math.max(longestSilence, resume - r);
            pi = next;
            ri = resume;
        }
        assertTrue(runs.size() >= 2, "the pause shows as silence between two runs: " + runs.size());
        assertTrue(longestSilence >= RealSoundProbe.RATE / 10, "a pause's worth of silence");
        // The clock against the recorded position.
        List<long[]> arrivals = pairs(out.resolve("arrivals.bin"));
        List<long[]> clock = pairs(out.resolve("clock.bin"));
        int unbracketed = Integer.parseInt(Files.readString(out.resolve("unbracketed.txt")).trim());
        double sum = 0;
        double worst = 0;
        int n = 0;
        List<Double> absolute = new ArrayList<>();
        for (long[] c : clock) {
            double seconds = Double.longBitsToDouble(c[1]);
            double at = recordedFrames(arrivals, c[0]);
            double heard = -1;
            for (int[] run : runs) {
                // Inside a run, away from its ends (the clock stops or starts before the monitor).
                double margin = RealSoundProbe.RATE / 20.0;
                if (at >= run[0] + (run[0] == first ? 0 : margin)
                        && at < run[0] + run[2] - margin) {
                    heard = run[1] + (at - run[0]);
                }
            }
            if (heard <= s || heard >= pcm.length) {
                continue;
            }
            double offset = seconds - heard / RealSoundProbe.RATE;
            sum += offset;
            worst = Math.max(worst, Math.abs(offset));
            absolute.add(Math.abs(offset));
            n++;
        }
        absolute.sort(null);
        double median = absolute.get(absolute.size() / 2);
        double p95 = absolute.get((int) (absolute.size() * 0.95));
        assertTrue(n > 100, "clock readings during playback: " + n);
        String figures =
                String.format(
                        Locale.ROOT,
                        "A/V offset (clock - recorded position) over %d readings: mean %.1f ms,"
                                + " median |offset| %.1f ms, 95th percentile %.1f ms, worst %.1f ms;"
                                + " %d runs of exact samples (1 pause, %d other"
                                + " restarts), %d samples missing and %d repeated at their starts;"
                                + " %d readings left out (bracket over 1 ms)",
                        n,
                        sum / n * 1000,
                        median * 1000,
                        p95 * 1000,
                        worst * 1000,
                        runs.size(),
                        runs.size() - 2,
                        lost,
                        repeated,
                        unbracketed);
        System.out.println("RealSoundPathTest: " + figures);
        Files.writeString(Path.of("target", "real-sound-path.txt"), figures + "\n");
        // Every reading within one frame at 15 fps, and at 30 fps unless the line underran: the
        // desktop line's position is the HeardPosition, which holds the plugin's jump at each
        // start to real time and reads between its block reports. An underrun (a machine loaded
        // far beyond its cores starves the feeder) breaks the sound itself up; around one the
        // position may run on one block (50 ms) past the last sample heard.
        assertTrue(worst < 1.0 / 15, "every reading within one frame at 15 fps: " + figures);
        if (runs.size() == 2) {
            assertTrue(worst < 1.0 / 30, "without underruns, within a frame at 30 fps: " + figures);
        }
        assertTrue(median < 1.0 / 30, "typically within one frame at 30 fps: " + figures);
        assertTrue(Math.abs(sum / n) < 1.0 / 30, "on average within one frame: " + figures);
        assertEquals(0, lost, "no sample missed at a start of playback: " + figures);
        assertEquals(0, repeated, "no sample repeated at a start of playback: " + figures);
    }

    private static int nonZeroFrom(short[] a, int from) {
        int i = Math.max(0, from);
        while (i < a.length && a[i] == 0) {
            i++;
        }
        return i;
    }

    /**
     * The first index {@code s} in {@code [from, from + span)} of {@code pcm} whose next {@code n}
     * samples are those of {@code rec} at {@code at}; -1 if none.
     */
    private static int find(short[] rec, int at, short[] pcm, int from, int span, int n) {
        for (int s = Math.max(0, from); s < from + span; s++) {
            if (matches(rec, at, pcm, s, n)) {
                return s;
            }
        }
        return -1;
    }

    /** The recorded frame count at time t, interpolated between the reads around it. */
    private static double recordedFrames(List<long[]> arrivals, long t) {
        long[] before = null;
        for (long[] a : arrivals) {
            if (a[1] > t) {
                if (before == null) {
                    return 0;
                }
                double share = (t - before[1]) / (double) (a[1] - before[1]);
                return before[0] + share * (a[0] - before[0]);
            }
            before = a;
        }
        return before == null ? 0 : before[0];
    }

    private static List<long[]> pairs(Path f) throws IOException {
        List<long[]> l = new ArrayList<>();
        try (DataInputStream d = new DataInputStream(Files.newInputStream(f))) {
            while (d.available() > 0) {
                l.add(new long[] {d.readLong(), d.readLong()});
            }
        }
        return l;
    }
}
