package org.mobiface.speech.recorded;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import org.mobiface.core.audio.PcmRecording;
import org.mobiface.core.audio.WavReader;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;
import org.mobiface.export.WavFiles;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * A test recording with exact labels, made by another voice or engine than the aligner's reference:
 * FreeTTS {@code kevin} (8 kHz) or espeak-ng, optionally time-stretched by ffmpeg's {@code atempo}
 * (labels scaled by 1/tempo) or with white noise at a given SNR. Times in seconds.
 */
final class GroundTruth {
    /** A label in seconds. */
    static final class Label {
        final String name;
        final double start;
        final double end;

        Label(String name, double start, double end) {
            this.name = name;
            this.start = start;
            this.end = end;
        }
    }

    final String name;
    final PcmRecording recording;

    /** Words with true start and end (kevin), or start only (espeak: end = NaN). */
    final List<Label> words;

    /** Phones in the engine's own set (CMU for kevin, espeak mnemonics for espeak). */
    final List<Label> phones;

    final boolean cmuPhones;

    GroundTruth(
            String name,
            PcmRecording recording,
            List<Label> words,
            List<Label> phones,
            boolean cmuPhones) {
        this.name = name;
        this.recording = recording;
        this.words = words;
        this.phones = phones;
        this.cmuPhones = cmuPhones;
    }

    static GroundTruth kevin(String text) {
        Utterance u;
        try (FreeTTSSynthesizer kevin = new FreeTTSSynthesizer("kevin")) {
            kevin.allocate();
            u = kevin.speak(Script.ofText("kevin", text), null);
        }
        int rate = u.sampleRate();
        PcmRecording rec = new PcmRecording("kevin.wav", rate, u.samples(), 1, "mono");
        return new GroundTruth(
                "kevin 8 kHz", rec, seconds(u.words(), rate), seconds(u.phones(), rate), true);
    }

    static GroundTruth espeak(String text) {
        EspeakRecorder.Speech s = EspeakRecorder.speak(text, 175);
        int rate = EspeakRecorder.RATE;
        PcmRecording rec = new PcmRecording("espeak.wav", rate, s.pcm, 1, "mono");
        // A word runs from its first phoneme to the start of whatever follows its last one (the
        // next word or a pause); pauses ("_", "_:") belong to no word.
        List<Label> words = new ArrayList<>();
        int current = -1;
        double start = 0;
        double end = 0;
        for (int i = 0; i < s.phones.size(); i++) {
            TimedLabel p = s.phones.get(i);
            if (p.label().startsWith("_")) {
                continue;
            }
            if (s.wordPositions[i] != current) {
                if (current >= 0) {
                    words.add(new Label("", start, end));
                }
                current = s.wordPositions[i];
                start = p.startSeconds(rate);
            }
            end = p.endSeconds(rate);
        }
        if (current >= 0) {
            words.add(new Label("", start, end));
        }
        return new GroundTruth("espeak-ng en-us", rec, words, seconds(s.phones, rate), false);
    }

    private static List<Label> seconds(List<TimedLabel> in, int rate) {
        List<Label> out = new ArrayList<>();
        for (TimedLabel t : in) {
            out.add(new Label(t.label(), t.startSeconds(rate), t.endSeconds(rate)));
        }
        return out;
    }

    /** The same speech played at another tempo by ffmpeg's atempo filter. */
    GroundTruth stretched(double tempo, Path dir) throws IOException, InterruptedException {
        Path in = dir.resolve("in-" + tempo + ".wav");
        Path out = dir.resolve("out-" + tempo + ".wav");
        Utterance u = soundOnly();
        WavFiles.write(u, in);
        Process p =
                new ProcessBuilder(
                                "ffmpeg",
                                "-nostdin",
                                "-v",
                                "error",
                                "-y",
                                "-i",
                                in.toString(),
                                "-af",
                                String.format(Locale.ROOT, "atempo=%.2f", tempo),
                                out.toString())
                        .redirectErrorStream(true)
                        .start();
        byte[] log = p.getInputStream().readAllBytes();
        if (p.waitFor() != 0) {
            throw new IOException("ffmpeg failed: " + new String(log));
        }
        PcmRecording r;
        try (InputStream s = Files.newInputStream(out)) {
            r = WavReader.read(s, out.toString(), WavReader.MIX, new WavReader.Limits(600));
        }
        return new GroundTruth(
                String.format(Locale.ROOT, "%s, atempo %.2f", name, tempo),
                r,
                scaled(words, 1 / tempo),
                scaled(phones, 1 / tempo),
                cmuPhones);
    }

    private static List<Label> scaled(List<Label> in, double k) {
        List<Label> out = new ArrayList<>();
        for (Label l : in) {
            out.add(new Label(l.name, l.start * k, l.end * k));
        }
        return out;
    }

    /** White Gaussian noise at the given SNR (signal power over the whole file), fixed seed. */
    GroundTruth noisy(double snrDb, long seed) {
        short[] s = recording.samples();
        double power = 0;
        for (short v : s) {
            power += (double) v * v;
        }
        power /= s.length;
        double sigma = Math.sqrt(power / Math.pow(10, snrDb / 10));
        Random random = new Random(seed);
        short[] n = new short[s.length];
        for (int i = 0; i < s.length; i++) {
            long v = Math.round(s[i] + sigma * random.nextGaussian());
            n[i] = (short) Math.max(-32768, Math.min(32767, v));
        }
        PcmRecording r = new PcmRecording(recording.source(), recording.sampleRate(), n, 1, "mono");
        return new GroundTruth(
                String.format(Locale.ROOT, "%s, noise %.0f dB SNR", name, snrDb),
                r,
                words,
                phones,
                cmuPhones);
    }

    /** The recording as an utterance with no labels: what WavFiles writes. */
    private Utterance soundOnly() {
        return new Utterance(
                recording.sampleRate(),
                recording.samples(),
                List.of(),
                List.of(),
                List.of(),
                List.of(),
                List.of());
    }

    /** The recording as WAV bytes. */
    byte[] wav() throws IOException {
        Utterance u = soundOnly();
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        WavFiles.write(u, b);
        return b.toByteArray();
    }
}
