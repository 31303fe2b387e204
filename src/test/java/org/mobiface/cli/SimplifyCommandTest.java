package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mobiface.export.ModelFiles;

/** {@code mobiface simplify} as a user runs it: levels, the report, and bad models. */
class SimplifyCommandTest {
    @TempDir Path dir;

    /** An n x n grid of quads in the z = 0 plane as OBJ text, plus extra lines. */
    static String grid(int n, String extra) {
        StringBuilder sb = new StringBuilder();
        for (int y = 0; y <= n; y++) {
            for (int x = 0; x <= n; x++) {
                sb.append("v ").append(x).append(' ').append(y).append(" 0\n");
            }
        }
        for (int y = 0; y < n; y++) {
            for (int x = 0; x < n; x++) {
                int a = y * (n + 1) + x + 1;
                sb.append("f ").append(a).append(' ').append(a + 1).append(' ');
                sb.append(a + n + 2).append('\n');
                sb.append("f ").append(a).append(' ').append(a + n + 2).append(' ');
                sb.append(a + n + 1).append('\n');
            }
        }
        return sb.append(extra).toString();
    }

    private Path obj(String name, String text) throws Exception {
        Path p = dir.resolve(name);
        Files.write(p, text.getBytes(StandardCharsets.UTF_8));
        return p;
    }

    @Test
    void writesOneLevelPerCountAndAReport() throws Exception {
        Path model = obj("sheet.obj", grid(12, ""));
        Path out = dir.resolve("out");
        CliProcess r =
                CliProcess.run(
                        dir,
                        "simplify",
                        model.toString(),
                        "-t",
                        "100,40",
                        "-o",
                        out.toString(),
                        "--report",
                        out.resolve("report.json").toString(),
                        "--samples",
                        "500");
        assertEquals(0, r.exitCode, r.stderr);
        JsonNode report = new ObjectMapper().readTree(out.resolve("report.json").toFile());
        assertEquals(288, report.get("triangles").asInt());
        assertFalse(report.get("interiorError").asBoolean());
        JsonNode levels = report.get("levels");
        assertEquals(2, levels.size());
        assertEquals(100, levels.get(0).get("target").asInt());
        assertEquals(100, levels.get(0).get("triangles").asInt());
        assertTrue(levels.get(1).get("memoryBytes").asLong() > 0);
        assertEquals("base", levels.get(0).get("poses").get(0).get("pose").asText());
        assertTrue(levels.get(0).get("poses").get(0).get("hausdorffPercent").asDouble() < 1e-3);
        assertEquals(
                40,
                ModelFiles.read(out.resolve("sheet-40.mfm"), new java.util.ArrayList<>())
                        .base()
                        .triangleCount());
    }

    /** --place names the parts whose free vertices go to the quadric's optimum; the report says. */
    /** {@code simplify MODEL -t 40 -o OUT --report OUT/report.json --samples 200 EXTRA...}. */
    private CliProcess simplifyTo40(Path model, Path out, String... extra) throws Exception {
        List<String> args =
                new java.util.ArrayList<>(
                        List.of(
                                "simplify",
                                model.toString(),
                                "-t",
                                "40",
                                "-o",
                                out.toString(),
                                "--report",
                                out.resolve("report.json").toString(),
                                "--samples",
                                "200"));
        args.addAll(List.of(extra));
        return CliProcess.run(dir, args.toArray(new String[0]));
    }

    /** --interior charges collapses for the points they leave off the new triangles; reported. */
    @Test
    void interiorErrorIsReported() throws Exception {
        Path model = obj("sheet.obj", grid(12, ""));
        Path out = dir.resolve("interior");
        CliProcess r = simplifyTo40(model, out, "--interior");
        assertEquals(0, r.exitCode, r.stderr);
        JsonNode report = new ObjectMapper().readTree(out.resolve("report.json").toFile());
        assertTrue(report.get("interiorError").asBoolean());
        assertEquals(40, report.get("levels").get(0).get("triangles").asInt());
        assertTrue(Files.isRegularFile(out.resolve("sheet-40.mfm")));
    }

    /** The vertices of a dome of height 3 over the (n + 1)² grid points of {@link #grid}. */
    private static String dome(int n) {
        StringBuilder dome = new StringBuilder();
        for (int y = 0; y <= n; y++) {
            for (int x = 0; x <= n; x++) {
                double z = 3 * Math.sin(Math.PI * x / n) * Math.sin(Math.PI * y / n);
                dome.append("v ").append(x).append(' ').append(y).append(' ').append(z);
                dome.append('\n');
            }
        }
        return dome.toString();
    }

    /**
     * --fit moves the level's vertices toward the model's surface: on a dome, reported, with a
     * lower RMS distance than the same level unfitted.
     */
    @Test
    void fitIsReportedAndBringsTheLevelCloser() throws Exception {
        JsonNode[] levels = domeWithAndWithout("--fit", "fit");
        double before = levels[0].get("poses").get(0).get("rmsPercent").asDouble();
        double after = levels[1].get("poses").get(0).get("rmsPercent").asDouble();
        assertTrue(after < 0.8 * before, "RMS " + before + " -> " + after);
    }

