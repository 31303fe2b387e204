package org.mobiface.cli;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.rig.RiggedAnimation;
import org.mobiface.core.rig.RoleMapping;
import org.mobiface.core.rig.TargetRoles;
import org.mobiface.core.speech.Utterance;
import org.mobiface.emulator.DeviceProfile;
import org.mobiface.emulator.gl.GlApi;
import org.mobiface.emulator.gl.GlUnavailableException;
import org.mobiface.emulator.gl.OffscreenRenderer;
import org.mobiface.export.ContactSheet;
import org.mobiface.export.OutputPaths;
import org.mobiface.export.VideoEncoder;
import org.mobiface.export.WavFiles;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code mobiface render}: every frame rendered offscreen at its exact time k/fps on the audio
 * clock, the speech as WAV, muxed into an MP4 (H.264, AAC) by ffmpeg. Without ffmpeg it leaves the
 * PNG frames and the WAV and says how to get the MP4.
 */
@Command(
        name = "render",
        mixinStandardHelpOptions = true,
        description = {
            "Renders the head speaking a script, headless, into an MP4 (H.264 video, AAC audio)"
                    + " with ffmpeg.",
            "Frame k shows the face at time k/fps on the audio clock; the video has"
                    + " round(duration x fps) frames."
        },
        footer = {
            "",
            "Examples:",
            "  mobiface render examples/paper.xml -o paper.mp4",
            "  mobiface render --text \"Hello.\" -o hello.mp4 --device generic-es2 --frames frames/",
            "  mobiface render --audio speech.wav --transcript speech.txt -o speech.mp4",
            ""
        })
final class RenderCommand implements Callable<Integer> {
    @Mixin ScriptArgument scriptArgument;

    @Mixin SpeechOptions speech;

    @Mixin AudioOptions audio;

    @Mixin DeviceOptions deviceOptions;

    @Option(
            names = {"-o", "--output"},
            paramLabel = "FILE.mp4",
            required = true,
            description = "The video to write.")
    Path output;

    @Option(
            names = "--frames",
            paramLabel = "DIR",
            description = "Also keep every frame as a PNG in DIR (frame-00000.png, ...).")
    Path framesDir;

    @Option(
            names = "--wav",
            paramLabel = "FILE",
            description =
                    "Also keep the speech as WAV (default: beside the video when ffmpeg is missing).")
    Path wav;

    @Option(
            names = "--fps",
            paramLabel = "N",
            defaultValue = "30",
            description = "Video frame rate (1-120, default ${DEFAULT-VALUE}).")
    int fps;

    @Option(
            names = "--gl-info",
            description = "Print the GL vendor, renderer, version and capabilities to stderr.")
    boolean glInfo;

    @Option(
            names = {"-q", "--quiet"},
            description = "No progress bar or messages on stderr, only errors.")
    boolean quiet;

    @Override
    public Integer call() throws IOException {
        if (fps < 1 || fps > 120) {
            throw InvalidInputException.inField(
                    "command line", "--fps", "expected 1 to 120, got " + fps);
        }
        if (!output.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".mp4")) {
            throw InvalidInputException.inField(
                    "command line", "-o", "expected a .mp4 file name, got " + output);
        }
        OutputPaths.checkFile(output);
        if (wav != null) {
            OutputPaths.checkFile(wav);
        }
        if (framesDir != null) {
            OutputPaths.checkFolder(framesDir);
        }
        DeviceProfile profile = deviceOptions.profile();
        GlApi api = deviceOptions.glApi(profile);
        OffscreenRenderer.prepare(); // JOGL's probe, while the model loads and the voice speaks
        List<String> warnings = new ArrayList<>();
        ModelOptions models = deviceOptions.models;
        MorphMesh model = FaceModels.load(models.model, profile, deviceOptions.lod, warnings);
        RoleMapping mapping = models.mapping();
        TargetRoles roles = ModelOptions.roles(model, mapping);
        Utterance utterance =
                Speaking.utterance(scriptArgument, speech, audio, Speaking.stderrUnless(quiet))
                        .utterance;
        Performance performance =
                Performance.of(utterance, speech.visemeSet(roles), speech.animationOptions());
        RiggedAnimation rig = new RiggedAnimation(performance.animation(), model, mapping);
        String missing = rig.warning("the face model");
        if (missing != null) {
            warnings.add(missing);
        }
        if (!quiet) {
            for (String w : warnings) {
                System.err.println("mobiface: warning: " + w);
            }
        }

