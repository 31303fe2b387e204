package org.mobiface.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.mobiface.cli.CliProcess;

/**
 * A short coverage-guided fuzzing run of every reader, each in a JVM of its own (Jazzer fuzzes one
 * test per JVM) with a 256 MB heap and {@code JAZZER_FUZZ=1}, starting from the committed inputs. A
 * finding fails the test and names the crashing input, saved in the run's folder {@code
 * target/fuzz/<target>/} (move it into the target's inputs directory with the fix: it becomes a
 * regression test). Executions and executions per second go to {@code target/fuzz/summary.tsv}.
 *
 * <p>{@code -Dmobiface.fuzz.duration=1h} fuzzes for as long as one likes, {@code
 * -Dmobiface.fuzz.targets=ScriptParserFuzzTest#script,...} picks targets (docs/fuzzing.md).
 */
class FuzzBudgetTest {
    /** Every reader's fuzz test, as {@code Class#method} in this package. */
    static final List<String> TARGETS =
            Arrays.asList(
                    "ScriptParserFuzzTest#script",
                    "VisemeTableFuzzTest#table",
                    "DeviceProfileFuzzTest#profile",
                    "RoleMappingFuzzTest#mapping",
                    "GltfReaderFuzzTest#json",
                    "GltfReaderFuzzTest#glb",
                    "ObjSetFuzzTest#objSet",
                    "BinaryModelFuzzTest#mfm",
                    "MeshoptDecoderFuzzTest#stream",
                    "ImageTextureFuzzTest#image");

    private static final String DURATION = System.getProperty("mobiface.fuzz.duration", "15s");

    private static final Pattern DONE = Pattern.compile("Done (\\d+) runs in (\\d+) second");

    static Stream<String> targets() {
        String only = System.getProperty("mobiface.fuzz.targets", "");
        return only.isEmpty() ? TARGETS.stream() : Arrays.stream(only.split(","));
    }

    @ParameterizedTest
    @MethodSource("targets")
    void fuzzesWithoutAFinding(String target) throws IOException, InterruptedException {
        Path work = Path.of("target", "fuzz", target.replace('#', '-')).toAbsolutePath();
        Files.createDirectories(work);
        CliProcess r =
                CliProcess.java(
                        FuzzOne.class,
                        List.of(
                                "-Xmx256m",
                                "-XX:-OmitStackTraceInFastThrow",
                                "-Djava.awt.headless=true",
                                "-Djazzer.max_duration=" + DURATION),
                        work,
                        Map.of("JAZZER_FUZZ", "1"),
                        seconds(DURATION) + 600,
                        getClass().getPackageName() + "." + target);
        String crashes;
        try (Stream<Path> files = Files.list(work)) {
            crashes =
                    files.map(p -> p.getFileName().toString())
                            .filter(n -> n.startsWith("crash-") || n.startsWith("timeout-"))
                            .collect(Collectors.joining(", "));
        }
        assertEquals(
                0,
                r.exitCode,
                target
                        + " found a bug; inputs in "
                        + work
                        + ": "
                        + crashes
                        + "\n"
                        + tail(r.stderr + new String(r.stdout, StandardCharsets.UTF_8), 60));
        Matcher m = DONE.matcher(r.stderr + new String(r.stdout, StandardCharsets.UTF_8));
        assertTrue(m.find(), target + " did not fuzz: " + tail(r.stderr, 40));
        long runs = Long.parseLong(m.group(1));
        long secs = Math.max(1, Long.parseLong(m.group(2)));
        Files.writeString(
                work.getParent().resolve("summary.tsv"),
                String.format(
                        Locale.ROOT,
                        "%s\t%d runs\t%d s\t%d exec/s%n",
                        target,
                        runs,
                        secs,
                        runs / secs),
                StandardOpenOption.CREATE,
                StandardOpenOption.APPEND);
        assertTrue(runs > 0, target + " executed nothing");
    }

    /** Jazzer's duration strings as used here: {@code 15s}, {@code 10m}, {@code 1h}. */
    static long seconds(String duration) {
        Matcher m = Pattern.compile("(\\d+)\\s*([smh])").matcher(duration.trim());
        long total = 0;
        while (m.find()) {
            long n = Long.parseLong(m.group(1));
            total +=
                    switch (m.group(2)) {
                        case "h" -> n * 3600;
                        case "m" -> n * 60;
                        default -> n;
                    };
        }
        return total;
    }

    private static String tail(String s, int lines) {
        String[] l = s.split("\n");
        return String.join("\n", Arrays.asList(l).subList(Math.max(0, l.length - lines), l.length));
    }
}
