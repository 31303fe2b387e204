package org.mobiface.cli;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.rig.RoleMapping;
import org.mobiface.core.rig.TargetBinding;
import org.mobiface.core.rig.TargetRoles;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.PhonemeToViseme;
import org.mobiface.core.viseme.VisemeSet;
import org.mobiface.core.viseme.VisemeSets;
import org.mobiface.export.AtomicFiles;
import org.mobiface.export.MouthOfModel;
import org.mobiface.export.TimelineWriter;
import org.mobiface.export.WavFiles;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code mobiface timeline}: a script in, the lip-sync timeline out (JSON, TSV or Rhubarb). */
@Command(
        name = "timeline",
        mixinStandardHelpOptions = true,
        description = {
            "Speaks a script with FreeTTS and writes its timeline: words, phonemes, visemes,"
                    + " expressions and per-frame morph-target weights on the audio clock.",
            "Same input and seed give byte-identical output."
        },
        footer = {
            "",
            "Formats:",
            "  json     mobiface's timeline (README: Output formats).",
            "  tsv      one row per viseme cue: start, end, viseme (seconds).",
            "  rhubarb  Rhubarb Lip Sync's JSON: mouthCues with shapes A-H and X (the",
            "           preston-blair set unless --visemes is given).",
            "",
            "Examples:",
            "  mobiface timeline examples/paper.xml -o paper.json --wav paper.wav",
            "  mobiface timeline --text \"Hello there.\" --format rhubarb",
            "  mobiface timeline examples/paper.xml --model avatar.glb -o avatar.json",
            "    (frames' weights keyed by the avatar's own targets: jawOpen, viseme_aa, ...)",
            ""
        })
final class TimelineCommand implements Callable<Integer> {
    enum Format {
        JSON,
        TSV,
        RHUBARB
    }

    @Mixin ScriptArgument scriptArgument;

    @Mixin SpeechOptions speech;

    @Mixin ModelOptions models;

    @Option(
            names = {"-o", "--output"},
            paramLabel = "FILE",
            description = "Write the timeline here (default: stdout).")
    Path output;

    @Option(
            names = "--format",
            paramLabel = "FORMAT",
            defaultValue = "json",
            description = "json, tsv or rhubarb (default: ${DEFAULT-VALUE}).")
    Format format;

    @Option(
            names = "--wav",
            paramLabel = "FILE",
            description = "Also write the speech as a 16-bit mono WAV file.")
    Path wav;

    @Option(
            names = "--fps",
            paramLabel = "N",
            defaultValue = "30",
            description =
                    "Frames per second of the frames[] array (1-240, default ${DEFAULT-VALUE}).")
    int fps;

    @Option(
            names = {"-q", "--quiet"},
            description = "No messages on stderr, only errors.")
    boolean quiet;

    @Override
    public Integer call() throws IOException {
        if (fps < 1 || fps > 240) {
            throw InvalidInputException.inField(
                    "command line", "--fps", "expected 1 to 240, got " + fps);
        }
        Script parsed = ScriptInput.read(scriptArgument.script, speech.text);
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
                speech.visemes == null && format == Format.RHUBARB
                        ? VisemeSets.builtin("preston-blair")
                        : speech.visemeSet(roles);
        Utterance utterance = speech.speak(parsed);
        Performance performance = Performance.of(utterance, set, speech.animationOptions());

        ByteArrayOutputStream buffer = new ByteArrayOutputStream();
        switch (format) {
            case JSON -> {
                TimelineWriter writer =
                        new TimelineWriter(
                                performance, fps, new MouthOfModel(FaceModels.defaultHead()));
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
                writer.writeJson(buffer, speech.voice);
            }
            case TSV -> new TimelineWriter(performance, fps, null).writeTsv(buffer);
            case RHUBARB ->
                    TimelineWriter.writeRhubarb(
                            buffer,
                            PhonemeToViseme.cues(utterance.phones(), set),
                            utterance.sampleRate(),
                            utterance.length(),
                            wav == null ? null : wav.toString());
        }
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
        if (!quiet) {
            System.err.printf(
                    Locale.ROOT,
                    "mobiface: %s: %.2f s of speech, %d words, %d phones, %d frames at %d fps%n",
                    parsed.sourceName(),
                    utterance.durationSeconds(),
                    utterance.words().size(),
                    utterance.phones().size(),
                    performance.frameCount(fps),
                    fps);
        }
        return 0;
    }
}
