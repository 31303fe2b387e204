package org.mobiface.cli;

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
import org.mobiface.core.rig.RoleMapping;
import org.mobiface.core.speech.Utterance;
import org.mobiface.export.ImageTextures;
import org.mobiface.export.ModelFiles;
import org.mobiface.export.OutputPaths;
import org.mobiface.export.WavFiles;
import org.mobiface.export.gltf.GltfWriter;
import org.mobiface.export.gltf.MorphAnimation;
import org.mobiface.export.gltf.PerformanceAnimation;
import org.mobiface.export.web.WebPlayer;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code mobiface export}: a script spoken and animated into an animated glTF (the model plus one
 * morph-weight animation, the speech WAV beside it) or an offline web player around one.
 */
@Command(
        name = "export",
        mixinStandardHelpOptions = true,
        description = {
            "Speaks a script and writes the model with its animation: an animated glTF (.glb or"
                    + " .gltf) with the speech WAV beside it, or a web player folder (index.html,"
                    + " the .glb, the .wav and a pinned three.js) that works offline.",
            "Same input and seed give byte-identical files."
        },
        footer = {
            "",
            "Formats (without --format, the -o extension decides):",
            "  glb   binary glTF: OUT.glb and OUT.wav (.glb).",
            "  gltf  one self-contained JSON glTF: OUT.gltf and OUT.wav (.gltf).",
            "  web   a folder: index.html, talk.glb, talk.wav, three/ (a folder, or a .html",
            "        file name: that page in its folder). Serve it: mobiface serve DIR.",
            "",
            "Examples:",
            "  mobiface export examples/paper.xml -o paper.glb",
            "  mobiface export --text \"Hello there.\" -o hello.gltf --keys sparse",
            "  mobiface export examples/paper.xml -o player && mobiface serve player",
            ""
        })
final class ExportCommand implements Callable<Integer> {
    /** Default largest weight error of {@code --keys sparse}. */
    static final double DEFAULT_KEY_ERROR = 0.001;

    @Mixin ScriptArgument scriptArgument;

    @Mixin SpeechOptions speech;

    @Option(
            names = {"-o", "--output"},
            paramLabel = "OUT",
            required = true,
            description = "talk.glb, talk.gltf, or a folder (or .html) for the web player.")
    Path output;

    @Option(
            names = "--format",
            paramLabel = "FORMAT",
            description = "glb, gltf or web (default: from the -o extension; a folder is web).")
    String format;

    @Mixin ModelOptions models;

    @Mixin AudioOptions audio;

    @Option(
            names = "--fps",
            paramLabel = "N",
            defaultValue = "30",
            description = "Keys per second (1-240, default ${DEFAULT-VALUE}).")
    int fps;

    @Option(
            names = "--keys",
            paramLabel = "dense|sparse",
            defaultValue = "dense",
            description =
                    "dense: a key every frame (default); sparse: only the keys needed to keep every"
                            + " weight within --key-error of the dense curve at all times.")
    String keys;

    @Option(
            names = "--key-error",
            paramLabel = "E",
            defaultValue = "0.001",
            description = "Largest weight error of --keys sparse (default ${DEFAULT-VALUE}).")
    double keyError;

    @Option(
            names = {"-q", "--quiet"},
            description = "No messages on stderr, only errors.")
    boolean quiet;

    enum Format {
        GLB,
        GLTF,
        WEB
    }

