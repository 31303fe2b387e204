package org.mobiface.cli;

import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import org.mobiface.bench.LodStartup;
import org.mobiface.bench.PipelineMeasure;
import org.mobiface.bench.StartupMeasure;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.format.BinaryModelFormat;
import org.mobiface.core.head.HeadLevels;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.rig.RiggedAnimation;
import org.mobiface.core.script.Script;
import org.mobiface.core.script.ScriptParser;
import org.mobiface.core.speech.Utterance;
import org.mobiface.emulator.DeviceProfile;
import org.mobiface.export.AtomicFiles;
import org.mobiface.export.Figure11Chart;
import org.mobiface.export.ModelFiles;
import org.mobiface.export.OutputPaths;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code mobiface bench lod}: the paper's figure 11 on the emulator. For each triangle count the
 * default head is simplified (HeadLevels, as the shipped levels are) and a fresh JVM per run
 * ({@link LodStartup}) loads it, opens the nokia-n95 renderer offscreen (ES 1.1, 16.16 fixed point)
 * and draws the first frame of a fixed script: the time from that JVM's start to the first frame is
 * the start-up time; then it draws every frame of the script uncapped for the frame rate.
 */
@Command(
        name = "lod",
        mixinStandardHelpOptions = true,
        description = {
            "Measures the paper's figure 11: start-up time and frames per second against"
                    + " triangles.",
            "Animation start-up time (JVM start to first frame, one child process per run) and"
                    + " frames per second against triangle count, plus model memory, for the"
                    + " default head at 120 to 950 triangles under the nokia-n95 profile (ES 1.1"
                    + " offscreen, fixed point).",
            "Writes a CSV and a PNG chart; prints a Markdown table. Needs OpenGL (a display or"
                    + " xvfb-run)."
        })
final class BenchLodCommand implements Callable<Integer> {
    @Option(
            names = "--no-class-data",
            description =
                    "Start the children without a class-data archive (by default a first,"
                            + " unmeasured run makes one that the measured runs map, as the"
                            + " launcher does for every command).")
    boolean noClassData;

    @Option(
            names = {"-t", "--triangles"},
            split = ",",
            paramLabel = "N,N,...",
            description = "Triangle counts (default: 120,137,193,250,304,400,552,700,922,950).")
    List<Integer> triangles;

    @Option(
            names = "--script",
            paramLabel = "FILE",
            description = "Script to animate (default: examples/paper.xml).")
    Path script;

    @Option(
            names = "--runs",
            defaultValue = "3",
            description =
                    "Child processes per level; medians reported (default: ${DEFAULT-VALUE}).")
    int runs;

    @Option(
            names = "--csv",
            paramLabel = "FILE",
            description = "CSV to write (default: figure11.csv).")
    Path csv;

    @Option(
            names = "--chart",
            paramLabel = "FILE",
            description = "PNG chart to write (default: docs/figure11.png of the project).")
    Path chart;

    @Mixin SpeechOptions speech;

