package org.mobiface.cli;

import java.util.List;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.BlendMode;
import org.mobiface.core.anim.InterpolationMode;
import org.mobiface.core.rig.TargetRoles;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.Synthesizer;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSet;
import org.mobiface.core.viseme.VisemeSets;
import org.mobiface.speech.freetts.FreeTTSPhoneSet;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;
import picocli.CommandLine.Option;

/** The options every speaking command shares: text, voice, viseme set and animation. */
final class SpeechOptions {
    @Option(
            names = "--text",
            paramLabel = "TEXT",
            description = "Speak this text (markup or plain) instead of a SCRIPT file.")
    String text;

    @Option(
            names = "--voice",
            paramLabel = "VOICE",
            defaultValue = FreeTTSSynthesizer.DEFAULT_VOICE,
            description =
                    "FreeTTS voice: kevin16 (16 kHz) or kevin (8 kHz). Default ${DEFAULT-VALUE}.")
    String voice;

    @Option(
            names = "--visemes",
            paramLabel = "SET|FILE",
            description =
                    "Viseme set: auto (default: what the model can show; facegen16, the paper's"
                            + " Table 1, on the default head), facegen16, mpeg4, oculus15, vrm5,"
                            + " preston-blair, or a table file (docs/visemes.md).")
    String visemes;

    @Option(
            names = "--interp",
            paramLabel = "MODE",
            description =
                    "Viseme interpolation: linear (the paper's equations 1-2), smooth, or"
                            + " coarticulated (default; docs/animation.md).")
    String interp;

    @Option(
            names = "--blend",
            paramLabel = "MODE",
            description =
                    "Weight rule: layered (default: speech over emotion) or paper (every weight"
                            + " and their sum in [0,1]).")
    String blend;

    @Option(
            names = "--seed",
            paramLabel = "N",
            defaultValue = "0",
            description = "Seed of the blink timing (default ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--no-blink", description = "Do not blink.")
    boolean noBlink;

    /** Whether the set follows the model ({@code --visemes auto}, the default). */
    boolean autoVisemes() {
        return visemes == null || visemes.equals("auto");
    }

    /** The chosen set for the default head (auto is facegen16 there). */
    VisemeSet visemeSet() {
        return visemeSet(null);
    }

    /**
     * The chosen set; {@code auto} (the default) takes the one the model's roles call for ({@link
     * TargetRoles#autoVisemes()}), facegen16 without roles. A user table must cover every phone
     * FreeTTS can emit.
     */
    VisemeSet visemeSet(TargetRoles roles) {
        VisemeSet set =
                autoVisemes()
                        ? VisemeSets.builtin(
                                roles == null ? VisemeSets.DEFAULT : roles.autoVisemes())
                        : VisemeSets.resolve(visemes);
        List<String> missing = set.uncovered(FreeTTSPhoneSet.phones());
        if (!missing.isEmpty()) {
            throw InvalidInputException.inField(
                    visemes,
                    "--visemes",
                    "the table has no row for the phone(s) "
                            + String.join(" ", missing)
                            + " that FreeTTS can speak (docs/visemes.md)");
        }
        return set;
    }

    /** Speaks one script with a voice allocated for it. */
    Utterance speak(Script script) {
        try (Synthesizer synth = newSynthesizer()) {
            synth.allocate();
            return synth.speak(script, null);
        }
    }

    Synthesizer newSynthesizer() {
        return new FreeTTSSynthesizer(voice);
    }

    AnimationOptions animationOptions() {
        AnimationOptions defaults = AnimationOptions.defaults();
        return AnimationOptions.builder()
                .interpolation(
                        interp == null
                                ? defaults.interpolation()
                                : InterpolationMode.fromName(interp))
                .blend(blend == null ? defaults.blend() : BlendMode.fromName(blend))
                .seed(seed)
                .blink(!noBlink)
                .build();
    }
}
