package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.nio.file.attribute.PosixFilePermissions;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The {@code mobiface} launcher script, run by bash in a temporary copy of the project's layout
 * with stubs first on the PATH for the programs it drives (mvn, java, xvfb-run, dpkg-query,
 * apt-get, id). Each stub records its arguments, so the test sees what the launcher would have run:
 * the build on first use and only then, the package check and its two outcomes (installing as root,
 * naming the packages otherwise), and xvfb-run around exactly the commands that render.
 */
class LauncherScriptTest {
    /**
     * How the launcher starts a virtual display: a free one, and {@code -noreset} so that Xvfb does
     * not reset (hanging up on JOGL's probe) each time its last client disconnects.
     */
    private static final String XVFB = "xvfb-run -a -n \\d+ -s -screen 0 1280x1024x24 -noreset";

    @TempDir Path dir;
    private Path project;
    private Path bin;
    private Path log;

    @BeforeEach
    void layout() throws IOException {
        project = Files.createDirectories(dir.resolve("project"));
        Files.copy(Path.of("mobiface"), project.resolve("mobiface"));
        Files.createDirectories(project.resolve(".ci"));
        Files.copy(Path.of(".ci/packages.txt"), project.resolve(".ci/packages.txt"));
        Files.writeString(project.resolve("pom.xml"), "<project/>\n");
        Files.createDirectories(project.resolve("src/main/java"));
        Files.writeString(project.resolve("src/main/java/A.java"), "class A {}\n");
        Files.createDirectories(project.resolve("emulator"));
        bin = Files.createDirectories(dir.resolve("bin"));
        log = dir.resolve("calls.log");
        // mvn: a build makes the jar (or fails when STUB_BUILD_FAILS is set).
        stub(
                "mvn",
                "[ -n \"${STUB_BUILD_FAILS:-}\" ] && { echo 'compile error' ; exit 1; }\n"
                        + "case \" $* \" in *' package '*) mkdir -p target && touch"
                        + " target/mobiface.jar ;; esac\n");
        stub("java", "");
        stub("xvfb-run", "");
        stub("apt-get", "");
        stub("id", "echo \"${STUB_UID:-1000}\"\n");
        // dpkg-query -W -f='${Status}' PKG: installed unless named in STUB_MISSING.
        stub(
                "dpkg-query",
                "pkg=\"${@: -1}\"\n"
                        + "case \" ${STUB_MISSING:-} \" in *\" $pkg \"*) exit 1 ;; esac\n"
                        + "printf 'install ok installed'\n");
    }

    /** A stub that appends "NAME ARGS" to the log, then runs {@code body}. */
    private void stub(String name, String body) throws IOException {
        Path f = bin.resolve(name);
        Files.writeString(
                f,
                "#!/usr/bin/env bash\necho \""
                        + name
                        + " $*\" >> '"
                        + log
                        + "'\n"
                        + body
                        + "exit 0\n");
        Files.setPosixFilePermissions(f, PosixFilePermissions.fromString("rwxr-xr-x"));
    }

    private record Run(int exitCode, String stderr, List<String> calls) {}

    private Run launch(Map<String, String> env, String... args)
            throws IOException, InterruptedException {
        Files.deleteIfExists(log);
        List<String> cmd = new ArrayList<>(List.of("bash", project.resolve("mobiface").toString()));
        cmd.addAll(Arrays.asList(args));
        ProcessBuilder pb = new ProcessBuilder(cmd).directory(dir.toFile());
        pb.environment().keySet().removeIf(k -> k.startsWith("STUB_") || k.equals("DISPLAY"));
        pb.environment().put("PATH", bin + File.pathSeparator + "/usr/bin:/bin");
        pb.environment().putAll(env);
        Path err = dir.resolve("stderr.txt");
        pb.redirectError(err.toFile()).redirectOutput(ProcessBuilder.Redirect.DISCARD);
        pb.redirectInput(new File("/dev/null"));
        Process p = pb.start();
        assertTrue(p.waitFor(60, TimeUnit.SECONDS), "the launcher hung");
        List<String> calls =
                Files.exists(log) ? Files.readAllLines(log, StandardCharsets.UTF_8) : List.of();
        return new Run(p.exitValue(), Files.readString(err, StandardCharsets.UTF_8), calls);
    }

