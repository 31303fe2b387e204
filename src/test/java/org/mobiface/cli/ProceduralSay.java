package org.mobiface.cli;

import org.mobiface.emulator.gl.ProceduralHead;
import picocli.CommandLine;

/**
 * {@code mobiface say} with the renderer tests' procedural head as its model, as a main class for a
 * child JVM, for the tests that need no real head (options refused before any window).
 */
public final class ProceduralSay {
    private ProceduralSay() {}

    public static void main(String[] args) {
        SayCommand say =
                new SayCommand(
                        (model, device, lod, warnings) ->
                                FaceModels.Levels.of(ProceduralHead.build()));
        System.exit(Main.configure(new CommandLine(say)).execute(args));
    }
}