    @Override
    public Integer call() throws IOException {
        if (fps < 1 || fps > 240) {
            throw InvalidInputException.inField(
                    "command line", "--fps", "expected 1 to 240, got " + fps);
        }
        if (!keys.equals("dense") && !keys.equals("sparse")) {
            throw InvalidInputException.inField(
                    "command line", "--keys", "expected dense or sparse, got " + keys);
        }
        if (!(keyError > 0 && keyError < 1)) {
            throw InvalidInputException.inField(
                    "command line", "--key-error", "expected a weight error in (0, 1)");
        }
        Format chosen = format(output, format);
        Path abs = output.toAbsolutePath();
        Path dir = chosen == Format.WEB && !isHtml(abs) ? abs : abs.getParent();
        if (dir == abs) {
            OutputPaths.checkFolder(dir);
        } else {
            OutputPaths.checkFile(abs);
        }
        List<String> warnings = new ArrayList<>();
        MorphMesh mesh = FaceModels.read(models.model, warnings);
        RoleMapping mapping = models.mapping();
        Speaking.Spoken spoken =
                Speaking.utterance(scriptArgument, speech, audio, Speaking.stderrUnless(quiet));
        Utterance utterance = spoken.utterance;
        Performance performance =
                Performance.of(
                        utterance,
                        speech.visemeSet(ModelOptions.roles(mesh, mapping)),
                        speech.animationOptions());
        String name = animationName(scriptArgument.script, speech.text);

        String stem = chosen == Format.WEB ? "talk" : stem(abs.getFileName().toString());
        String wavName = stem + ".wav";
        MorphAnimation anim =
                PerformanceAnimation.sample(
                        performance, mesh, mapping, fps, name, wavName, warnings);
        int denseKeys = anim.keyCount();
        if (keys.equals("sparse")) {
            anim = anim.sparse(keyError);
        }
        if (!quiet) {
            for (String w : warnings) {
                System.err.println("mobiface: warning: " + w);
            }
        }
        byte[] file =
                chosen == Format.GLTF
                        ? GltfWriter.gltf(mesh, ImageTextures.INSTANCE, anim)
                        : GltfWriter.glb(mesh, ImageTextures.INSTANCE, anim);
        Path written;
        if (chosen == Format.WEB) {
            String page = isHtml(abs) ? abs.getFileName().toString() : "index.html";
            WebPlayer.write(
                    dir,
                    page,
                    stem + ".glb",
                    file,
                    wavName,
                    utterance,
                    name,
                    licence(models.model));
            written = dir.resolve(page);
        } else {
            WavFiles.write(utterance, dir.resolve(wavName));
            ModelFiles.writeFile(file, abs);
            written = abs;
        }
        if (!quiet) {
            System.err.printf(
                    Locale.ROOT,
                    "mobiface: %s: %s with %s (%.2f s, %d of %d keys, %d targets, %d bytes of glTF)"
                            + " and %s%n",
                    spoken.source,
                    written,
                    name,
                    utterance.durationSeconds(),
                    anim.keyCount(),
                    denseKeys,
                    anim.targetCount(),
                    file.length,
                    wavName);
        }
        return 0;
    }

    /** The model file's licence line, for the web page (none for the default head). */
    private static String licence(String model) throws IOException {
        return FaceModels.isDefault(model) ? null : ModelLicence.of(Path.of(model));
    }

    static Format format(Path output, String format) {
        if (format != null) {
            switch (format) {
                case "glb":
                    return Format.GLB;
                case "gltf":
                    return Format.GLTF;
                case "web":
                    return Format.WEB;
                default:
                    throw InvalidInputException.inField(
                            format, "--format", "expected glb, gltf or web");
            }
        }
        String n = output.getFileName().toString().toLowerCase(Locale.ROOT);
        if (n.endsWith(".glb")) {
            return Format.GLB;
        }
        if (n.endsWith(".gltf")) {
            return Format.GLTF;
        }
        if (isHtml(output) || Files.isDirectory(output) || !n.contains(".")) {
            return Format.WEB;
        }
        throw InvalidInputException.inField(
                output.toString(),
                "-o",
                "expected a .glb, .gltf or .html file or a folder (or give --format)");
    }

    private static boolean isHtml(Path p) {
        return p.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".html");
    }

    private static String stem(String fileName) {
        int dot = fileName.lastIndexOf('.');
        return dot > 0 ? fileName.substring(0, dot) : fileName;
    }

    /** The script's file name without extension; {@code text} or {@code stdin} otherwise. */
    static String animationName(Path script, String text) {
        if (text != null || script == null) {
            return "text";
        }
        if (script.toString().equals("-")) {
            return "stdin";
        }
        return stem(script.getFileName().toString());
    }
}
