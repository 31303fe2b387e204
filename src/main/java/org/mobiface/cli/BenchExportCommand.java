package org.mobiface.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.sun.net.httpserver.HttpServer;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.rig.RiggedAnimation;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSets;
import org.mobiface.emulator.gl.GlApi;
import org.mobiface.emulator.gl.OffscreenRenderer;
import org.mobiface.export.ImageTextures;
import org.mobiface.export.gltf.GltfWriter;
import org.mobiface.export.gltf.MorphAnimation;
import org.mobiface.export.gltf.PerformanceAnimation;
import org.mobiface.export.web.WebPlayer;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code mobiface bench export}: the cost of {@code mobiface export} (time and .glb size, dense and
 * sparse keys) for the paper's sample and a long script, and the web player's render rate in
 * headless chromium (SwiftShader) as a ratio to our ES 2.0 offscreen renderer at the same size,
 * measured in the same run.
 */
@Command(
        name = "export",
        mixinStandardHelpOptions = true,
        description = {
            "Export time and .glb size, dense and --keys sparse, for the paper's sample and a "
                    + "long script; and the web player's frames per second in headless chromium "
                    + "(SwiftShader, via tools/web/player-check.mjs) against our ES 2.0 offscreen renderer "
                    + "at the same 640x480 in the same run. Needs tools/web/node_modules, chromium, and "
                    + "a display for GL (xvfb-run -a)."
        })
final class BenchExportCommand implements Callable<Integer> {
    @Option(
            names = "--runs",
            paramLabel = "N",
            defaultValue = "3",
            description = "Timed runs per row; the median is printed (default ${DEFAULT-VALUE}).")
    int runs;

    @Option(
            names = "--long",
            paramLabel = "FILE",
            defaultValue = "examples/paragraph.txt",
            description = "The long script (default ${DEFAULT-VALUE}).")
    Path longScript;

    @Option(
            names = "--frames",
            paramLabel = "N",
            defaultValue = "60",
            description =
                    "Frames rendered per renderer for the frame rate (default ${DEFAULT-VALUE}).")
    int frames;

    @Override
    public Integer call() throws Exception {
        MorphMesh head = FaceModels.defaultHead();
        System.out.println(
                "| script | speech | keys | export (median ms) | keys written | .glb bytes |");
        System.out.println("|---|---|---|---|---|---|");
        Performance paper = null;
        for (Path script : new Path[] {Path.of("examples/paper.xml"), longScript}) {
            Script parsed = ScriptInput.read(script, null);
            long t0 = System.nanoTime();
            Utterance u = speak(parsed);
            Performance p =
                    Performance.of(
                            u, VisemeSets.builtin(VisemeSets.DEFAULT), AnimationOptions.defaults());
            double speakMs = (System.nanoTime() - t0) / 1e6;
            if (paper == null) {
                paper = p;
            }
            for (boolean sparse : new boolean[] {false, true}) {
                double[] ms = new double[runs];
                byte[] glb = null;
                int keys = 0;
                for (int r = 0; r < runs; r++) {
                    long s = System.nanoTime();
                    MorphAnimation a =
                            PerformanceAnimation.sample(
                                    p, head, 30, "bench", "bench.wav", new ArrayList<>());
                    if (sparse) {
                        a = a.sparse(ExportCommand.DEFAULT_KEY_ERROR);
                    }
                    glb = GltfWriter.glb(head, ImageTextures.INSTANCE, a);
                    ms[r] = (System.nanoTime() - s) / 1e6;
                    keys = a.keyCount();
                }
                java.util.Arrays.sort(ms);
                System.out.printf(
                        Locale.ROOT,
                        "| %s | %.1f s (synthesis %.0f ms) | %s | %.0f | %d of %d | %d |%n",
                        script.getFileName(),
                        u.durationSeconds(),
                        speakMs,
                        sparse ? "sparse 0.001" : "dense",
                        ms[runs / 2],
                        keys,
                        p.frameCount(30),
                        glb.length);
            }
        }
        System.out.println();
        double ours = oursFps(head, paper);
        double web = webFps(head, paper);
        System.out.printf(
                Locale.ROOT,
                "Frame rate at 640x480 (the paper's sample, %d frames each): web player in headless chromium"
                        + " (SwiftShader) %.1f fps; our ES 2.0 offscreen renderer %.1f fps; ratio web/ours %.3f.%n",
                frames,
                web,
                ours,
                web / ours);
        return 0;
    }

    private static Utterance speak(Script s) {
        try (var synth =
                new org.mobiface.speech.freetts.FreeTTSSynthesizer(
                        org.mobiface.speech.freetts.FreeTTSSynthesizer.DEFAULT_VOICE)) {
            synth.allocate();
            return synth.speak(s, null);
        }
    }

    /** Our renderer: the same frames as the page's bench, each read back. */
    private double oursFps(MorphMesh head, Performance p) {
        RiggedAnimation rigged = new RiggedAnimation(p.animation(), head);
        float[] w = new float[rigged.targetCount()];
        double duration = p.utterance().durationSeconds();
        try (OffscreenRenderer r = OffscreenRenderer.open(head, GlApi.ES2, 640, 480, 0)) {
            java.awt.image.BufferedImage img =
                    new java.awt.image.BufferedImage(
                            640, 480, java.awt.image.BufferedImage.TYPE_INT_ARGB);
            for (int i = 0; i < 5; i++) {
                rigged.evaluate(i / 30.0, w);
                r.render(w, img);
            }
            long t0 = System.nanoTime();
            for (int i = 0; i < frames; i++) {
                rigged.evaluate((i / 30.0) % duration, w);
                r.render(w, img);
            }
            return frames / ((System.nanoTime() - t0) / 1e9);
        }
    }

    private double webFps(MorphMesh head, Performance p) throws IOException, InterruptedException {
        Path dir = Files.createTempDirectory("mobiface-bench-web");
        MorphAnimation a =
                PerformanceAnimation.sample(p, head, 30, "paper", "talk.wav", new ArrayList<>());
        WebPlayer.write(
                dir,
                "index.html",
                "talk.glb",
                GltfWriter.glb(head, ImageTextures.INSTANCE, a),
                "talk.wav",
                p.utterance(),
                "paper",
                null);
        HttpServer server = ServeCommand.start(dir, 0);
        try {
            Path tools = Path.of("tools/web").toAbsolutePath();
            Path out = dir.resolve("report.json");
            Process node =
                    new ProcessBuilder(
                                    "node",
                                    tools.resolve("player-check.mjs").toString(),
                                    "http://127.0.0.1:" + server.getAddress().getPort() + "/",
                                    dir.toString(),
                                    "--bench",
                                    Integer.toString(frames))
                            .redirectOutput(out.toFile())
                            .redirectError(ProcessBuilder.Redirect.INHERIT)
                            .start();
            if (!node.waitFor(600, TimeUnit.SECONDS) || node.exitValue() != 0) {
                node.destroyForcibly();
                throw new IllegalStateException("player-check.mjs failed");
            }
            JsonNode report =
                    new ObjectMapper().readTree(Files.readString(out, StandardCharsets.UTF_8));
            return report.get("bench").get("fps").asDouble();
        } finally {
            server.stop(0);
        }
    }
}
