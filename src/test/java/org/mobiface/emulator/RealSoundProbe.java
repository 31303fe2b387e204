package org.mobiface.emulator;

import java.io.DataOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.sound.sampled.AudioFormat;
import javax.sound.sampled.AudioSystem;
import javax.sound.sampled.SourceDataLine;
import org.mobiface.core.app.AudioClock;
import org.mobiface.core.script.ScriptParser;
import org.mobiface.core.speech.Utterance;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * The child JVM of {@link RealSoundPathTest}, run with {@code PULSE_SERVER} pointing at the test's
 * private PulseAudio: records the null sink's monitor with {@code pacat} (time-stamping each read
 * on this JVM's clock), plays a warm-up marker tone, then the paper's sample through {@link
 * SpeechPlayer} (a real {@link SourceDataLine}), pausing once for {@code PAUSE_MS} in the middle,
 * and logs the animation clock every few milliseconds. Writes into {@code args[0]}: {@code
 * utterance.raw} (the Utterance's PCM), {@code recording.raw}, {@code arrivals.bin} (recorded frame
 * count and nanoTime per read) and {@code clock.bin} (nanoTime and clock seconds per reading).
 */
public final class RealSoundProbe {
    /** Longest a clock reading's two timestamps may be apart for the reading to count (1 ms). */
    static final long BRACKET_NANOS = 1_000_000;

    static final int RATE = 16000;
    static final int PAUSE_MS = 400;

    private RealSoundProbe() {}

    public static void main(String[] args) throws Exception {
        Path out = Path.of(args[0]);
        Utterance u;
        try (FreeTTSSynthesizer synth = new FreeTTSSynthesizer(FreeTTSSynthesizer.DEFAULT_VOICE)) {
            synth.allocate();
            u =
                    synth.speak(
                            ScriptParser.parse(
                                    "paper.xml", Files.readAllBytes(Path.of("examples/paper.xml"))),
                            null);
        }
        if (u.sampleRate() != RATE) {
            throw new IllegalStateException("expected " + RATE + " Hz, got " + u.sampleRate());
        }
        try (OutputStream o = Files.newOutputStream(out.resolve("utterance.raw"))) {
            byte[] pcm = new byte[u.length() * 2];
            for (int i = 0; i < u.length(); i++) {
                pcm[2 * i] = (byte) u.sample(i);
                pcm[2 * i + 1] = (byte) (u.sample(i) >> 8);
            }
            o.write(pcm);
        }
        Process pacat =
                new ProcessBuilder(
                                "pacat",
                                "--record",
                                "--raw",
                                "--format=s16le",
                                "--rate=" + RATE,
                                "--channels=1",
                                "--latency-msec=10",
                                "-d",
                                "nullsink.monitor")
                        .redirectError(out.resolve("pacat.log").toFile())
                        .start();
        Recorder rec = new Recorder(pacat.getInputStream(), out);
        Thread recorder = new Thread(rec, "recorder");
        recorder.start();
        while (rec.frames() < RATE / 2) {
            Thread.sleep(10); // the monitor is running
        }
        marker();
        AudioClock clock = SpeechPlayer.open(u);
        if (clock == null) {
            throw new IllegalStateException("no audio line");
        }
        List<long[]> readings = new ArrayList<>();
        clock.start();
        boolean paused = false;
        long half = u.length() / 2;
        int unbracketed = 0;
        while (!clock.finished()) {
            long t0 = System.nanoTime();
            double s = clock.seconds();
            long t1 = System.nanoTime();
            if (t1 - t0 <= BRACKET_NANOS) {
                readings.add(new long[] {t0 + (t1 - t0) / 2, Double.doubleToLongBits(s)});
            } else {
                unbracketed++; // descheduled between the timestamps: no single instant
            }
            if (!paused && clock.playedFrames() >= half) {
                paused = true;
                clock.pause();
                Thread.sleep(PAUSE_MS);
                clock.resume();
            }
            Thread.sleep(3);
        }
        Files.writeString(out.resolve("unbracketed.txt"), unbracketed + "\n");
        Thread.sleep(500); // the last samples reach the monitor
        clock.close();
        pacat.destroy();
        recorder.join(5000);
        try (DataOutputStream d =
                new DataOutputStream(Files.newOutputStream(out.resolve("clock.bin")))) {
            for (long[] r : readings) {
                d.writeLong(r[0]);
                d.writeLong(r[1]);
            }
        }
        System.exit(0);
    }

    /** 0.25 s of a 500 Hz square wave, then silence: marks where the warm-up ends. */
    private static void marker() throws Exception {
        AudioFormat f = new AudioFormat(RATE, 16, 1, true, false);
        SourceDataLine line = AudioSystem.getSourceDataLine(f);
        line.open(f);
        line.start();
        byte[] tone = new byte[RATE / 4 * 2];
        for (int i = 0; i < tone.length / 2; i++) {
            short v = (short) ((i / 16) % 2 == 0 ? 8000 : -8000);
            tone[2 * i] = (byte) v;
            tone[2 * i + 1] = (byte) (v >> 8);
        }
        line.write(tone, 0, tone.length);
        byte[] silence = new byte[RATE / 2 * 2];
        line.write(silence, 0, silence.length);
        line.drain();
        Thread.sleep(300); // the sound server may still hold the end after drain returns
        line.close();
    }

    /** Reads the recording, noting after each read how many frames had arrived and when. */
    private static final class Recorder implements Runnable {
        private final InputStream in;
        private final Path out;
        private volatile long bytes;

        Recorder(InputStream in, Path out) {
            this.in = in;
            this.out = out;
        }

        long frames() {
            return bytes / 2;
        }

        @Override
        public void run() {
            try (OutputStream raw = Files.newOutputStream(out.resolve("recording.raw"));
                    DataOutputStream arrivals =
                            new DataOutputStream(
                                    Files.newOutputStream(out.resolve("arrivals.bin")))) {
                byte[] buf = new byte[640];
                for (int n; (n = in.read(buf)) > 0; ) {
                    long t = System.nanoTime();
                    raw.write(buf, 0, n);
                    bytes += n;
                    arrivals.writeLong(bytes / 2);
                    arrivals.writeLong(t);
                }
            } catch (IOException e) {
                // pacat was stopped
            }
        }
    }
}