    /**
     * --swap turns the diagonals of the level's quads to follow the model's surface: on the dome,
     * reported, and the level's worst distance is lower than without.
     */
    @Test
    void swapIsReportedAndBringsTheLevelCloser() throws Exception {
        JsonNode[] levels = domeWithAndWithout("--swap", "swap");
        double before = levels[0].get("worstHausdorffPercent").asDouble();
        double after = levels[1].get("worstHausdorffPercent").asDouble();
        assertTrue(after < before, "worst " + before + " -> " + after);
    }

    /**
     * The dome simplified to 40 triangles without and with {@code flag}: each report's level, the
     * report's {@code field} saying whether the flag was on.
     */
    private JsonNode[] domeWithAndWithout(String flag, String field) throws Exception {
        Path model = obj("dome.obj", dome(12) + grid(12, "").replaceAll("(?m)^v .*\n", ""));
        JsonNode[] levels = new JsonNode[2];
        for (int i = 0; i < 2; i++) {
            Path out = dir.resolve(field + i);
            CliProcess r = i == 0 ? simplifyTo40(model, out) : simplifyTo40(model, out, flag);
            assertEquals(0, r.exitCode, r.stderr);
            JsonNode report = new ObjectMapper().readTree(out.resolve("report.json").toFile());
            assertEquals(i == 1, report.get(field).asBoolean());
            levels[i] = report.get("levels").get(0);
            assertEquals(40, levels[i].get("triangles").asInt());
        }
        return levels;
    }

    @Test
    void placementInANamedPartIsReported() throws Exception {
        Path model = obj("sheet.obj", grid(12, ""));
        String part =
                ModelFiles.read(model, new java.util.ArrayList<>()).base().parts().get(0).name();
        Path out = dir.resolve("placed");
        CliProcess r = simplifyTo40(model, out, "--place", part);
        assertEquals(0, r.exitCode, r.stderr);
        JsonNode report = new ObjectMapper().readTree(out.resolve("report.json").toFile());
        assertEquals(1, report.get("placedParts").size());
        assertEquals(part, report.get("placedParts").get(0).asText());
        assertEquals(40, report.get("levels").get(0).get("triangles").asInt());
    }

    @Test
    void aCountBelowWhatTheMeshCanReachIsABestEffortNote() throws Exception {
        // a closed octahedron: the link condition keeps a closed part at 4 triangles or more
        String octahedron =
                "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
                        + "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\n"
                        + "f 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";
        Path model = obj("octahedron.obj", octahedron);
        CliProcess r =
                CliProcess.run(
                        dir,
                        "simplify",
                        model.toString(),
                        "-t",
                        "1",
                        "-o",
                        "out",
                        "--samples",
                        "100");
        assertEquals(0, r.exitCode, r.stderr);
        assertTrue(r.stderr.contains("note: best effort"), r.stderr);
    }

    @Test
    void nonManifoldEdgesAreKeptWithANote() throws Exception {
        // a fin: a third triangle on the grid's interior edge between vertices 9 and 17
        String fin = "v 1 1 1\nf 9 17 50\n";
        Path model = obj("fin.obj", grid(6, fin));
        CliProcess r =
                CliProcess.run(
                        dir,
                        "simplify",
                        model.toString(),
                        "-t",
                        "20",
                        "-o",
                        "out",
                        "--samples",
                        "100");
        assertEquals(0, r.exitCode, r.stderr);
        assertTrue(r.stderr.contains("non-manifold"), r.stderr);
    }

    @Test
    void badInputIsExitTwoWithOneLine() throws Exception {
        Path sheet = obj("sheet.obj", grid(3, ""));
        Path degenerate = obj("degenerate.obj", grid(3, "f 1 2 3\n"));
        Path outOfRange = obj("range.obj", grid(3, "f 1 2 99\n"));
        List<String[]> cases =
                List.of(
                        new String[] {"simplify", sheet.toString(), "-t", "0", "-o", "o"},
                        new String[] {"simplify", sheet.toString(), "-t", "x", "-o", "o"},
                        new String[] {
                            "simplify", sheet.toString(), "-t", "9", "-o", "o", "--format", "gif"
                        },
                        new String[] {
                            "simplify", sheet.toString(), "-t", "9", "-o", "o", "--place", "nosuch"
                        },
                        new String[] {"simplify", degenerate.toString(), "-t", "9", "-o", "o"},
                        new String[] {"simplify", outOfRange.toString(), "-t", "9", "-o", "o"},
                        new String[] {
                            "simplify", dir.resolve("none.glb").toString(), "-t", "9", "-o", "o"
                        });
        for (String[] args : cases) {
            CliProcess r = CliProcess.run(dir, args);
            String what = String.join(" ", args) + ": " + r.stderr;
            assertEquals(2, r.exitCode, what);
            assertEquals(1, r.errLines().size(), what);
            assertFalse(r.stderr.contains("Exception"), what);
        }
    }
}