    private Path jar() {
        return project.resolve("target/mobiface.jar");
    }

    @Test
    void buildsOnFirstUseThenRunsTheJarAndOnlyRebuildsWhenSourcesChange() throws Exception {
        Run first = launch(Map.of(), "timeline", "--text", "Hi.");
        assertEquals(0, first.exitCode(), first.stderr());
        assertEquals(2, first.calls().size(), first.calls().toString());
        assertEquals("mvn -B -q -DskipTests package", first.calls().get(0));
        assertTrue(
                first.calls().get(1).startsWith("java ")
                        && first.calls().get(1).contains(" -Dmobiface.home=" + project + " ")
                        && first.calls().get(1).endsWith("-jar " + jar() + " timeline --text Hi."),
                first.calls().get(1));
        assertTrue(first.stderr().contains("building (first use or sources changed)"));

        Files.setLastModifiedTime(jar(), FileTime.from(Instant.now().plusSeconds(60)));
        Run second = launch(Map.of(), "timeline", "--text", "Hi.");
        assertEquals(1, second.calls().size(), "no build when the jar is newer: " + second.calls());
        assertTrue(second.calls().get(0).startsWith("java "));

        Files.setLastModifiedTime(
                project.resolve("src/main/java/A.java"),
                FileTime.from(Instant.now().plusSeconds(120)));
        Run changed = launch(Map.of(), "timeline", "--text", "Hi.");
        assertTrue(changed.calls().get(0).startsWith("mvn "), "a changed source rebuilds");
    }

    /**
     * The class-data archive: the first run of a command after a build dumps one for that command
     * (to a temporary name, renamed only when the run succeeded), later runs of it map it, another
     * command has its own, a newer jar makes a new one, help runs and MOBIFACE_CDS=0 neither dump
     * nor map, and the JVM's messages are sent to stderr.
     */
    @Test
    void theFirstRunAfterABuildMakesTheClassDataArchiveAndLaterRunsUseIt() throws Exception {
        Files.createDirectories(jar().getParent());
        Files.writeString(jar(), "");
        Files.setLastModifiedTime(jar(), FileTime.from(Instant.now().plusSeconds(60)));
        // java: write the archive named by -XX:ArchiveClassesAtExit (exit 3 when STUB_FAIL).
        stub(
                "java",
                "for a in \"$@\"; do case \"$a\" in -XX:ArchiveClassesAtExit=*)"
                        + " echo jsa > \"${a#*=}\" ;; esac; done\n"
                        + "[ -n \"${STUB_FAIL:-}\" ] && exit 3\n");
        Path archive = project.resolve("target/mobiface-timeline.jsa");

        Run failed = launch(Map.of("STUB_FAIL", "1"), "timeline", "--text", "Hi.");
        assertEquals(3, failed.exitCode(), "the command's exit code passes through");
        assertFalse(Files.exists(archive), "a failed run keeps no archive");
        assertEquals(
                List.of("mobiface.jar"),
                Files.list(jar().getParent()).map(p -> p.getFileName().toString()).toList(),
                "nor a temporary file");

        Run help = launch(Map.of(), "timeline", "--help");
        assertFalse(help.calls().get(0).contains("Archive"), help.calls().toString());
        assertFalse(Files.exists(archive), "a help run makes no archive");

        Run first = launch(Map.of(), "timeline", "--text", "Hi.");
        assertEquals(0, first.exitCode(), first.stderr());
        assertTrue(
                first.calls().get(0).contains(" -XX:ArchiveClassesAtExit=" + archive + "."),
                first.calls().toString());
        assertTrue(first.calls().get(0).contains(" -Xlog:disable -Xlog:all=error:stderr "));
        assertTrue(Files.exists(archive), "the first run's archive is kept");

        Files.setLastModifiedTime(archive, FileTime.from(Instant.now().plusSeconds(120)));
        Run second = launch(Map.of(), "timeline", "--text", "Hi.");
        assertTrue(
                second.calls().get(0).contains(" -XX:SharedArchiveFile=" + archive + " "),
                second.calls().toString());
        assertFalse(second.calls().get(0).contains("ArchiveClassesAtExit"));

        Files.setLastModifiedTime(jar(), FileTime.from(Instant.now().plusSeconds(180)));
        Run rebuilt = launch(Map.of(), "timeline", "--text", "Hi.");
        assertTrue(
                rebuilt.calls().get(0).contains("-XX:ArchiveClassesAtExit="),
                "a newer jar makes a new archive: " + rebuilt.calls());

        // Another command makes and maps its own archive, never timeline's.
        Path model = project.resolve("target/mobiface-model.jsa");
        Run other = launch(Map.of(), "model", "info");
        assertTrue(
                other.calls().get(0).contains(" -XX:ArchiveClassesAtExit=" + model + "."),
                other.calls().toString());
        assertTrue(Files.exists(model), "the other command's archive is kept");
        Files.setLastModifiedTime(model, FileTime.from(Instant.now().plusSeconds(240)));
        Files.setLastModifiedTime(archive, FileTime.from(Instant.now().plusSeconds(240)));
        assertTrue(
                launch(Map.of(), "timeline", "--text", "Hi.")
                        .calls()
                        .get(0)
                        .contains(" -XX:SharedArchiveFile=" + archive + " "),
                "timeline maps its own archive");

        Run off = launch(Map.of("MOBIFACE_CDS", "0"), "timeline", "--text", "Hi.");
        assertFalse(off.calls().get(0).contains("Archive"), off.calls().toString());
        assertFalse(off.calls().get(0).contains("-Xlog:"), off.calls().toString());
    }

