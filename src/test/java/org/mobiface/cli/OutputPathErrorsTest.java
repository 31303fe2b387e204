package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;
import java.util.TreeSet;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Every writer, through the real process, given an output it cannot write: a folder where a file is
 * wanted (or a file where a folder is), a path under a missing folder, an unwritable folder. Each
 * is the user's to fix: exit 2, one line naming the path (and which folder is missing), no stack
 * trace, no missing folder created, no temporary file left, nothing else written.
 */
class OutputPathErrorsTest {
    @TempDir Path dir;

    @BeforeEach
    void layout() throws IOException {
        Files.createDirectory(dir.resolve("adir"));
        Files.createDirectory(dir.resolve("clip.mp4"));
        Files.createDirectory(dir.resolve("head.glb"));
        Files.writeString(dir.resolve("afile.txt"), "a file\n");
        Path ro = Files.createDirectory(dir.resolve("ro"));
        Files.setPosixFilePermissions(ro, PosixFilePermissions.fromString("r-xr-xr-x"));
    }

    static Stream<Arguments> writers() {
        String isFolder = "is a folder";
        String notFolder = "is not a folder";
        String missing = "folder missing/sub does not exist";
        String readOnly = "folder ro is not writable";
        return Stream.of(
                args("timeline -o folder", isFolder, "timeline", "--text", "Hi.", "-o", "adir"),
                args(
                        "timeline --wav folder",
                        isFolder,
                        "timeline",
                        "--text",
                        "Hi.",
                        "--wav",
                        "adir"),
                args(
                        "timeline -o missing",
                        missing,
                        "timeline",
                        "--text",
                        "Hi.",
                        "-o",
                        "missing/sub/x.json"),
                args(
                        "timeline --wav missing",
                        missing,
                        "timeline",
                        "--text",
                        "Hi.",
                        "--wav",
                        "missing/sub/x.wav"),
                args(
                        "timeline -o read-only",
                        readOnly,
                        "timeline",
                        "--text",
                        "Hi.",
                        "-o",
                        "ro/x.json"),
                args("render -o folder", isFolder, "render", "--text", "Hi.", "-o", "clip.mp4"),
                args(
                        "render -o missing",
                        missing,
                        "render",
                        "--text",
                        "Hi.",
                        "-o",
                        "missing/sub/x.mp4"),
                args("render -o read-only", readOnly, "render", "--text", "Hi.", "-o", "ro/x.mp4"),
                args(
                        "render --wav folder",
                        isFolder,
                        "render",
                        "--text",
                        "Hi.",
                        "-o",
                        "x.mp4",
                        "--wav",
                        "adir"),
                args(
                        "render --frames file",
                        notFolder,
                        "render",
                        "--text",
                        "Hi.",
                        "-o",
                        "x.mp4",
                        "--frames",
                        "afile.txt"),
                args(
                        "render --frames missing",
                        missing,
                        "render",
                        "--text",
                        "Hi.",
                        "-o",
                        "x.mp4",
                        "--frames",
                        "missing/sub/frames"),
                args("simplify -o file", notFolder, "simplify", "-t", "100", "-o", "afile.txt"),
                args(
                        "simplify -o missing",
                        missing,
                        "simplify",
                        "-t",
                        "100",
                        "-o",
                        "missing/sub/lod"),
                args("simplify -o read-only", readOnly, "simplify", "-t", "100", "-o", "ro/lod"),
                args(
                        "simplify --report folder",
                        isFolder,
                        "simplify",
                        "-t",
                        "100",
                        "-o",
                        "lod",
                        "--report",
                        "adir"),
                args(
                        "simplify --report missing",
                        missing,
                        "simplify",
                        "-t",
                        "100",
                        "-o",
                        "lod",
                        "--report",
                        "missing/sub/r.json"),
                args(
                        "model convert to folder",
                        isFolder,
                        "model",
                        "convert",
                        "default",
                        "head.glb"),
                args(
                        "model convert missing",
                        missing,
                        "model",
                        "convert",
                        "default",
                        "missing/sub/x.mfm"),
                args(
                        "model convert objset missing",
                        missing,
                        "model",
                        "convert",
                        "default",
                        "missing/sub/set"),
                args(
                        "model convert objset onto file",
                        notFolder,
                        "model",
                        "convert",
                        "default",
                        "afile.txt",
                        "--format",
                        "objset"),
                args(
                        "model convert read-only",
                        readOnly,
                        "model",
                        "convert",
                        "default",
                        "ro/x.mfm"),
                args("model sheet -o folder", isFolder, "model", "sheet", "-o", "adir"),
                args(
                        "model sheet -o missing",
                        missing,
                        "model",
                        "sheet",
                        "-o",
                        "missing/sub/s.png"),
                args("model assets -o missing", missing, "model", "assets", "-o", "missing/sub/a"),
                args("model assets -o file", notFolder, "model", "assets", "-o", "afile.txt"),
                args("bench lod --csv folder", isFolder, "bench", "lod", "--csv", "adir"),
                args(
                        "bench lod --chart missing",
                        missing,
                        "bench",
                        "lod",
                        "--csv",
                        "x.csv",
                        "--chart",
                        "missing/sub/c.png"));
    }

    private static Arguments args(String name, String expected, String... argv) {
        return Arguments.of(name, expected, argv);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("writers")
    void exitsTwoWithOneLineAndLeavesNothing(String name, String expected, String[] argv)
            throws IOException, InterruptedException {
        TreeSet<String> before = tree();
        CliProcess r = CliProcess.runUnprivileged(dir, argv);
        assertEquals(2, r.exitCode, name + ": " + r.stderr);
        List<String> lines = r.errLines();
        assertEquals(1, lines.size(), name + " prints one line: " + r.stderr);
        assertTrue(lines.get(0).startsWith("mobiface: "), lines.get(0));
        assertTrue(lines.get(0).contains(expected), name + ": " + lines.get(0));
        assertFalse(r.stderr.contains("\tat "), "no stack trace");
        assertEquals(before, tree(), name + ": nothing written, created or left behind");
    }

    /** Every path under the test folder (temporary files start with a dot: they would show). */
    private TreeSet<String> tree() throws IOException {
        try (Stream<Path> all = Files.walk(dir)) {
            return all.map(p -> dir.relativize(p).toString())
                    .collect(Collectors.toCollection(TreeSet::new));
        }
    }
}