        boolean ffmpeg = VideoEncoder.available();
        Path keepFrames = framesDir;
        Path keepWav = wav;
        if (!ffmpeg) {
            String base = output.getFileName().toString().replaceFirst("(?i)\\.mp4$", "");
            Path dir = output.toAbsolutePath().getParent();
            if (keepFrames == null) {
                keepFrames = dir.resolve(base + "-frames");
            }
            if (keepWav == null) {
                keepWav = dir.resolve(base + ".wav");
            }
        }
        if (keepFrames != null) {
            OutputPaths.folder(keepFrames);
        }
        Path wavForVideo =
                keepWav != null
                        ? keepWav
                        : output.toAbsolutePath()
                                .resolveSibling("." + output.getFileName() + ".speech.wav");
        WavFiles.write(utterance, wavForVideo);

        int frames = performance.frameCount(fps);
        int w = profile.screenWidth();
        int h = profile.screenHeight();
        Progress progress = new Progress(quiet, frames);
        try (OffscreenRenderer renderer =
                        OffscreenRenderer.open(
                                model,
                                api,
                                w,
                                h,
                                0.0,
                                profile.blending() == DeviceProfile.Blending.FIXED,
                                deviceOptions.framing());
                VideoEncoder video =
                        ffmpeg ? new VideoEncoder(output, w, h, fps, wavForVideo) : null) {
            if (glInfo) {
                for (String line : renderer.glInfo().lines()) {
                    System.err.println("mobiface: render: " + line);
                }
            }
            float[] modelWeights = new float[rig.targetCount()];
            BufferedImage image = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
            byte[] rgba = new byte[w * h * 4];
            for (int k = 0; k < frames; k++) {
                rig.evaluate(Performance.frameTime(k, fps), modelWeights);
                renderer.render(modelWeights, image);
                if (video != null) {
                    toRgba(image, rgba);
                    video.writeFrame(rgba);
                }
                if (keepFrames != null) {
                    ContactSheet.writePng(
                            image,
                            keepFrames.resolve(String.format(Locale.ROOT, "frame-%05d.png", k)));
                }
                progress.frame(k + 1);
            }
            if (video != null) {
                video.finish();
            }
        } catch (GlUnavailableException e) {
            // No display or no profile: one line saying what to do, not an internal error's trace.
            System.err.println("mobiface: render: " + Main.oneLine(e.getMessage()));
            return Main.EXIT_INTERNAL;
        } finally {
            if (keepWav == null) {
                Files.deleteIfExists(wavForVideo);
            }
        }
        progress.done();
        if (!quiet) {
            if (ffmpeg) {
                System.err.printf(
                        Locale.ROOT,
                        "mobiface: wrote %s: %d frames at %d fps, %.2f s, %dx%d, %s%n",
                        output,
                        frames,
                        fps,
                        utterance.durationSeconds(),
                        w,
                        h,
                        api.id());
            } else {
                System.err.printf(
                        Locale.ROOT,
                        "mobiface: ffmpeg not found: wrote %d PNG frames to %s and the speech to"
                                + " %s; install ffmpeg (e.g. apt-get install ffmpeg) to get %s%n",
                        frames,
                        keepFrames,
                        keepWav,
                        output);
            }
        }
        return 0;
    }

    /** ARGB ints to RGBA bytes, rows from the top (what ffmpeg's rawvideo rgba expects). */
    static void toRgba(BufferedImage image, byte[] rgba) {
        int w = image.getWidth();
        int h = image.getHeight();
        int i = 0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int p = image.getRGB(x, y);
                rgba[i++] = (byte) (p >> 16);
                rgba[i++] = (byte) (p >> 8);
                rgba[i++] = (byte) p;
                rgba[i++] = (byte) (p >>> 24);
            }
        }
    }

    /** A progress bar on stderr when it is a terminal; nothing otherwise or with --quiet. */
    private static final class Progress {
        private final boolean show;
        private final int total;
        private int shown = -1;

        Progress(boolean quiet, int total) {
            this.show = !quiet && System.console() != null;
            this.total = total;
        }

        void frame(int done) {
            if (!show) {
                return;
            }
            int percent = total == 0 ? 100 : done * 100 / total;
            if (percent != shown) {
                shown = percent;
                int bars = percent / 4;
                System.err.print(
                        "\rrendering ["
                                + "#".repeat(bars)
                                + ".".repeat(25 - bars)
                                + "] "
                                + done
                                + "/"
                                + total
                                + " frames");
                System.err.flush();
            }
        }

        void done() {
            if (show) {
                System.err.println();
            }
        }
    }
}