    /**
     * The commands that are done in a second or two run on C1 alone; those that compute for longer
     * keep tiered compilation; MOBIFACE_JAVA_OPTS comes after the launcher's flag, so it can give
     * C2 back.
     */
    @Test
    void shortCommandsRunOnTheClientCompilerAlone() throws Exception {
        Files.createDirectories(jar().getParent());
        Files.writeString(jar(), "");
        Files.setLastModifiedTime(jar(), FileTime.from(Instant.now().plusSeconds(60)));
        String c1 = " -XX:TieredStopAtLevel=1 ";
        for (String[] args :
                new String[][] {
                    {"timeline", "x.xml"},
                    {"export", "x.xml", "-o", "x.glb"},
                    {"model", "info"},
                    {"model", "mouth"}
                }) {
            Run r = launch(Map.of("MOBIFACE_CDS", "0"), args);
            assertTrue(r.calls().get(0).contains(c1), r.calls().toString());
        }
        for (String[] args :
                new String[][] {
                    {"simplify", "-t", "300"}, {"rhubarb", "x.wav"}, {"say", "x.xml"},
                    {"serve", "web"}, {"bench", "pipeline"}, {"model", "convert", "a.glb"}
                }) {
            Run r = launch(Map.of("MOBIFACE_CDS", "0"), args);
            assertTrue(
                    r.calls().stream().noneMatch(c -> c.contains("TieredStopAtLevel")),
                    r.calls().toString());
        }
        Run back =
                launch(
                        Map.of(
                                "MOBIFACE_CDS",
                                "0",
                                "MOBIFACE_JAVA_OPTS",
                                "-XX:TieredStopAtLevel=4"),
                        "timeline",
                        "x.xml");
        String call = back.calls().get(0);
        assertTrue(
                call.indexOf(c1) >= 0
                        && call.indexOf(c1) < call.indexOf(" -XX:TieredStopAtLevel=4 "),
                "the user's option comes last and wins: " + call);
    }

