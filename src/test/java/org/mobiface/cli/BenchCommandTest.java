package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.Isolated;

/**
 * {@code mobiface bench render} and {@code bench lod} run and print their tables (figures are not
 * asserted).
 */
@Isolated
class BenchCommandTest {
    @Test
    void benchRenderPrintsARowPerProfileAndGlPath(@TempDir Path work) throws Exception {
        CliProcess p =
                CliProcess.run(
                        work,
                        "bench",
                        "render",
                        "--frames",
                        "3",
                        "--warmup",
                        "1",
                        "--device",
                        "nokia-n95",
                        "--script",
                        Path.of("examples", "paper.xml").toAbsolutePath().toString());
        assertEquals(0, p.exitCode, p.stderr);
        List<String> lines = Arrays.asList(p.out().split("\n"));
        assertTrue(lines.get(0).startsWith("| profile | GL | screen |"), p.out());
        int columns = lines.get(0).split("\\|", -1).length;
        for (String gl : new String[] {"es1", "es2"}) {
            String row =
                    lines.stream()
                            .filter(
                                    l ->
                                            l.startsWith(
                                                    "| nokia-n95 | " + gl + " | 240x320 | fixed |"))
                            .findFirst()
                            .orElseThrow(
                                    () -> new AssertionError("no " + gl + " row:\n" + p.out()));
            assertEquals(columns, row.split("\\|", -1).length, row);
        }
    }

    /**
     * {@code bench startup} with a stand-in launcher: a row for the FreeTTS baseline, one for the
     * same on C1 alone, and the launcher's JSON and TSV rows, each with a positive time and its
     * ratio to the first row.
     */
    @Test
    void benchStartupPrintsTheBaselinesAndEachLaunchersRows(@TempDir Path work) throws Exception {
        Path launcher = work.resolve("fake-mobiface");
        Files.writeString(launcher, "#!/bin/sh\nsleep 0.2\n");
        Files.setPosixFilePermissions(
                launcher, java.nio.file.attribute.PosixFilePermissions.fromString("rwxr-xr-x"));
        CliProcess p =
                CliProcess.run(
                        work,
                        "bench",
                        "startup",
                        "--runs",
                        "1",
                        "--launcher",
                        launcher.toString(),
                        "--script",
                        Path.of("examples", "paper.xml").toAbsolutePath().toString());
        assertEquals(0, p.exitCode, p.stderr);
        List<String> rows =
                Arrays.stream(p.out().split("\n")).filter(l -> l.startsWith("| ")).toList();
        assertEquals(5, rows.size(), p.out());
        assertTrue(rows.get(1).startsWith("| FreeTTS cold start (allocate"), rows.get(1));
        assertTrue(rows.get(2).contains("on C1 alone"), rows.get(2));
        assertTrue(
                rows.get(3).contains(launcher + " timeline SCRIPT -q -o /dev/null"), rows.get(3));
        assertTrue(rows.get(4).contains("--format tsv"), rows.get(4));
        for (String row : rows.subList(1, rows.size())) {
            String[] cells = row.split("\\|");
            assertTrue(Double.parseDouble(cells[3].trim()) > 0, row);
            assertTrue(Double.parseDouble(cells[4].trim()) > 0, row);
        }
        assertEquals("1.00", rows.get(1).split("\\|")[4].trim(), "the baseline is its own unit");

        CliProcess missing =
                CliProcess.run(work, "bench", "startup", "--script", "nowhere.xml", "--runs", "1");
        assertEquals(2, missing.exitCode, missing.stderr);
        assertTrue(missing.stderr.contains("--script: no such file: nowhere.xml"), missing.stderr);
    }

    /**
     * {@code bench lod} end to end at two levels, one child per level: the CSV has a row per level
     * with its real triangle count and positive figures, the chart is a PNG, stdout the table, and
     * the child processes' work folder is gone afterwards.
     */
    @Test
    void benchLodWritesItsCsvChartAndTable(@TempDir Path work) throws Exception {
        long tempsBefore = benchTemps();
        CliProcess p =
                CliProcess.run(
                        work,
                        "bench",
                        "lod",
                        "-t",
                        "137,304",
                        "--runs",
                        "1",
                        "--csv",
                        "f.csv",
                        "--chart",
                        "f.png",
                        "--script",
                        Path.of("examples", "paper.xml").toAbsolutePath().toString());
        assertEquals(0, p.exitCode, p.stderr);
        List<String> csv = Files.readAllLines(work.resolve("f.csv"));
        assertEquals("triangles,target,vertices,memoryBytes,startupMillis,fps", csv.get(0));
        assertEquals(3, csv.size(), csv.toString());
        for (int i = 1; i < csv.size(); i++) {
            String[] f = csv.get(i).split(",");
            assertEquals(i == 1 ? "137" : "304", f[1], csv.get(i));
            int triangles = Integer.parseInt(f[0]);
            // Best effort near the target (the simplifier may stop a few triangles above it).
            int target = Integer.parseInt(f[1]);
            assertTrue(Math.abs(triangles - target) <= target / 10, csv.get(i));
            assertTrue(Double.parseDouble(f[4]) > 0 && Double.parseDouble(f[5]) > 0, csv.get(i));
        }
        BufferedImage chart = ImageIO.read(work.resolve("f.png").toFile());
        assertEquals(800, chart.getWidth());
        assertTrue(p.out().contains("| 137 |") && p.out().contains("| 304 |"), p.out());
        // The start-up goal's baseline in the same rounds, and each level's ratio to it.
        java.util.regex.Matcher baseline =
                java.util.regex.Pattern.compile("FreeTTS cold start .*: (\\d+) ms")
                        .matcher(p.out());
        assertTrue(baseline.find(), p.out());
        double freetts = Double.parseDouble(baseline.group(1));
        assertTrue(freetts > 0, p.out());
        // The children start as the launcher starts a command, from a class-data archive, where
        // CDS can make one: the launcher's jar, not the build folders the tests run from.
        assertTrue(
                p.out().contains("children without a class-data archive (CDS archives jars only"),
                p.out());
        assertTrue(BenchLodCommand.jarsOnly("/a/mobiface.jar:/b/lib/x.jar"));
        assertFalse(BenchLodCommand.jarsOnly("/a/classes:/b/lib/x.jar"));
        for (String row : p.out().split("\n")) {
            if (row.startsWith("| 137 |") || row.startsWith("| 304 |")) {
                String[] cells = row.split("\\|");
                double startup = Double.parseDouble(cells[5].trim());
                double ratio = Double.parseDouble(cells[6].trim());
                assertEquals(startup / freetts, ratio, 0.01 + startup / freetts * 0.01, row);
            }
        }
        assertEquals(tempsBefore, benchTemps(), "the children's work folder is removed");
    }

    private static long benchTemps() throws java.io.IOException {
        try (var s = Files.list(Path.of(System.getProperty("java.io.tmpdir")))) {
            return s.filter(f -> f.getFileName().toString().startsWith("mobiface-bench-lod"))
                    .count();
        }
    }

    @Test
    void benchRenderRefusesABadFrameCount(@TempDir Path work) throws Exception {
        CliProcess p = CliProcess.run(work, "bench", "render", "--frames", "0");
        assertEquals(2, p.exitCode, p.stderr);
        assertEquals(1, p.errLines().size(), p.stderr);
    }
}
