package org.mobiface.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.app.SpokenLines;
import org.mobiface.core.app.TalkingHeadMidlet;
import org.mobiface.core.rig.RoleMapping;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.Synthesizer;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSet;
import org.mobiface.emulator.DeviceProfile;
import org.mobiface.emulator.EmulatorSession;
import org.mobiface.emulator.EmulatorWindow;
import org.mobiface.emulator.SpeechPlayer;
import org.mobiface.emulator.gl.GlApi;
import org.mobiface.emulator.gl.GlInfo;
import org.mobiface.emulator.gl.GlUnavailableException;
import org.mobiface.emulator.gl.OffscreenRenderer;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code mobiface say}: the head speaks in the emulator's phone window, with sound. The window
 * shows the device framebuffer rendered offscreen (docs/emulator.md); without a display the command
 * says so in one line, pointing to {@code mobiface render}, and exits 2 before touching GL.
 */
@Command(
        name = "say",
        mixinStandardHelpOptions = true,
        description = {
            "Speaks a script in the emulator: a phone window showing the device screen, the head"
                    + " speaking with sound, lips on the audio clock.",
            "Needs a display (on Linux: DISPLAY, or xvfb-run -a); without one, use 'mobiface"
                    + " render'."
        },
        footer = {
            "",
            "Keys: space replays, 1-6 preview anger, disgust, joy, fear, surprise, sadness,",
            "  W wireframe, L next level of detail, H HUD (fps, dropped frames, triangles,",
            "  blend, GL path), P pause/resume, Esc quits.",
            "",
            "Interactive: with --interactive each line typed on stdin (markup or plain text)",
            "  is spoken after the one before; end of input ends after the last line.",
            "",
            "Examples:",
            "  mobiface say examples/paper.xml",
            "  mobiface say --text \"Hello there.\" --device generic-es2",
            "  mobiface say --interactive --device desktop",
            "  mobiface say --audio speech.wav --transcript speech.txt",
            ""
        })
final class SayCommand implements Callable<Integer> {
    /** Longest line read in interactive mode, in bytes; longer lines are refused. */
    static final int LINE_LIMIT = 64 * 1024;

    /** Where the face model comes from (the one call site of the model loader). */
    @FunctionalInterface
    interface ModelSource {
        FaceModels.Levels load(
                String modelOrNull, DeviceProfile device, Integer lod, List<String> warnings)
                throws IOException;
    }

    @Mixin ScriptArgument scriptArgument;

    @Mixin SpeechOptions speech;

    @Mixin AudioOptions audio;

    @Mixin DeviceOptions deviceOptions;

    @Option(
            names = "--gl-info",
            description = "Print the GL vendor, renderer, version and capabilities to stderr.")
    boolean glInfo;

    @Option(
            names = "--interactive",
            description = "Speak each line read from stdin, one after another, in one window.")
    boolean interactive;

    @Option(
            names = "--exit-when-done",
            description =
                    "Close the window once the speech has finished; print a summary line"
                            + " (frames drawn and dropped, mean fps, GL path).")
    boolean exitWhenDone;

    @Option(
            names = {"-q", "--quiet"},
            description = "No messages on stderr, only errors.")
    boolean quiet;

    private final ModelSource models;
    private final PrintStream err = System.err;

    SayCommand() {
        this(FaceModels::levels);
    }

    /** A command over another model source (tests speak with a procedural head). */
    SayCommand(ModelSource models) {
        this.models = models;
    }

