package org.mobiface.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSets;
import org.mobiface.export.AtomicFiles;
import org.mobiface.export.rhubarb.MachineReadableLog;
import org.mobiface.export.rhubarb.MouthCues;
import org.mobiface.export.rhubarb.RhubarbShapes;
import org.mobiface.export.rhubarb.RhubarbWriter;
import org.mobiface.export.rhubarb.ShapeSet;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code mobiface rhubarb}: Rhubarb Lip Sync's command line (1.x), so that tools which run {@code
 * rhubarb} can run us: the same options, spelled as Rhubarb spells them, and output files of the
 * same shape, written by {@link RhubarbWriter}. With a dialog file the recording is aligned to it;
 * without one its phones are recognised (docs/alignment.md). The repository's {@code rhubarb}
 * script runs this command.
 */
@Command(
        name = "rhubarb",
        mixinStandardHelpOptions = true,
        description = {
            "Rhubarb Lip Sync's command line: mouth cues (shapes A-F, G H X) for a recording.",
            "With -d the dialog is aligned to the recording (synthesise and align); without it"
                    + " the phones are recognised (PocketSphinx, if installed).",
            "Results go to stdout or -o; status to stderr (--machineReadable: JSON lines)."
        },
        footer = {
            "",
            "-r pocketSphinx and -r phonetic both recognise phones when there is no dialog",
            "file, and both align when there is one (docs/alignment.md).",
            "",
            "Examples:",
            "  mobiface rhubarb -f json --machineReadable --extendedShapes GHX -r pocketSphinx"
                    + " input.wav",
            "  rhubarb -d dialog.txt -f tsv -o cues.tsv input.wav",
            ""
        })
final class RhubarbCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "INPUT_FILE", description = "The recording (WAV).")
    Path input;

    @Option(
            names = {"-f", "--exportFormat"},
            paramLabel = "FORMAT",
            defaultValue = "tsv",
            description = "tsv, xml, json or dat (default ${DEFAULT-VALUE}).")
    String exportFormat;

    @Option(
            names = {"-o", "--output"},
            paramLabel = "FILE",
            description = "Write the cues here (default: stdout).")
    Path output;

    @Option(
            names = {"-d", "--dialogFile"},
            paramLabel = "FILE",
            description = "What the recording says (plain text; mobiface markup works too).")
    Path dialogFile;

    @Option(
            names = "--extendedShapes",
            paramLabel = "LETTERS",
            defaultValue = "GHX",
            description = "The extended shapes to use, any of G, H, X (default ${DEFAULT-VALUE}).")
    String extendedShapes;

    @Option(
            names = "--machineReadable",
            description = "Status on stderr as one JSON object per line.")
    boolean machineReadable;

    @Option(
            names = {"-q", "--quiet"},
            description = "No status on stderr (errors still).")
    boolean quiet;

    @Option(
            names = "--datFrameRate",
            paramLabel = "FPS",
            defaultValue = "24",
            description = "dat: frames per second (default ${DEFAULT-VALUE}).")
    double datFrameRate;

    @Option(
            names = "--datUsePrestonBlair",
            description = "dat: Preston Blair names (MBP, etc, E, AI, O, U, FV, L, rest).")
    boolean datUsePrestonBlair;

    @Option(
            names = {"-r", "--recognizer"},
            paramLabel = "NAME",
            defaultValue = "pocketSphinx",
            description = "pocketSphinx or phonetic (default ${DEFAULT-VALUE}).")
    String recognizer;

    @Option(
            names = "--threads",
            paramLabel = "N",
            description = "Accepted for compatibility; alignment uses one thread.")
    Integer threads;

    private final PrintStream err = System.err;

    @Override
    public Integer call() throws IOException {
        MachineReadableLog log = machineReadable ? new MachineReadableLog(err) : null;
        if (log == null) {
            return run(null);
        }
        log.start(input.toString());
        try {
            int code = run(log);
            log.success();
            return code;
        } catch (InvalidInputException e) {
            log.failure(e.getMessage()); // the one line: integrators parse stderr as JSON lines
            return Main.EXIT_BAD_INPUT;
        } catch (IOException | RuntimeException e) {
            log.failure(Main.oneLine(String.valueOf(e)));
            return Main.EXIT_INTERNAL;
        }
    }

    private int run(MachineReadableLog log) throws IOException {
        String format = exportFormat.toLowerCase(Locale.ROOT);
        if (!format.equals("tsv")
                && !format.equals("xml")
                && !format.equals("json")
                && !format.equals("dat")) {
            throw InvalidInputException.inField(
                    "command line",
                    "--exportFormat",
                    "expected tsv, xml, json or dat, got '" + exportFormat + "'");
        }
        if (!recognizer.equalsIgnoreCase("pocketSphinx")
                && !recognizer.equalsIgnoreCase("phonetic")) {
            throw InvalidInputException.inField(
                    "command line",
                    "--recognizer",
                    "expected pocketSphinx or phonetic, got '" + recognizer + "'");
        }
        ShapeSet shapes = ShapeSet.parseExtended(extendedShapes);
        if (format.equals("dat")) {
            RhubarbWriter.checkDatFrameRate(datFrameRate);
        }
        progress(log, 0);
        SpeechOptions speech = new SpeechOptions();
        speech.voice = org.mobiface.speech.freetts.FreeTTSSynthesizer.DEFAULT_VOICE;
        Utterance u = Speaking.recording(input, 0, dialogFile, speech, m -> note(log, m)).utterance;
        progress(log, 0.9);
        MouthCues cues =
                MouthCues.of(
                        RhubarbShapes.fromPhones(
                                u.phones(), VisemeSets.builtin(RhubarbShapes.PRESTON_BLAIR)),
                        u.sampleRate(),
                        u.length(),
                        shapes);
        String soundFile = input.toAbsolutePath().toString();
        String text =
                switch (format) {
                    case "json" -> RhubarbWriter.json(cues, soundFile);
                    case "xml" -> RhubarbWriter.xml(cues, soundFile);
                    case "dat" -> RhubarbWriter.dat(cues, datFrameRate, datUsePrestonBlair);
                    default -> RhubarbWriter.tsv(cues);
                };
        byte[] bytes = text.getBytes(StandardCharsets.UTF_8);
        if (output == null) {
            System.out.write(bytes);
            System.out.flush();
        } else {
            AtomicFiles.write(output, bytes);
        }
        progress(log, 1);
        return 0;
    }

    private void note(MachineReadableLog log, String message) {
        if (log != null) {
            log.info(message);
        } else if (!quiet) {
            err.println("mobiface: rhubarb: " + message);
        }
    }

    private static void progress(MachineReadableLog log, double value) {
        if (log != null) {
            log.progress(value);
        }
    }
}