    @Override
    public Integer call() throws Exception {
        List<Integer> counts =
                triangles != null
                        ? triangles
                        : Arrays.asList(120, 137, 193, 250, 304, 400, 552, 700, 922, 950);
        for (Integer n : counts) {
            if (n == null || n < 4 || n > 20000) {
                throw InvalidInputException.inField(
                        "command line", "--triangles", "expected 4 to 20000, got " + n);
            }
        }
        if (runs < 1 || runs > 20) {
            throw InvalidInputException.inField("command line", "--runs", "expected 1 to 20");
        }
        Path csvOut = csv != null ? csv : Paths.get("figure11.csv");
        Path png = chart != null ? chart : Main.home().resolve("docs/figure11.png");
        OutputPaths.checkFile(csvOut);
        OutputPaths.checkFile(png);
        Path text = script != null ? script : Main.home().resolve("examples/paper.xml");
        Script parsed = ScriptParser.parse(text.toString(), Files.readAllBytes(text));
        DeviceProfile n95 = DeviceProfile.find("nokia-n95");
        MorphMesh master = FaceModels.defaultHead();
        Utterance utterance = speech.speak(parsed);
        Performance performance =
                Performance.of(utterance, speech.visemeSet(), speech.animationOptions());
        Path work = Files.createTempDirectory("mobiface-bench-lod");
        Path weights = work.resolve("weights.bin");
        Files.write(weights, weights(performance, master, n95.fpsCap()));

        Figure11Chart figure = new Figure11Chart("mobiface on the emulated Nokia N95 (figure 11)");
        StringBuilder table =
                new StringBuilder("triangles,target,vertices,memoryBytes,startupMillis,fps\n");
        String header =
                "| asked | triangles | vertices | model memory (bytes) | start-up to first frame (ms,"
                        + " median of "
                        + runs
                        + ") | ÷ FreeTTS cold start | frames per second (median) |";
        // Runs interleave the levels (run 1 of every level, then run 2, ...) so that a change in
        // the machine's load spreads over all levels instead of tilting the curve.
        List<MorphMesh> levels = new ArrayList<>();
        List<Path> files = new ArrayList<>();
        for (int n : counts) {
            MorphMesh level = HeadLevels.level(master, n);
            Path file = work.resolve("level-" + n + ModelFiles.BINARY_EXTENSION);
            ModelFiles.write(level, file, "binary");
            levels.add(level);
            files.add(file);
        }
        double[][] startup = new double[counts.size()][runs];
        double[][] fps = new double[counts.size()][runs];
        // The start-up goal's baseline, in the same rounds: FreeTTS's own cold start (a fresh JVM
        // that allocates kevin16 and speaks the script's words), on the same clock.
        double[] freetts = new double[runs];
        List<String> baseline =
                StartupMeasure.freettsColdStart(
                        java(), System.getProperty("java.class.path"), parsed.spokenText());
        List<String> archive = new ArrayList<>();
        try {
            if (!noClassData && jarsOnly(System.getProperty("java.class.path"))) {
                // As the launcher starts its commands: a first, unmeasured run dumps the classes
                // it loaded into a class-data archive, and the measured runs map it.
                Path jsa = work.resolve("lod-startup.jsa");
                List<String> quiet = List.of("-Xlog:disable", "-Xlog:all=error:stderr");
                List<String> dump = new ArrayList<>(quiet);
                dump.add(0, "-XX:ArchiveClassesAtExit=" + jsa);
                output(lodStartup(files.get(0), weights, n95, dump));
                if (Files.isRegularFile(jsa)) {
                    archive.add("-XX:SharedArchiveFile=" + jsa);
                    archive.add("-Xshare:auto");
                    archive.addAll(quiet);
                }
            }
            for (int r = 0; r < runs; r++) {
                freetts[r] = value(output(baseline), "startupMillis");
                for (int i = 0; i < counts.size(); i++) {
                    String line = output(lodStartup(files.get(i), weights, n95, archive));
                    startup[i][r] = value(line, "startupMillis");
                    fps[i][r] = value(line, "fps");
                }
            }
        } finally {
            AtomicFiles.deleteTree(work);
        }
        double freettsMillis = PipelineMeasure.median(freetts);
        System.out.println(header);
        System.out.println("|---|---|---|---|---|---|---|");
        for (int i = 0; i < counts.size(); i++) {
            MorphMesh level = levels.get(i);
            int n = counts.get(i);
            long bytes = BinaryModelFormat.memoryBytes(level);
            int tris = level.base().triangleCount();
            double s = PipelineMeasure.median(startup[i]), f = PipelineMeasure.median(fps[i]);
            figure.add(tris, s, f, bytes);
            table.append(
                    String.format(
                            Locale.ROOT,
                            "%d,%d,%d,%d,%.0f,%.1f%n",
                            tris,
                            n,
                            level.base().vertexCount(),
                            bytes,
                            s,
                            f));
            System.out.println(
                    String.format(
                            Locale.ROOT,
                            "| %d | %d | %d | %d | %.0f | %.2f | %.1f |",
                            n,
                            tris,
                            level.base().vertexCount(),
                            bytes,
                            s,
                            s / freettsMillis,
                            f));
        }
        System.out.println();
        System.out.println(
                String.format(
                        Locale.ROOT,
                        "FreeTTS cold start (allocate kevin16, speak the script; JVM start to the"
                                + " end of the speak), median of %d in the same rounds: %.0f ms;"
                                + " the start-up children %s",
                        runs,
                        freettsMillis,
                        !archive.isEmpty()
                                ? "with a class-data archive made by a first, unmeasured run"
                                        + " (as the launcher starts a command)"
                                : noClassData
                                        ? "without a class-data archive (--no-class-data)"
                                        : "without a class-data archive (CDS archives jars"
                                                + " only, and the class path has folders)"));
        AtomicFiles.write(csvOut, table.toString().getBytes(StandardCharsets.UTF_8));
        figure.writePng(png, 800, 900);
        System.err.println("mobiface: bench lod: wrote " + csvOut + " and " + png);
        return 0;
    }

