package org.mobiface.cli;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.function.Supplier;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.rig.RoleMapping;
import org.mobiface.core.rig.TargetBinding;
import org.mobiface.core.rig.TargetRoles;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSet;
import org.mobiface.core.viseme.VisemeSets;
import org.mobiface.export.AtomicFiles;
import org.mobiface.export.MouthOfModel;
import org.mobiface.export.OutputPaths;
import org.mobiface.export.TimelineWriter;
import org.mobiface.export.WavFiles;
import org.mobiface.export.rhubarb.MachineReadableLog;
import org.mobiface.export.rhubarb.MouthCues;
import org.mobiface.export.rhubarb.RhubarbShapes;
import org.mobiface.export.rhubarb.RhubarbWriter;
import org.mobiface.export.rhubarb.ShapeSet;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code mobiface timeline}: a script in, the lip-sync timeline out: mobiface's JSON or TSV, or
 * Rhubarb Lip Sync's JSON, TSV, XML and Moho formats (org.mobiface.export.rhubarb).
 */
@Command(
        name = "timeline",
        mixinStandardHelpOptions = true,
        description = {
            "Speaks a script (FreeTTS for English, espeak-ng for --lang and xml:lang) and writes"
                    + " its timeline: words, phonemes, visemes, expressions and per-frame"
                    + " morph-target weights on the audio clock.",
            "Same input and seed give byte-identical output."
        },
        footer = {
            "",
            "Formats (without --format, the -o extension decides: .tsv tsv, .xml rhubarb-xml,",
            ".dat moho, anything else json):",
            "  json         mobiface's timeline (README: Output formats).",
            "  tsv          mobiface's viseme cues: start, end, viseme (seconds), after a",
            "               '#' line saying what the file is.",
            "  rhubarb      Rhubarb Lip Sync's JSON: metadata {soundFile, duration},",
            "               mouthCues with shapes A-F and the --extended-shapes.",
            "  rhubarb-tsv  Rhubarb's TSV: time<TAB>shape, no header, last row the end.",
            "  rhubarb-xml  Rhubarb's XML (rhubarbResult).",
            "  moho         Rhubarb's Moho/OpenToonz switch file (MohoSwitch1, frame shape).",
            "Rhubarb formats take their shapes from --visemes if its visemes are A-H/X",
            "letters, else from the phones through the preston-blair table.",
            "",
            "Examples:",
            "  mobiface timeline examples/paper.xml -o paper.json --wav paper.wav",
            "  mobiface timeline --text \"Hello there.\" --format rhubarb --wav hello.wav",
            "  mobiface timeline examples/paper.xml -o paper.dat --dat-frame-rate 30",
            "  mobiface timeline --lang de --text \"Guten Tag.\" -o de.json",
            "  mobiface timeline --audio speech.wav --transcript speech.txt -o speech.json",
            "  mobiface timeline examples/paper.xml --model avatar.glb -o avatar.json",
            "    (frames' weights keyed by the avatar's own targets: jawOpen, viseme_aa, ...)",
            ""
        })
final class TimelineCommand implements Callable<Integer> {
    /** The output formats, by their {@code --format} names. */
    enum Format {
        JSON("json"),
        TSV("tsv"),
        RHUBARB("rhubarb"),
        RHUBARB_TSV("rhubarb-tsv"),
        RHUBARB_XML("rhubarb-xml"),
        MOHO("moho");

        final String cliName;

        Format(String cliName) {
            this.cliName = cliName;
        }

        boolean isRhubarb() {
            return this != JSON && this != TSV;
        }

        static Format fromName(String name) {
            for (Format f : values()) {
                if (f.cliName.equals(name)) {
                    return f;
                }
            }
            throw InvalidInputException.inField(
                    name,
                    "--format",
                    "expected json, tsv, rhubarb, rhubarb-tsv, rhubarb-xml or moho");
        }

        /** The format an output file's extension implies: .tsv, .xml, .dat, else JSON. */
        static Format fromOutput(Path output) {
            if (output == null) {
                return JSON;
            }
            String name = output.getFileName().toString().toLowerCase(Locale.ROOT);
            if (name.endsWith(".tsv")) {
                return TSV;
            }
            if (name.endsWith(".xml")) {
                return RHUBARB_XML;
            }
            if (name.endsWith(".dat")) {
                return MOHO;
            }
            if (name.endsWith(".glb")
                    || name.endsWith(".gltf")
                    || name.endsWith(".html")
                    || Files.isDirectory(output)) {
                throw InvalidInputException.inField(
                        output.toString(),
                        "-o",
                        "an animated glTF or a web page is written by 'mobiface export'");
            }
            return JSON;
        }
    }

