package org.mobiface.cli;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.BlendMode;
import org.mobiface.core.anim.InterpolationMode;
import org.mobiface.core.rig.TargetRoles;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.MultiVoiceSynthesizer;
import org.mobiface.core.speech.PhoneAlphabet;
import org.mobiface.core.speech.Synthesizer;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSet;
import org.mobiface.core.viseme.VisemeSets;
import org.mobiface.speech.freetts.FreeTTSPhoneSet;
import picocli.CommandLine.Option;

/** The options every speaking command shares: text, voice, viseme set and animation. */
final class SpeechOptions {
    @Option(
            names = "--text",
            paramLabel = "TEXT",
            description = "Speak this text (markup or plain) instead of a SCRIPT file.")
    String text;

    @Option(
            names = "--lang",
            paramLabel = "CODE",
            description =
                    "Language of text without xml:lang: en (FreeTTS, the default) or an espeak-ng"
                            + " language such as de, fr, es, pt-br, cmn, ja, ru, hi, ar.")
    String lang;

    @Option(
            names = "--voice",
            paramLabel = "VOICE",
            description =
                    "kevin16 (default, 16 kHz) or kevin (8 kHz) for English (FreeTTS), or"
                            + " espeak:NAME for an espeak-ng voice (espeak-ng --voices).")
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

    /**
     * Speaks one script with the voices allocated for it.
     *
     * @throws InvalidInputException when the script yields no speech at all ({@link
     *     MultiVoiceSynthesizer}), or a user's viseme table has no row for a phone espeak-ng spoke
     */
    Utterance speak(Script script) {
        try (Synthesizer synth = newSynthesizer()) {
            synth.allocate();
            return spoken(script, synth.speak(script, null));
        }
    }

    /** The voices of --lang, --voice and the script's xml:lang, on one clock. */
    Synthesizer newSynthesizer() {
        return new MultiVoiceSynthesizer(new VoiceChoice(lang, voice));
    }

    /** Refuses an utterance whose IPA phones a user's table cannot show. */
    private Utterance spoken(Script script, Utterance u) {
        List<String> ipa = new ArrayList<>();
        for (TimedLabel p : u.phones()) {
            if (u.alphabetAt(p.start()) == PhoneAlphabet.IPA) {
                ipa.add(p.label());
            }
        }
        if (visemes != null) {
            VisemeSet set = visemeSet();
            Set<String> missing = new LinkedHashSet<>();
            for (String p : ipa) {
                if (!set.maps(p, PhoneAlphabet.IPA)) {
                    missing.add(p);
                }
            }
            if (!missing.isEmpty()) {
                throw InvalidInputException.inField(
                        visemes,
                        "--visemes",
                        "the table has no ipa row for the phone(s) "
                                + String.join(" ", missing)
                                + " that espeak-ng spoke (docs/visemes.md)");
            }
        }
        return u;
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
