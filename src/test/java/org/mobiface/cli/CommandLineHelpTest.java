package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import picocli.CommandLine;

/**
 * The command line's own words: usage errors point to the help of the command typed (nested ones
 * whole), a misspelt option or command gets the nearest real one, help summaries are whole
 * sentences and no help page makes picocli warn.
 */
class CommandLineHelpTest {
    @TempDir Path dir;

    static Stream<Arguments> usageErrors() {
        return Stream.of(
                Arguments.of(
                        new String[] {"model", "info", "--bogus"}, "'mobiface model info --help'"),
                Arguments.of(
                        new String[] {"model", "convert", "default"},
                        "'mobiface model convert --help'"),
                Arguments.of(
                        new String[] {"bench", "lod", "--runs"}, "'mobiface bench lod --help'"),
                Arguments.of(new String[] {"timeline", "--txt", "Hi."}, "did you mean --text?"),
                Arguments.of(
                        new String[] {"render", "--fsp", "3", "-o", "x.mp4"},
                        "did you mean --fps?"),
                Arguments.of(new String[] {"bench", "lod", "--run", "3"}, "did you mean --runs?"),
                Arguments.of(new String[] {"simplfy"}, "did you mean simplify"),
                Arguments.of(new String[] {"model", "inf"}, "did you mean info?"));
    }

    @ParameterizedTest
    @MethodSource("usageErrors")
    void usageErrorsNameTheRealCommandAndTheNearestSpelling(String[] args, String expected)
            throws IOException, InterruptedException {
        CliProcess r = CliProcess.run(dir, args);
        assertEquals(2, r.exitCode, r.stderr);
        assertEquals(1, r.errLines().size(), r.stderr);
        assertTrue(r.errLines().get(0).contains(expected), r.stderr);
    }

    @Test
    void aWordFarFromEveryNameGetsNoGuess() throws IOException, InterruptedException {
        CliProcess r = CliProcess.run(dir, "timeline", "--frobnicate");
        assertEquals(2, r.exitCode, r.stderr);
        assertTrue(!r.stderr.contains("did you mean"), r.stderr);
    }

    /** Every command and subcommand, depth first. */
    private static List<CommandLine> everyCommand() {
        List<CommandLine> all = new ArrayList<>();
        collect(Main.newCommandLine(), all);
        return all;
    }

    private static void collect(CommandLine cl, List<CommandLine> all) {
        all.add(cl);
        cl.getSubcommands().values().forEach(c -> collect(c, all));
    }

    @Test
    void everyDescriptionIsWholeSentencesAndTheSummaryLineToo() {
        for (CommandLine cl : everyCommand()) {
            String name = cl.getCommandSpec().qualifiedName();
            String[] description = cl.getCommandSpec().usageMessage().description();
            assertTrue(description.length > 0, name + " has a description");
            for (String text : description) {
                String paragraph = text.replaceAll("^(%n)+|(%n)+$", "");
                // Each element is a paragraph of its own; the first is the summary a parent's
                // command list shows, so none may stop mid-sentence.
                assertTrue(
                        Character.isUpperCase(paragraph.charAt(0)) && paragraph.endsWith("."),
                        name + ": not a whole sentence: '" + paragraph + "'");
            }
        }
    }

    @Test
    void noHelpPageWarns() {
        // picocli reports a bad format string (an unescaped %) on System.err while rendering.
        java.io.PrintStream saved = System.err;
        java.io.ByteArrayOutputStream warnings = new java.io.ByteArrayOutputStream();
        try {
            System.setErr(
                    new java.io.PrintStream(
                            warnings, true, java.nio.charset.StandardCharsets.UTF_8));
            for (CommandLine cl : everyCommand()) {
                if (cl.getCommandSpec().userObject() instanceof CommandLine.HelpCommand) {
                    continue; // picocli's own, and it prints itself
                }
                String help = cl.getUsageMessage();
                assertTrue(help.startsWith("Usage: " + cl.getCommandSpec().qualifiedName()), help);
            }
        } finally {
            System.setErr(saved);
        }
        assertEquals("", warnings.toString(java.nio.charset.StandardCharsets.UTF_8));
    }

    @Test
    void simplifyHelpThroughTheRealProcessPrintsNoWarning()
            throws IOException, InterruptedException {
        CliProcess r = CliProcess.run(dir, "simplify", "--help");
        assertEquals(0, r.exitCode, r.stderr);
        assertEquals("", r.stderr);
        assertTrue(r.out().contains("% of its"), r.out());
    }
}
