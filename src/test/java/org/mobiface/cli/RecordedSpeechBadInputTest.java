package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.RandomAccessFile;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.Utterance;
import org.mobiface.export.WavFiles;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * Every bad recording through the real process: exit 2, one line naming the file and what is wrong,
 * no stack trace, and nothing written.
 */
class RecordedSpeechBadInputTest {
    @TempDir static Path dir;

    @BeforeAll
    static void files() throws Exception {
        Files.writeString(dir.resolve("text.wav"), "Hello, I am a text file.\n");
        Files.write(dir.resolve("empty.wav"), new byte[0]);
        Files.write(
                dir.resolve("nosamples.wav"), RecordedSpeechTest.wav(1, 1, 16000, 16, new byte[0]));
        Files.write(dir.resolve("adpcm.wav"), RecordedSpeechTest.wav(2, 1, 16000, 4, new byte[64]));
        Files.write(
                dir.resolve("truncated.wav"),
                java.util.Arrays.copyOf(RecordedSpeechTest.wav(1, 1, 16000, 16, new byte[8]), 30));
        // A header saying 31 minutes of 16 kHz mono: refused from the header, before reading.
        byte[] head = RecordedSpeechTest.wav(1, 1, 16000, 16, new byte[16]);
        ByteBuffer.wrap(head).order(ByteOrder.LITTLE_ENDIAN).putInt(40, 31 * 60 * 16000 * 2);
        Files.write(dir.resolve("long.wav"), head);
        // Over the size limit: a sparse file of 1 GiB + 1 byte.
        try (RandomAccessFile f = new RandomAccessFile(dir.resolve("huge.wav").toFile(), "rw")) {
            f.write(RecordedSpeechTest.wav(1, 1, 16000, 16, new byte[16]));
            f.setLength((1L << 30) + 1);
        }
        Files.writeString(dir.resolve("noise.flac"), "fLaC but not really");
        Utterance u;
        try (FreeTTSSynthesizer kevin = new FreeTTSSynthesizer("kevin")) {
            kevin.allocate();
            u = kevin.speak(Script.ofText("kevin", RecordedSpeechTest.TEXT), null);
        }
        WavFiles.write(u, dir.resolve("speech.wav"));
        Files.writeString(
                dir.resolve("other.txt"),
                "Seven tired sailors quietly fixed the long rope near the old dock today.\n");
    }

    @ParameterizedTest(name = "{0} {1}")
    @CsvSource({
        "text.wav, not a WAV file",
        "empty.wav, empty file",
        "nosamples.wav, has no samples",
        "adpcm.wav, audio format 2 (ADPCM)",
        "truncated.wav, ends in the middle of its header",
        "long.wav, more than 1800 s of audio",
        "huge.wav, more than the 1073741824 accepted",
        "missing.wav, no such file",
        "noise.flac, not audio that ffmpeg can decode",
    })
    void aBadRecordingIsOneLineAndExitTwo(String file, String reason) throws Exception {
        for (List<String> args :
                List.of(
                        List.of("timeline", "--audio", file, "--text", "Hello.", "-o", "out.json"),
                        List.of("rhubarb", "-o", "out.tsv", file))) {
            CliProcess r = CliProcess.run(dir, args.toArray(new String[0]));
            assertEquals(2, r.exitCode, args + ": " + r.stderr);
            List<String> lines = r.errLines();
            assertEquals(1, lines.size(), args + ": " + r.stderr);
            assertTrue(lines.get(0).startsWith("mobiface: " + file + ": "), lines.get(0));
            assertTrue(lines.get(0).contains(reason), lines.get(0));
            assertFalse(Files.exists(dir.resolve("out.json")), "nothing written");
            assertFalse(Files.exists(dir.resolve("out.tsv")), "nothing written");
        }
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource({"timeline", "render"})
    void aTranscriptOfOtherWordsIsRefused(String command) throws Exception {
        String out = command.equals("render") ? "out.mp4" : "out.json";
        CliProcess r =
                CliProcess.run(
                        dir,
                        command,
                        "--audio",
                        "speech.wav",
                        "--transcript",
                        "other.txt",
                        "-o",
                        out);
        assertEquals(2, r.exitCode, r.stderr);
        List<String> last = r.errLines();
        String line = last.get(last.size() - 1);
        assertTrue(
                line.startsWith("mobiface: other.txt: does not match the speech in speech.wav"),
                r.stderr);
        assertTrue(line.contains("alignment confidence"), line);
        assertFalse(Files.exists(dir.resolve(out)), "nothing written");
    }
}