    @Test
    void aFailedBuildSaysSoAndRunsNothing() throws Exception {
        Run r = launch(Map.of("STUB_BUILD_FAILS", "1"), "timeline", "--text", "Hi.");
        assertEquals(1, r.exitCode());
        assertTrue(r.stderr().contains("mobiface: build failed; see "), r.stderr());
        assertFalse(r.calls().stream().anyMatch(c -> c.startsWith("java ")), r.calls().toString());
    }

    @Test
    void renderingCommandsGetAVirtualDisplayOnlyWhenThereIsNone() throws Exception {
        Files.createDirectories(jar().getParent());
        Files.writeString(jar(), "");
        Files.setLastModifiedTime(jar(), FileTime.from(Instant.now().plusSeconds(60)));

        Run render = launch(Map.of(), "render", "x.xml", "-o", "x.mp4");
        assertEquals(0, render.exitCode(), render.stderr());
        String xvfb =
                render.calls().stream()
                        .filter(c -> c.startsWith("xvfb-run "))
                        .findFirst()
                        .orElseThrow(() -> new AssertionError("no xvfb-run: " + render.calls()));
        assertTrue(xvfb.matches(XVFB + " java .*-jar " + jar() + " render x.xml -o x.mp4"), xvfb);
        for (String[] args :
                new String[][] {
                    {"model", "sheet", "-o", "s.png"}, {"bench", "render"}, {"bench", "lod"}
                }) {
            Run r = launch(Map.of(), args);
            assertTrue(
                    r.calls().get(r.calls().size() - 1).startsWith("xvfb-run "),
                    r.calls().toString());
        }

        Run withDisplay = launch(Map.of("DISPLAY", ":5"), "render", "x.xml", "-o", "x.mp4");
        assertTrue(withDisplay.calls().stream().noneMatch(c -> c.startsWith("xvfb-run")));
        Run help = launch(Map.of(), "render", "--help");
        assertTrue(help.calls().stream().noneMatch(c -> c.startsWith("xvfb-run")));
        Run timeline = launch(Map.of(), "timeline", "x.xml");
        assertTrue(timeline.calls().stream().noneMatch(c -> c.startsWith("xvfb-run")));
        assertTrue(timeline.calls().stream().noneMatch(c -> c.startsWith("dpkg-query")));
    }

    @Test
    void missingPackagesAreNamedForAUserAndInstalledForRoot() throws Exception {
        Files.createDirectories(jar().getParent());
        Files.writeString(jar(), "");
        Files.setLastModifiedTime(jar(), FileTime.from(Instant.now().plusSeconds(60)));
        Map<String, String> missing = Map.of("STUB_MISSING", "xvfb ffmpeg");

        Run user = launch(missing, "render", "x.xml", "-o", "x.mp4");
        assertEquals(2, user.exitCode());
        assertTrue(
                user.stderr().contains("missing OS packages: xvfb ffmpeg")
                        && user.stderr().contains("sudo apt-get install xvfb ffmpeg"),
                user.stderr());
        assertTrue(user.calls().stream().noneMatch(c -> c.startsWith("apt-get")));

        Run root =
                launch(Map.of("STUB_MISSING", "xvfb ffmpeg", "STUB_UID", "0"), "render", "x.xml");
        assertEquals(0, root.exitCode(), root.stderr());
        assertTrue(
                root.calls().contains("apt-get install -y -qq --no-install-recommends xvfb ffmpeg"),
                root.calls().toString());
        assertTrue(root.calls().get(root.calls().size() - 1).startsWith("xvfb-run "));
    }

    @Test
    void testRunsTheSuiteUnderAVirtualDisplay() throws Exception {
        Run r = launch(Map.of(), "test", "-Dtest=Foo");
        assertEquals(0, r.exitCode(), r.stderr());
        assertTrue(
                r.calls().get(r.calls().size() - 1).matches(XVFB + " mvn -B verify -Dtest=Foo"),
                r.calls().toString());
        assertTrue(r.calls().stream().noneMatch(c -> c.equals("mvn -B -q -DskipTests package")));
    }
}
