package org.mobiface.speech.recorded;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;
import org.mobiface.export.AtomicFiles;

/**
 * Writes one test recording for {@code tools/compare-aligners.py}: {@code NAME.wav}, {@code
 * NAME.txt} (the transcript), {@code NAME.json} ({@code truth: [[start, end|null], ...]} per word,
 * {@code mobiface: [[start, end], ...]} our alignment, {@code mobifaceSeconds}).
 */
final class AlignmentCorpus {
    private AlignmentCorpus() {}

    static void write(Path dir, GroundTruth truth, String text, Utterance aligned, double seconds)
            throws IOException {
        Files.createDirectories(dir);
        String name = truth.name.replaceAll("[^A-Za-z0-9.]+", "-").replaceAll("-+$", "");
        AtomicFiles.write(dir.resolve(name + ".wav"), truth.wav());
        Files.writeString(dir.resolve(name + ".txt"), text + "\n", StandardCharsets.UTF_8);
        StringBuilder j = new StringBuilder("{\"truth\": [");
        for (int i = 0; i < truth.words.size(); i++) {
            GroundTruth.Label w = truth.words.get(i);
            j.append(i == 0 ? "" : ", ")
                    .append(
                            String.format(
                                    Locale.ROOT,
                                    "[%.6f, %s]",
                                    w.start,
                                    Double.isNaN(w.end)
                                            ? "null"
                                            : String.format(Locale.ROOT, "%.6f", w.end)));
        }
        j.append("],\n \"mobiface\": [");
        List<TimedLabel> words = aligned.words();
        int rate = aligned.sampleRate();
        for (int i = 0; i < words.size(); i++) {
            j.append(i == 0 ? "" : ", ")
                    .append(
                            String.format(
                                    Locale.ROOT,
                                    "[%.6f, %.6f]",
                                    words.get(i).startSeconds(rate),
                                    words.get(i).endSeconds(rate)));
        }
        j.append(String.format(Locale.ROOT, "],\n \"mobifaceSeconds\": %.3f}%n", seconds));
        Files.writeString(dir.resolve(name + ".json"), j.toString(), StandardCharsets.UTF_8);
    }
}
