package org.mobiface.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.mobiface.core.InvalidInputException;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;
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
        })
public final class Main implements Runnable {
    /**
     * The subcommands, in the order {@code --help} lists them. Added in code rather than in the
     * annotation so that a run of one command builds only that one (see {@link #commandLineFor}).
     */
    private static final Class<?>[] COMMANDS = {
        TimelineCommand.class,
        RhubarbCommand.class,
        RenderCommand.class,
        SayCommand.class,
        ModelCommand.class,
        SimplifyCommand.class,
        ExportCommand.class,
        ServeCommand.class,
        BenchCommand.class,
        CommandLine.HelpCommand.class
    };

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
        preallocateVoice(args);
        System.exit(run(args));
    }

    /** The commands that speak a script with FreeTTS unless told otherwise. */
    private static final List<String> SPEAKING =
            Arrays.asList("timeline", "say", "render", "export");

    /**
     * Starts allocating FreeTTS's kevin16 while the command line, the script and the model are read
     * ({@link FreeTTSSynthesizer#preallocate}), when the command speaks and nothing on its command
     * line chooses another voice or a recording or asks for help. Only from {@code main}: a JVM
     * that runs commands in-process (the tests) allocates as it always did.
     */
    static void preallocateVoice(String[] args) {
        if (speaksWithKevin16(args)) {
            FreeTTSSynthesizer.preallocate(FreeTTSSynthesizer.DEFAULT_VOICE);
        }
    }

    /** Whether a command line will speak with FreeTTS's kevin16, as far as it shows. */
    static boolean speaksWithKevin16(String... args) {
        if (args.length < 2 || !SPEAKING.contains(args[0])) {
            return false;
        }
        for (String a : args) {
            if (a.startsWith("--lang")
                    || a.startsWith("--voice")
                    || a.startsWith("--audio")
                    || a.equals("--help")
                    || a.equals("-h")
                    || a.equals("--version")
                    || a.equals("-V")) {
                return false;
            }
        }
        return true;
    }

    /** Runs the command line and returns its exit code (tests call this). */
    public static int run(String... args) {
        return commandLineFor(args).execute(args);
    }

    /** The whole command tree: every command, as {@code --help} and {@code help} show it. */
    static CommandLine newCommandLine() {
        CommandLine cl = new CommandLine(new Main());
        for (Class<?> c : COMMANDS) {
            cl.addSubcommand(c);
        }
        return configure(cl);
    }

    /**
     * The tree a run needs: when the first argument names a command, only that command (with its
     * own subcommands). picocli instantiates every command of a tree and their options, mixins and
     * static state when it builds one, about half a second of a cold JVM's class loading (model's
     * Jackson mapper, bench's JMH, render's GL types) that {@code mobiface timeline} never uses.
     * Anything else (no arguments, {@code --help}, {@code help}, a misspelt command, which gets
     * suggestions from the full list) gets the whole tree. Parsing, help and errors of the named
     * command are the same either way: its spec is the same.
     */
    static CommandLine commandLineFor(String... args) {
        if (args.length > 0) {
            for (Class<?> c : COMMANDS) {
                if (c != CommandLine.HelpCommand.class
                        && c.getAnnotation(Command.class).name().equals(args[0])) {
                    CommandLine cl = new CommandLine(new Main());
                    cl.addSubcommand(c);
                    return configure(cl);
                }
            }
        }
        return newCommandLine();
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
        // The command as typed, nested ones whole ("mobiface model info").
        String command = e.getCommandLine().getCommandSpec().qualifiedName();
        err.println(
                "mobiface: command line: "
                        + oneLine(e.getMessage())
                        + suggestion(e)
                        + " (see '"
                        + command
                        + " --help')");
        err.flush();
        return EXIT_BAD_INPUT;
    }

    /**
     * The nearest options or commands to a misspelt one, as "; did you mean X?"; empty when none is
     * near. picocli's own ranking comes first; it matches shared letter pairs, so it misses a
     * dropped letter in a short name ({@code --txt}), which the edit distance then catches.
     */
    static String suggestion(CommandLine.ParameterException e) {
        if (!(e instanceof CommandLine.UnmatchedArgumentException u)
                || u.getUnmatched().isEmpty()) {
            return "";
        }
        List<String> s = u.getSuggestions();
        if (s.isEmpty()) {
            s = nearest(u.getUnmatched().get(0), e.getCommandLine().getCommandSpec());
        }
        if (s.isEmpty()) {
            return "";
        }
        return "; did you mean " + String.join(" or ", s.subList(0, Math.min(3, s.size()))) + "?";
    }

    /** Option and command names within two edits (and a third of the word) of {@code typed}. */
    private static List<String> nearest(String typed, CommandLine.Model.CommandSpec spec) {
        List<String> names = new ArrayList<>();
        if (typed.startsWith("-")) {
            for (CommandLine.Model.OptionSpec o : spec.options()) {
                names.addAll(Arrays.asList(o.names()));
            }
        } else {
            names.addAll(spec.subcommands().keySet());
        }
        int limit = Math.min(2, Math.max(1, typed.replace("-", "").length() / 3));
        List<String> near = new ArrayList<>();
        for (int d = 1; d <= limit && near.isEmpty(); d++) {
            for (String n : names) {
                if (editDistance(typed, n) == d) {
                    near.add(n);
                }
            }
        }
        return near;
    }

    /**
     * Edit distance counting insertions, deletions, substitutions and swaps of two neighbours
     * (optimal string alignment): {@code --fsp} is one edit from {@code --fps}.
     */
    static int editDistance(String a, String b) {
        int[][] d = new int[a.length() + 1][b.length() + 1];
        for (int i = 0; i <= a.length(); i++) {
            d[i][0] = i;
        }
        for (int j = 0; j <= b.length(); j++) {
            d[0][j] = j;
        }
        for (int i = 1; i <= a.length(); i++) {
            for (int j = 1; j <= b.length(); j++) {
                int cost = a.charAt(i - 1) == b.charAt(j - 1) ? 0 : 1;
                d[i][j] = Math.min(d[i - 1][j - 1] + cost, Math.min(d[i - 1][j], d[i][j - 1]) + 1);
                if (i > 1
                        && j > 1
                        && a.charAt(i - 1) == b.charAt(j - 2)
                        && a.charAt(i - 2) == b.charAt(j - 1)) {
                    d[i][j] = Math.min(d[i][j], d[i - 2][j - 2] + 1);
                }
            }
        }
        return d[a.length()][b.length()];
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
