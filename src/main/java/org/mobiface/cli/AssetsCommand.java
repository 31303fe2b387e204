package org.mobiface.cli;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import org.mobiface.core.head.HeadLevels;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.TextureImage;
import org.mobiface.core.render.Framing;
import org.mobiface.emulator.gl.GlApi;
import org.mobiface.export.AtomicFiles;
import org.mobiface.export.ContactSheet;
import org.mobiface.export.ImageTextures;
import org.mobiface.export.ModelFiles;
import org.mobiface.export.OutputPaths;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code mobiface model assets}: rebuilds assets/ from the generator, byte for byte. The model
 * files and textures are deterministic (the generator uses only IEEE arithmetic and StrictMath, the
 * writers fixed orders); their SHA-256 sums go into {@code MANIFEST.sha256}, which a test checks
 * against a fresh rebuild. The contact sheet is a GL rendering, so it depends on the driver: it is
 * regenerated with the rest but not in the manifest.
 */
@Command(
        name = "assets",
        mixinStandardHelpOptions = true,
        description = {
            "Rebuilds the default head's assets from the project's own generator.",
            "The master model (.mfm, .glb), its levels of detail (lod/default-head-N.mfm for N ="
                    + " 922, 552, 304, 193, 137), its textures, and the contact sheet; model"
                    + " files and textures are byte-for-byte reproducible (MANIFEST.sha256)."
        })
final class AssetsCommand implements Callable<Integer> {
    static final String MASTER = "default-head";

    @Option(
            names = {"-o", "--output"},
            paramLabel = "DIR",
            description = "Where to write (default: assets/ of the project).")
    Path output;

    @Option(
            names = "--no-sheet",
            description = "Skip the contact sheet (it needs OpenGL: a display or xvfb-run).")
    boolean noSheet;

    @Option(
            names = {"-q", "--quiet"},
            description = "No messages.")
    boolean quiet;

    @Override
    public Integer call() throws IOException {
        Path dir = OutputPaths.folder(output != null ? output : Main.home().resolve("assets"));
        // Sub-folders of the output are ours to make.
        Files.createDirectories(dir.resolve("textures"));
        MorphMesh head = FaceModels.defaultHead();
        Map<String, Path> manifest = new LinkedHashMap<>();
        Path mfm = dir.resolve(MASTER + ModelFiles.BINARY_EXTENSION);
        ModelFiles.write(head, mfm, "binary");
        manifest.put(MASTER + ModelFiles.BINARY_EXTENSION, mfm);
        Path glb = dir.resolve(MASTER + ".glb");
        ModelFiles.write(head, glb, "glb");
        manifest.put(MASTER + ".glb", glb);
        Files.createDirectories(dir.resolve("lod"));
        for (int n : HeadLevels.PAPER_LEVELS) {
            String name = FaceModels.levelFile(n);
            Path level = dir.resolve(name);
            ModelFiles.write(FaceModels.simplifiedLevel(n), level, "binary");
            manifest.put(name, level);
        }
        for (TextureImage t : head.base().textures().values()) {
            Path png = dir.resolve("textures").resolve(t.name() + ".png");
            AtomicFiles.write(png, ImageTextures.INSTANCE.encode(t));
            manifest.put("textures/" + t.name() + ".png", png);
        }
        StringBuilder sums = new StringBuilder();
        for (Map.Entry<String, Path> e : manifest.entrySet()) {
            sums.append(sha256(Files.readAllBytes(e.getValue())))
                    .append("  ")
                    .append(e.getKey())
                    .append('\n');
        }
        AtomicFiles.write(
                dir.resolve("MANIFEST.sha256"), sums.toString().getBytes(StandardCharsets.UTF_8));
        if (!noSheet) {
            ContactSheet.write(
                    head,
                    dir.resolve(MASTER + "-sheet.png"),
                    GlApi.ES2,
                    200,
                    240,
                    0.0,
                    Framing.FACE);
        }
        if (!quiet) {
            System.err.printf(
                    Locale.ROOT,
                    "mobiface: wrote %d reproducible files%s to %s%n",
                    manifest.size(),
                    noSheet ? "" : " and the contact sheet",
                    dir);
        }
        return 0;
    }

    static String sha256(byte[] data) {
        try {
            byte[] d = MessageDigest.getInstance("SHA-256").digest(data);
            StringBuilder sb = new StringBuilder();
            for (byte b : d) {
                sb.append(String.format(Locale.ROOT, "%02x", b & 0xff));
            }
            return sb.toString();
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException(e);
        }
    }
}