    @Mixin ScriptArgument scriptArgument;

    @Mixin SpeechOptions speech;

    @Mixin AudioOptions audio;
    @Mixin ModelOptions models;

    @Option(
            names = {"-o", "--output"},
            paramLabel = "FILE",
            description = "Write the timeline here (default: stdout).")
    Path output;

    @Option(
            names = "--format",
            paramLabel = "FORMAT",
            description =
                    "json, tsv, rhubarb, rhubarb-tsv, rhubarb-xml or moho (default: from the -o"
                            + " extension, else json).")
    String format;

    @Option(
            names = "--wav",
            paramLabel = "FILE",
            description =
                    "Also write the speech as a 16-bit mono WAV file (Rhubarb formats name its"
                            + " absolute path as the soundFile).")
    Path wav;

    @Option(
            names = "--fps",
            paramLabel = "N",
            defaultValue = "30",
            description =
                    "Frames per second of the frames[] array (1-240, default ${DEFAULT-VALUE}).")
    int fps;

    @Option(
            names = "--extended-shapes",
            paramLabel = "LETTERS",
            defaultValue = "GHX",
            description =
                    "Rhubarb formats: the extended shapes to use, any of G, H and X ('' for A-F"
                            + " only; default ${DEFAULT-VALUE}). A left-out shape becomes its"
                            + " basic one (G and X: A, H: C), as in Rhubarb.")
    String extendedShapes;

    @Option(
            names = "--dat-frame-rate",
            paramLabel = "FPS",
            defaultValue = "24",
            description = "moho: frames per second of the switch file (24-100, default 24).")
    double datFrameRate;

    @Option(
            names = "--dat-use-preston-blair",
            description =
                    "moho: write the Preston Blair names (MBP etc E AI O U FV L rest) instead of"
                            + " A-H and X (OpenToonz reads only these).")
    boolean datUsePrestonBlair;

    @Option(
            names = "--machine-readable",
            description =
                    "Status on stderr as one JSON object per line (start, progress, success,"
                            + " failure), as Rhubarb's --machineReadable.")
    boolean machineReadable;

    @Option(
            names = {"-q", "--quiet"},
            description = "No messages on stderr, only errors.")
    boolean quiet;

    @Override
    public Integer call() throws IOException {
        if (!machineReadable) {
            return run(null);
        }
        MachineReadableLog log = new MachineReadableLog(System.err);
        log.start(
                audio.audio != null
                        ? audio.audio.toString()
                        : speech.text != null || scriptArgument.script == null
                                ? "<text>"
                                : scriptArgument.script.toString());
        try {
            int code = run(log);
            log.success();
            return code;
        } catch (InvalidInputException e) {
            log.failure(e.getMessage());
            return Main.EXIT_BAD_INPUT;
        } catch (IOException | RuntimeException e) {
            log.failure(Main.oneLine(String.valueOf(e)));
            return Main.EXIT_INTERNAL;
        }
    }