    @Override
    public Integer call() throws IOException, InterruptedException {
        DeviceProfile profile = deviceOptions.profile();
        GlApi api = deviceOptions.glApi(profile);
        OffscreenRenderer.prepare(); // JOGL's probe, while the model loads and the voice speaks
        profile =
                profile.withGl(
                        api == GlApi.ES2 ? DeviceProfile.GlPath.ES2 : DeviceProfile.GlPath.ES1);
        Script first = null;
        Utterance recorded = null;
        if (audio.audio != null) {
            if (interactive) {
                throw InvalidInputException.inField(
                        "command line", "--audio", "a recording cannot be spoken --interactive");
            }
            recorded = Speaking.utterance(scriptArgument, speech, audio, this::info).utterance;
        } else if (!interactive || scriptArgument.script != null || speech.text != null) {
            if (interactive
                    && scriptArgument.script != null
                    && scriptArgument.script.toString().equals("-")) {
                throw InvalidInputException.inField(
                        "command line", "SCRIPT", "'-' and --interactive both read stdin");
            }
            first = ScriptInput.read(scriptArgument.script, speech.text);
        }
        AnimationOptions options = speech.animationOptions();
        if (!EmulatorWindow.displayAvailable()) {
            // Before anything loads GL: JOGL's failing initialisation prints stack traces itself.
            err.println(
                    "mobiface: say: no display to open the emulator window on (DISPLAY is not set"
                            + " or Java is headless); 'mobiface render' writes the same frames to"
                            + " a video without one");
            err.flush();
            return Main.EXIT_BAD_INPUT;
        }
        List<String> warnings = new ArrayList<>();
        ModelOptions modelOptions = deviceOptions.models;
        FaceModels.Levels levels =
                models.load(modelOptions.model, profile, deviceOptions.lod, warnings);
        warnings.forEach(this::warn);
        RoleMapping mapping = modelOptions.mapping();
        VisemeSet set = speech.visemeSet(ModelOptions.roles(levels.chosenMesh(), mapping));

        TalkingHeadMidlet head =
                new TalkingHeadMidlet(set, options, SpeechPlayer.speakerOrWallClock(this::warn));
        EmulatorSession.Summary summary;
        SpokenLines input = null;
        try (Synthesizer synth = speech.newSynthesizer()) {
            synth.allocate();
            if (recorded != null) {
                head.enqueue(Performance.of(recorded, set, options));
            } else if (first != null) {
                head.enqueue(Performance.of(synth.speak(first, null), set, options));
            }
            if (interactive) {
                input =
                        new SpokenLines(
                                System.in,
                                LINE_LIMIT,
                                synth,
                                set,
                                options,
                                head,
                                this::error,
                                this::inputFailed);
                Thread thread = new Thread(input, "mobiface-input");
                thread.setDaemon(true); // a read blocked on a terminal must not keep the JVM up
                thread.start();
            } else {
                head.endOfInput();
            }
            EmulatorSession session =
                    new EmulatorSession(
                            new EmulatorSession.Settings(
                                    profile,
                                    api,
                                    "mobiface say - " + profile.displayName(),
                                    exitWhenDone || interactive,
                                    deviceOptions.framing()),
                            levels.meshes(),
                            levels.chosen(),
                            head,
                            this::printGlInfo,
                            this::warn);
            session.bindWith(mapping);
            // Progress for whoever watches the window come up (a script taking a screenshot).
            session.whenFirstFrameShown(
                    () -> {
                        if (!quiet) {
                            err.println("mobiface: say: first frame shown");
                            err.flush();
                        }
                    });
            try {
                summary = session.run();
            } catch (GlUnavailableException e) {
                err.println("mobiface: say: " + Main.oneLine(e.getMessage()));
                return Main.EXIT_INTERNAL;
            }
        }
        if (!quiet) {
            int spoken = head.utterancesSpoken();
            int bad = input == null ? 0 : input.badLines();
            err.printf(
                    Locale.ROOT,
                    "mobiface: say: %d %s, %d bad %s, %d frames drawn, %d dropped, %.1f fps mean,"
                            + " %s%n",
                    spoken,
                    spoken == 1 ? "utterance" : "utterances",
                    bad,
                    bad == 1 ? "line" : "lines",
                    summary.framesDrawn(),
                    summary.framesDropped(),
                    summary.meanFps(),
                    summary.glPath());
            err.flush();
        }
        return 0;
    }

    private void error(String message) {
        err.println("mobiface: " + message);
        err.flush();
    }

    private void inputFailed(Exception e) {
        error(
                e instanceof IOException
                        ? "say: cannot read stdin: " + Main.oneLine(e.getMessage())
                        : "say: internal error: " + Main.oneLine(String.valueOf(e)));
    }

    private void info(String message) {
        if (!quiet) {
            err.println("mobiface: say: " + message);
            err.flush();
        }
    }

    private void warn(String message) {
        if (!quiet) {
            err.println("mobiface: say: warning: " + message);
            err.flush();
        }
    }

    private void printGlInfo(GlInfo info) {
        if (!glInfo) {
            return;
        }
        for (String line : info.lines()) {
            err.println("mobiface: say: " + line);
        }
        err.flush();
    }
}