    /** The script's model weights at the device's frame rate, as LodStartup reads them. */
    private static byte[] weights(Performance p, MorphMesh model, int fps) throws IOException {
        RiggedAnimation rig = new RiggedAnimation(p.animation(), model);
        int frames = Math.max(1, p.frameCount(fps));
        float[] m = new float[rig.targetCount()];
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        DataOutputStream d = new DataOutputStream(bytes);
        d.writeInt(frames);
        d.writeInt(m.length);
        for (int k = 0; k < frames; k++) {
            rig.evaluate(Performance.frameTime(k, fps), m);
            for (float w : m) {
                d.writeFloat(w);
            }
        }
        d.flush();
        return bytes.toByteArray();
    }

    /** Whether every entry of a class path is a jar: CDS refuses to archive from folders. */
    static boolean jarsOnly(String classPath) {
        for (String e : classPath.split(java.io.File.pathSeparator)) {
            if (!e.isEmpty() && !e.endsWith(".jar")) {
                return false;
            }
        }
        return true;
    }

    private static String java() {
        return Paths.get(System.getProperty("java.home"), "bin", "java").toString();
    }

    private static List<String> lodStartup(
            Path model, Path weights, DeviceProfile d, List<String> jvmOptions) {
        List<String> cmd = new ArrayList<>();
        cmd.add(java());
        cmd.addAll(jvmOptions);
        cmd.add("-cp");
        cmd.add(System.getProperty("java.class.path"));
        cmd.add(LodStartup.class.getName());
        cmd.add(model.toString());
        cmd.add(weights.toString());
        cmd.add(Integer.toString(d.screenWidth()));
        cmd.add(Integer.toString(d.screenHeight()));
        return cmd;
    }

    /** A child process's standard output; it must exit with 0. */
    private static String output(List<String> cmd) throws IOException, InterruptedException {
        Process p = new ProcessBuilder(cmd).redirectError(ProcessBuilder.Redirect.INHERIT).start();
        byte[] out = p.getInputStream().readAllBytes();
        if (!p.waitFor(5, TimeUnit.MINUTES) || p.exitValue() != 0) {
            p.destroyForcibly();
            throw new IllegalStateException("the start-up child failed: " + String.join(" ", cmd));
        }
        return new String(out, StandardCharsets.UTF_8).trim();
    }

    private static double value(String line, String key) {
        for (String kv : line.split("\\s+")) {
            if (kv.startsWith(key + "=")) {
                return Double.parseDouble(kv.substring(key.length() + 1));
            }
        }
        throw new IllegalStateException("no " + key + " in the child's line: " + line);
    }
}