    private int run(MachineReadableLog log) throws IOException {
        if (fps < 1 || fps > 240) {
            throw InvalidInputException.inField(
                    "command line", "--fps", "expected 1 to 240, got " + fps);
        }
        if (output != null) {
            OutputPaths.checkFile(output);
        }
        if (wav != null) {
            OutputPaths.checkFile(wav);
        }
        Format chosen = format == null ? Format.fromOutput(output) : Format.fromName(format);
        ShapeSet shapes = ShapeSet.parseExtended(extendedShapes);
        if (chosen == Format.MOHO) {
            RhubarbWriter.checkDatFrameRate(datFrameRate);
        }
        progress(log, 0);
        // The JSON's mouth is measured on the default head's lip points: read or make them while
        // the voice speaks.
        Supplier<MorphMesh> mouthPoints =
                chosen == Format.JSON ? FaceModels.defaultMouthPointsInBackground() : null;
        MorphMesh model = null;
        RoleMapping mapping = models.mapping();
        TargetRoles roles = null;
        if (!FaceModels.isDefault(models.model)) {
            List<String> warnings = new ArrayList<>();
            model = FaceModels.read(models.model, warnings);
            if (!quiet) {
                ModelCommand.warnAll(warnings);
            }
            roles = ModelOptions.roles(model, mapping);
        }
        VisemeSet set =
                speech.visemes == null && chosen.isRhubarb()
                        ? VisemeSets.builtin(RhubarbShapes.PRESTON_BLAIR)
                        : speech.visemeSet(roles);
        if (chosen.isRhubarb() && !RhubarbShapes.hasRhubarbShapes(set) && !quiet) {
            String note =
                    "--visemes "
                            + set.name()
                            + " has no Rhubarb shapes; the phones are mapped through "
                            + RhubarbShapes.PRESTON_BLAIR;
            if (log != null) {
                log.info(note);
            } else {
                System.err.println("mobiface: " + note);
            }
        }
        progress(log, 0.05);
        Speaking.Spoken spoken =
                Speaking.utterance(scriptArgument, speech, audio, m -> note(log, m));
        Utterance utterance = spoken.utterance;
        progress(log, 0.7);
        Performance performance = Performance.of(utterance, set, speech.animationOptions());
        progress(log, 0.8);

        String soundFile =
                wav != null
                        ? wav.toAbsolutePath().toString()
                        : audio.audio != null ? audio.audio.toAbsolutePath().toString() : "";
        ByteArrayOutputStream buffer = new ByteArrayOutputStream();
        MouthCues cues =
                chosen.isRhubarb()
                        ? MouthCues.of(
                                RhubarbShapes.fromPhones(utterance.phones(), set),
                                utterance.sampleRate(),
                                utterance.length(),
                                shapes)
                        : null;
        switch (chosen) {
            case JSON -> {
                TimelineWriter writer =
                        new TimelineWriter(performance, fps, new MouthOfModel(mouthPoints.get()));
                if (model != null) {
                    List<String> names = new ArrayList<>();
                    for (MorphTarget t : model.targets()) {
                        names.add(t.name());
                    }
                    TargetBinding binding =
                            new TargetBinding(
                                    performance.animation().targetNames(), model, mapping);
                    if (!quiet && binding.warning("the model") != null) {
                        System.err.println("mobiface: warning: " + binding.warning("the model"));
                    }
                    writer.keyedBy(names, binding);
                }
                writer.writeJson(buffer, null);
            }
            case TSV -> new TimelineWriter(performance, fps, null).writeTsv(buffer);
            case RHUBARB -> text(buffer, RhubarbWriter.json(cues, soundFile));
            case RHUBARB_TSV -> text(buffer, RhubarbWriter.tsv(cues));
            case RHUBARB_XML -> text(buffer, RhubarbWriter.xml(cues, soundFile));
            case MOHO -> text(buffer, RhubarbWriter.dat(cues, datFrameRate, datUsePrestonBlair));
        }
        progress(log, 0.95);
        if (wav != null) {
            WavFiles.write(utterance, wav);
        }
        if (output == null) {
            PrintStream out = System.out;
            buffer.writeTo(out);
            out.flush();
        } else {
            AtomicFiles.write(output, (OutputStream o) -> buffer.writeTo(o));
        }
        progress(log, 1);
        if (!quiet && log == null) {
            System.err.printf(
                    Locale.ROOT,
                    "mobiface: %s: %.2f s of speech, %d words, %d phones, %d frames at %d fps%n",
                    spoken.source,
                    utterance.durationSeconds(),
                    utterance.words().size(),
                    utterance.phones().size(),
                    performance.frameCount(fps),
                    fps);
        }
        return 0;
    }

    /** A message on stderr: a log line when machine-readable, nothing when quiet. */
    private void note(MachineReadableLog log, String message) {
        if (log != null) {
            log.info(message);
        } else if (!quiet) {
            System.err.println("mobiface: " + message);
        }
    }

    private static void progress(MachineReadableLog log, double value) {
        if (log != null) {
            log.progress(value);
        }
    }

    private static void text(ByteArrayOutputStream buffer, String s) {
        buffer.writeBytes(s.getBytes(StandardCharsets.UTF_8));
    }
}
