package org.mobiface.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.BlendMode;
import org.mobiface.core.anim.InterpolationMode;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.Utterance;
import org.mobiface.export.LipContacts;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code mobiface bench contacts}: the share of b/m/p frames with closed lips and of f/v frames
 * with the lower lip on the upper teeth, for every interpolation and blend mode, measured on the
 * default head's geometry (docs/animation.md, "Lip contacts under emotion").
 */
@Command(
        name = "contacts",
        mixinStandardHelpOptions = true,
        description = {
            "Speaks a script once with FreeTTS and, for every --interp and --blend mode, counts the"
                    + " video frames inside b/m/p phones whose lips are closed (open <= 0.05 MNS0)"
                    + " and inside f/v phones whose lower lip (2.3) is within 1 mm of the upper"
                    + " incisors (9.10), on the default head at each level given.",
            "Prints a Markdown table for docs/animation.md."
        })
final class BenchContactsCommand implements Callable<Integer> {
    @Parameters(
            index = "0",
            arity = "0..1",
            paramLabel = "SCRIPT",
            description = "Script to speak (default: examples/dialogue.xml).")
    Path script;

    @Option(
            names = "--fps",
            defaultValue = "30",
            description = "Frames per second sampled (1-240, default ${DEFAULT-VALUE}).")
    int fps;

    @Option(
            names = "--lod",
            split = ",",
            paramLabel = "N,N,...",
            description = "Levels by triangle count; 0 is the master (default: 0,922,304).")
    List<Integer> lods;

    @Override
    public Integer call() throws IOException {
        if (fps < 1 || fps > 240) {
            throw InvalidInputException.inField(
                    "command line", "--fps", "expected 1 to 240, got " + fps);
        }
        Path file = script != null ? script : Main.home().resolve("examples/dialogue.xml");
        Script parsed = ScriptInput.read(file, null);
        SpeechOptions speech = new SpeechOptions();
        speech.voice = org.mobiface.speech.freetts.FreeTTSSynthesizer.DEFAULT_VOICE;
        Utterance u = speech.speak(parsed);
        List<Integer> levels = lods == null ? List.of(0, 922, 304) : lods;
        List<String> warnings = new ArrayList<>();
        List<MorphMesh> models = new ArrayList<>();
        for (int lod : levels) {
            models.add(lod == 0 ? FaceModels.defaultHead() : FaceModels.level(lod, warnings));
        }
        System.out.printf(
                Locale.ROOT,
                "Script %s: %.1f s, %d phones, %d fps.%n%n",
                file.getFileName(),
                u.durationSeconds(),
                u.phones().size(),
                fps);
        System.out.println(
                "| --interp | --blend | level | b/m/p frames closed | b/m/p phones closed"
                        + " throughout | worst open (MNS0) | f/v frames on the teeth | f/v phones"
                        + " throughout | worst distance (mm) |");
        System.out.println("|---|---|---|---|---|---|---|---|---|");
        for (InterpolationMode interp : InterpolationMode.values()) {
            for (BlendMode blend : BlendMode.values()) {
                AnimationOptions o =
                        AnimationOptions.builder().interpolation(interp).blend(blend).build();
                Performance p = Performance.of(u, speech.visemeSet(), o);
                for (int i = 0; i < levels.size(); i++) {
                    LipContacts c = LipContacts.measure(p, models.get(i), fps);
                    System.out.printf(
                            Locale.ROOT,
                            "| %s | %s | %s | %d/%d (%.1f %%) | %d/%d | %.3f | %d/%d (%.1f %%) |"
                                    + " %d/%d | %.2f |%n",
                            interp.cliName(),
                            blend.cliName(),
                            levels.get(i) == 0
                                    ? "master (" + models.get(i).base().triangleCount() + ")"
                                    : levels.get(i).toString(),
                            c.closures.framesMet,
                            c.closures.frames,
                            100 * c.closures.frameShare(),
                            c.closures.phonesMet,
                            c.closures.phones,
                            c.closures.worst,
                            c.contacts.framesMet,
                            c.contacts.frames,
                            100 * c.contacts.frameShare(),
                            c.contacts.phonesMet,
                            c.contacts.phones,
                            1000 * c.contacts.worst);
                }
            }
        }
        return 0;
    }
}
