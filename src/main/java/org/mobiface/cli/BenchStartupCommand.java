package org.mobiface.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.Callable;
import org.mobiface.bench.StartupMeasure;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.script.Script;
import org.mobiface.core.script.ScriptParser;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code mobiface bench startup}: the whole-process time of {@code mobiface timeline} through the
 * launcher, as a ratio to FreeTTS's own cold start (allocate kevin16, speak the same words) in the
 * same run.
 */
@Command(
        name = "startup",
        mixinStandardHelpOptions = true,
        description = {
            "Times 'mobiface timeline' as a user runs it (the launcher, a fresh JVM) against"
                    + " FreeTTS's own cold start: a fresh JVM that allocates kevin16 and speaks"
                    + " the same words, nothing of mobiface. The processes take turns; medians and"
                    + " ratios to the FreeTTS baseline, as Markdown.",
            "With --launcher, another build's launcher (a copy of main's, say) is timed against the"
                    + " same baseline in the same rounds, for a before and after; repeat it to"
                    + " time several."
        })
final class BenchStartupCommand implements Callable<Integer> {
    @Option(
            names = "--runs",
            defaultValue = "7",
            description = "Measured rounds (median reported; default ${DEFAULT-VALUE}).")
    int runs;

    @Option(
            names = "--launcher",
            paramLabel = "FILE",
            description =
                    "A mobiface launcher to time; repeat to time several builds in the same rounds"
                            + " (default: this build's ./mobiface).")
    List<Path> launchers;

    @Option(
            names = "--script",
            paramLabel = "FILE",
            description = "Script to speak (default: examples/paper.xml).")
    Path script;

    @Override
    public Integer call() throws Exception {
        if (runs < 1 || runs > 100) {
            throw InvalidInputException.inField("command line", "--runs", "expected 1 to 100");
        }
        Path sample = script != null ? script : Main.home().resolve("examples/paper.xml");
        if (!Files.isRegularFile(sample)) {
            throw InvalidInputException.inField(
                    "command line", "--script", "no such file: " + sample);
        }
        Script parsed = ScriptParser.parse(sample.toString(), Files.readAllBytes(sample));
        List<Path> runs0 =
                launchers != null ? launchers : Arrays.asList(Main.home().resolve("mobiface"));
        String java = Paths.get(System.getProperty("java.home"), "bin", "java").toString();
        // The class path this JVM runs on: the jar under the launcher, the build folders in tests.
        String jar = System.getProperty("java.class.path");
        String s = sample.toAbsolutePath().toString();
        List<String> names = new ArrayList<>();
        List<List<String>> commands = new ArrayList<>();
        names.add("FreeTTS cold start (allocate kevin16, speak), the baseline");
        commands.add(StartupMeasure.freettsColdStart(java, jar, parsed.spokenText()));
        // The launcher runs timeline on C1 alone; the same flag on the baseline shows what of the
        // gain is the flag's, so the ratio can be read against either.
        names.add("FreeTTS cold start on C1 alone (-XX:TieredStopAtLevel=1, the launcher's flag)");
        List<String> c1 =
                new ArrayList<>(StartupMeasure.freettsColdStart(java, jar, parsed.spokenText()));
        c1.add(1, "-XX:TieredStopAtLevel=1");
        commands.add(c1);
        for (Path run : runs0) {
            if (!Files.isExecutable(run)) {
                throw InvalidInputException.inField(run.toString(), "--launcher", "not executable");
            }
            String l = run.toAbsolutePath().toString();
            names.add("`" + l + " timeline SCRIPT -q -o /dev/null` (JSON, mouth measured)");
            commands.add(Arrays.asList(l, "timeline", s, "-q", "-o", "/dev/null"));
            names.add("`" + l + " timeline SCRIPT -q --format tsv -o /dev/null`");
            commands.add(
                    Arrays.asList(l, "timeline", s, "-q", "--format", "tsv", "-o", "/dev/null"));
        }
        StartupMeasure.Result r = StartupMeasure.measure(names, commands, runs);

        BenchCommand.PrintFormat out = new BenchCommand.PrintFormat();
        out.line("| process | first run (s) | median of %d (s) | ÷ FreeTTS cold start |", runs);
        out.line("|---|---|---|---|");
        for (int c = 0; c < names.size(); c++) {
            out.line(
                    "| %s | %.3f | %.3f | %.2f |",
                    names.get(c), r.firstRun[c], r.median(c), r.ratio(c));
        }
        out.line("");
        out.line("script %s; load average at the end: %s", s, loadAverage());
        return 0;
    }

    private static String loadAverage() {
        try {
            return Files.readString(Paths.get("/proc/loadavg")).trim();
        } catch (java.io.IOException e) {
            return String.format(
                    java.util.Locale.ROOT,
                    "%.2f",
                    java.lang.management.ManagementFactory.getOperatingSystemMXBean()
                            .getSystemLoadAverage());
        }
    }
}
