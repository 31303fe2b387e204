package org.mobiface.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.nio.file.Paths;
import org.mobiface.core.InvalidInputException;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Spec;

/**
 * The {@code mobiface} command line. Exit codes are a contract (DESIGN.md): 0 on success, 2 on bad
 * input (one line naming the file and line/column or the field), 1 on an internal failure. A user
 * error never prints a stack trace; an internal one does only with {@code MOBIFACE_DEBUG=1}.
 */
@Command(
        name = "mobiface",
        mixinStandardHelpOptions = true,
        versionProvider = Main.Version.class,
        description = {
            "A 3D talking head: text with emotion tags in, a face speaking it with its lips in"
                    + " sync out.",
            "Results go to stdout or -o FILE; progress and messages to stderr."
        },
        subcommands = {
            TimelineCommand.class,
            RenderCommand.class,
            SayCommand.class,
            ModelCommand.class,
            SimplifyCommand.class,
            BenchCommand.class,
            CommandLine.HelpCommand.class
        })
public final class Main implements Runnable {
    /** Exit code for bad input. */
    public static final int EXIT_BAD_INPUT = 2;

    /** Exit code for an internal failure. */
    public static final int EXIT_INTERNAL = 1;

    @Spec CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getErr());
    }

    public static void main(String[] args) {
        System.exit(run(args));
    }

    /** Runs the command line and returns its exit code (tests call this). */
    public static int run(String... args) {
        return newCommandLine().execute(args);
    }

    static CommandLine newCommandLine() {
        return configure(new CommandLine(new Main()));
    }

    /** Puts mobiface's error handling on a command line (tests run one command with it). */
    static CommandLine configure(CommandLine cl) {
        cl.setCaseInsensitiveEnumValuesAllowed(true);
        cl.setParameterExceptionHandler(Main::badUsage);
        cl.setExecutionExceptionHandler(Main::failed);
        return cl;
    }

    private static int badUsage(CommandLine.ParameterException e, String[] args) {
        PrintWriter err = e.getCommandLine().getErr();
        CommandLine cl = e.getCommandLine();
        String command = cl.getParent() == null ? "mobiface" : "mobiface " + cl.getCommandName();
        err.println(
                "mobiface: command line: "
                        + oneLine(e.getMessage())
                        + " (see '"
                        + command
                        + " --help')");
        err.flush();
        return EXIT_BAD_INPUT;
    }

    private static int failed(Exception e, CommandLine cl, CommandLine.ParseResult parseResult) {
        PrintWriter err = cl.getErr();
        if (e instanceof org.mobiface.emulator.gl.GlUnavailableException) {
            // Not the user's input, but the user's to fix (a display, xvfb-run): one line, exit 2.
            err.println("mobiface: " + oneLine(e.getMessage()));
            err.flush();
            return EXIT_BAD_INPUT;
        }
        InvalidInputException bad = badInput(e);
        if (bad != null) {
            err.println("mobiface: " + bad.getMessage());
            err.flush();
            return EXIT_BAD_INPUT;
        }
        err.println("mobiface: internal error: " + oneLine(String.valueOf(e)));
        if ("1".equals(System.getenv("MOBIFACE_DEBUG"))) {
            e.printStackTrace(err);
        } else {
            err.println("(set MOBIFACE_DEBUG=1 for the stack trace)");
        }
        err.flush();
        return EXIT_INTERNAL;
    }

    private static InvalidInputException badInput(Throwable e) {
        for (Throwable t = e; t != null; t = t.getCause()) {
            if (t instanceof InvalidInputException bad) {
                return bad;
            }
        }
        return null;
    }

    /** The project's folder (the launcher sets mobiface.home): assets/, examples/, docs/. */
    static Path home() {
        String h = System.getProperty("mobiface.home");
        return Paths.get(h == null ? "." : h);
    }

    static String oneLine(String s) {
        return s == null ? "" : s.replace('\n', ' ').replace('\r', ' ');
    }

    /** Version from the jar manifest, or "dev" when run from classes. */
    static final class Version implements CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() {
            String v = Main.class.getPackage().getImplementationVersion();
            return new String[] {"mobiface " + (v == null ? "dev" : v)};
        }
    }
}
