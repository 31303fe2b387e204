package org.mobiface.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.mobiface.bench.InterleavedBlendMeasure;
import org.mobiface.bench.PipelineMeasure;
import org.mobiface.bench.RenderMeasure;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.FaceAnimation;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.app.FrameTimings;
import org.mobiface.core.app.FrameTimings.Stage;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.script.Script;
import org.mobiface.core.script.ScriptParser;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSets;
import org.mobiface.emulator.DeviceProfile;
import org.mobiface.emulator.gl.GlApi;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code mobiface bench}: measurements whose figures go into BENCHMARKS.md. Each reports ratios
 * against a baseline measured in the same run, so the figures compare across machines.
 */
@Command(
        name = "bench",
        mixinStandardHelpOptions = true,
        description = "Measures the pipeline and prints Markdown tables for BENCHMARKS.md.",
        subcommands = {
            BenchCommand.Pipeline.class,
            BenchCommand.Blend.class,
            BenchCommand.Render.class,
            BenchLodCommand.class,
            BenchContactsCommand.class,
            BenchExportCommand.class,
            BenchLanguagesCommand.class,
            BenchStartupCommand.class
        })
final class BenchCommand implements Runnable {
    @picocli.CommandLine.Spec picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getErr());
    }

    /** Synthesis, the rest of the pipeline as a ratio to it, and whole-process time. */
    @Command(
            name = "pipeline",
            mixinStandardHelpOptions = true,
            description = {
                "Times speech synthesis and the rest of the pipeline on a long paragraph.",
                "FreeTTS synthesis time and real-time factor (cold, warm), the time the rest of"
                        + " the pipeline adds (visemes, animation, every frame's weights, JSON) as"
                        + " a ratio to synthesis, and the whole-process time of 'mobiface"
                        + " timeline' on the paper's sample."
            })
    static final class Pipeline implements Callable<Integer> {
        @Option(
                names = "--runs",
                defaultValue = "5",
                description =
                        "Warm runs and process runs (median reported; default ${DEFAULT-VALUE}).")
        int runs;

        @Option(
                names = "--paragraph",
                paramLabel = "FILE",
                description = "Text to synthesise (default: examples/paragraph.txt).")
        Path paragraph;

        @Override
        public Integer call() throws Exception {
            if (runs < 1 || runs > 100) {
                throw InvalidInputException.inField("command line", "--runs", "expected 1 to 100");
            }
            Path text =
                    paragraph != null ? paragraph : Main.home().resolve("examples/paragraph.txt");
            Script script = ScriptParser.parse(text.toString(), Files.readAllBytes(text));
            int words = script.spokenText().split("\\s+").length;

            PipelineMeasure.Result r =
                    PipelineMeasure.measure(
                            new FreeTTSSynthesizer(FreeTTSSynthesizer.DEFAULT_VOICE), script, runs);
            double audio = r.audioSeconds;
            double allocate = r.allocate;
            double coldSynth = r.coldSynthesis;
            double coldRest = r.coldRest;
            double ws = PipelineMeasure.median(r.warmSynthesis);
            double wr = PipelineMeasure.median(r.warmRest);
            Path jar = Main.home().resolve("target/mobiface.jar");
            Path sample = Main.home().resolve("examples/paper.xml");
            double[] process = null;
            if (Files.isRegularFile(jar) && Files.isRegularFile(sample)) {
                process = PipelineMeasure.processRuns(jar, sample, runs);
            } else {
                System.err.println("mobiface: no target/mobiface.jar: whole-process time skipped");
            }

            PrintFormat out = new PrintFormat();
            out.line("| measure | value |");
            out.line("|---|---|");
            out.line("| paragraph | %d words, %.2f s of audio (kevin16) |", words, audio);
            out.line("| voice allocation | %.3f s |", allocate);
            out.line(
                    "| synthesis, cold (first speak) | %.3f s, real-time factor %.4f |",
                    coldSynth, coldSynth / audio);
            out.line(
                    "| synthesis, warm (median of %d) | %.3f s, real-time factor %.4f |",
                    runs, ws, ws / audio);
            out.line(
                    "| rest of pipeline, cold | %.3f s = %.3f × cold synthesis |",
                    coldRest, coldRest / coldSynth);
            out.line(
                    "| rest of pipeline, warm (median) | %.4f s = %.3f × warm synthesis |",
                    wr, wr / ws);
            if (process != null) {
                out.line(
                        "| `mobiface timeline examples/paper.xml`, whole process (median of %d) |"
                                + " %.3f s (min %.3f, max %.3f) |",
                        runs, PipelineMeasure.median(process), min(process), max(process));
            }
            return 0;
        }

        private static double min(double[] xs) {
            return Arrays.stream(xs).min().orElse(Double.NaN);
        }

        private static double max(double[] xs) {
            return Arrays.stream(xs).max().orElse(Double.NaN);
        }
    }

    /**
     * Offscreen frame rate per device profile and GL path on the paper's sample animation, the time
     * per frame split into stages, and the loop's cost against a bare JOGL draw of the same mesh.
     */
    @Command(
            name = "render",
            mixinStandardHelpOptions = true,
            description = {
                "Measures offscreen frames per second for each device profile and GL path.",
                "The paper's sample animation for each device profile (nokia-n95, generic-es2,"
                        + " desktop) and GL path (es1, es2), at the profile's screen size and"
                        + " blend arithmetic; the time per frame split into weights, blend,"
                        + " upload, draw and read-back (a second pass with glFinish() between the"
                        + " stages); and the loop's time per frame as a ratio to a bare JOGL draw"
                        + " of the neutral mesh's VBO measured in the same run, the two timed in"
                        + " alternating blocks of 10 frames so that a change in the machine's load"
                        + " falls on both; the same as process CPU time (all threads, llvmpipe's"
                        + " rasteriser threads included), which that load disturbs far less.",
                "Run under xvfb-run -a where there is no display."
            })
    static final class Render implements Callable<Integer> {
        @Option(
                names = "--frames",
                defaultValue = "300",
                description = "Frames measured per pass (default ${DEFAULT-VALUE}).")
        int frames;

        @Option(
                names = "--warmup",
                defaultValue = "60",
                description = "Frames drawn before each pass is timed (default ${DEFAULT-VALUE}).")
        int warmup;

        @Option(
                names = "--device",
                paramLabel = "NAME",
                split = ",",
                description = "Profiles to measure (default: nokia-n95,generic-es2,desktop).")
        List<String> devices;

        @Option(
                names = "--script",
                paramLabel = "FILE",
                description = "Script to animate (default: examples/paper.xml).")
        Path script;

        @Override
        public Integer call() throws Exception {
            if (frames < 1 || frames > 100_000) {
                throw InvalidInputException.inField(
                        "command line", "--frames", "expected 1 to 100000");
            }
            if (warmup < 0 || warmup > 100_000) {
                throw InvalidInputException.inField(
                        "command line", "--warmup", "expected 0 to 100000");
            }
            List<String> names =
                    devices != null
                            ? devices
                            : Arrays.asList("nokia-n95", "generic-es2", "desktop");
            List<DeviceProfile> profiles = new ArrayList<>();
            for (String n : names) {
                profiles.add(DeviceProfile.find(n));
            }
            Path text = script != null ? script : Main.home().resolve("examples/paper.xml");
            Script parsed = ScriptParser.parse(text.toString(), Files.readAllBytes(text));
            FreeTTSSynthesizer synth = new FreeTTSSynthesizer(FreeTTSSynthesizer.DEFAULT_VOICE);
            synth.allocate();
            Utterance u = synth.speak(parsed, null);
            synth.deallocate();
            Performance performance =
                    Performance.of(
                            u, VisemeSets.builtin(VisemeSets.DEFAULT), AnimationOptions.defaults());
            FaceAnimation anim = performance.animation();
            int animFrames = Math.max(1, performance.frameCount(30));

            PrintFormat out = new PrintFormat();
            List<String> notes = new ArrayList<>();
            out.line(
                    "| profile | GL | screen | blend | fps | weights | blend | upload | draw |"
                            + " read-back | loop ms/frame | bare draw ms/frame | loop ÷ bare |"
                            + " loop CPU ms/frame | bare CPU ms/frame | CPU loop ÷ bare |");
            out.line("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
            for (DeviceProfile profile : profiles) {
                // The master on every profile, so the rows compare; bench lod covers the levels.
                MorphMesh model = FaceModels.defaultHead();
                int w = profile.screenWidth();
                int h = profile.screenHeight();
                for (GlApi api : new GlApi[] {GlApi.ES1, GlApi.ES2}) {
                    RenderMeasure.Result r =
                            RenderMeasure.measure(
                                    profile, api, model, anim, animFrames, warmup, frames);
                    FrameTimings timings = r.timings;
                    double loopMs = r.loopMillis;
                    double bareMs = r.bareMillis;
                    String gl = r.glInfo;
                    out.line(
                            "| %s | %s | %dx%d | %s | %.1f | %.3f | %.3f | %.3f | %.3f | %.3f |"
                                    + " %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |",
                            profile.id(),
                            api.id(),
                            w,
                            h,
                            profile.blending().label(),
                            1000.0 / loopMs,
                            timings.meanMillis(Stage.WEIGHTS),
                            timings.meanMillis(Stage.BLEND),
                            timings.meanMillis(Stage.UPLOAD),
                            timings.meanMillis(Stage.DRAW),
                            timings.meanMillis(Stage.READBACK),
                            loopMs,
                            bareMs,
                            loopMs / bareMs,
                            r.loopCpuMillis,
                            r.bareCpuMillis,
                            r.loopCpuMillis / r.bareCpuMillis);
                    String note = api.id() + ": " + gl;
                    if (!notes.contains(note)) {
                        notes.add(note);
                    }
                }
            }
            out.line("");
            out.line(
                    "%d frames per pass after %d warm-up frames; the animation's %d frames at 30"
                            + " fps, cycled; %d triangles.",
                    frames, warmup, animFrames, FaceModels.defaultHead().base().triangleCount());
            for (String n : notes) {
                out.line("GL %s", n);
            }
            return 0;
        }
    }

    /** JMH: blend time per frame, float against fixed, as ratios to a copy-only baseline. */
    @Command(
            name = "blend",
            mixinStandardHelpOptions = true,
            description = {
                "Measures blending (equation 3) per frame in float and in 16.16 fixed point (JMH).",
                "The default head's master and its 922-triangle level, with 1, 3 and all targets"
                        + " active, against a baseline that only streams the same bytes"
                        + " (System.arraycopy of the base and the deltas): the memory-bandwidth"
                        + " floor."
            })
    static final class Blend implements Callable<Integer> {
        @Option(
                names = "--model",
                paramLabel = "SPEC",
                split = ",",
                description =
                        "Models: default-head, default-head-922 or model files (default: both"
                                + " built-ins).")
        List<String> models;

        @Option(
                names = "--interleaved",
                description =
                        "Instead of JMH: the same methods timed in short batches taking turns,"
                                + " the fastest tenth of each method's batches reported (for a"
                                + " machine other jobs share; InterleavedBlendMeasure).")
        boolean interleaved;

        @Option(
                names = "--samples",
                defaultValue = "400",
                description =
                        "--interleaved: batches per method and configuration (default"
                                + " ${DEFAULT-VALUE}).")
        int samples;

        @Override
        public Integer call() throws Exception {
            if (interleaved) {
                return interleaved();
            }
            java.util.Map<String, String[]> params = new java.util.TreeMap<>();
            if (models != null) {
                params.put("model", models.toArray(new String[0]));
            }
            System.out.println(
                    org.mobiface.bench.Benchmarks.ratioTable(
                            org.mobiface.bench.Benchmarks.run(
                                    java.util.Collections.singletonList("BlendBenchmark"),
                                    params)));
            return 0;
        }

        private int interleaved() throws java.io.IOException {
            if (samples < 10 || samples > 100_000) {
                throw InvalidInputException.inField(
                        "command line", "--samples", "expected 10 to 100000");
            }
            List<String> specs =
                    models != null ? models : Arrays.asList("default-head", "default-head-922");
            List<InterleavedBlendMeasure.Row> rows =
                    InterleavedBlendMeasure.measure(
                            specs, Arrays.asList("1", "3", "all"), samples, 0.1);
            System.out.print(InterleavedBlendMeasure.table(rows, samples));
            return 0;
        }
    }

    /** Lines to stdout, formatted with the root locale. */
    static final class PrintFormat {
        void line(String format, Object... args) {
            System.out.println(String.format(Locale.ROOT, format, args));
        }
    }
}
