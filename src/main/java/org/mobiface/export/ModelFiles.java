package org.mobiface.export;

import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.format.BinaryModelFormat;
import org.mobiface.core.format.ModelFolder;
import org.mobiface.core.format.ObjSetReader;
import org.mobiface.core.format.ObjSetWriter;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.export.gltf.GltfReader;
import org.mobiface.export.gltf.GltfWriter;

/**
 * Model files for the command line: reads a model by what the path is (a folder is an OBJ set,
 * {@code .gltf}/{@code .glb} glTF, {@code .obj} one OBJ or, if it is a set's {@code neutral.obj},
 * its set) and writes one atomically (to a temporary file or folder beside the target, then
 * renamed), so a failed write never leaves half a model. Stateless and thread-safe; two writers of
 * the same path race as file systems do (the last rename wins).
 */
public final class ModelFiles {
    /** File name ending of the compact binary format (docs/binary-format.md). */
    public static final String BINARY_EXTENSION = ".mfm";

    /** Formats {@link #write} knows. */
    public static final List<String> FORMATS = List.of("objset", "gltf", "glb", "binary");

    private ModelFiles() {}

    /**
     * Reads a model.
     *
     * @param warnings receives one line per recoverable problem (a missing texture, ...)
     * @throws InvalidInputException on bad input, naming the file and place
     */
    public static MorphMesh read(Path in, List<String> warnings) throws IOException {
        if (Files.isDirectory(in)) {
            return ObjSetReader.read(ModelFolder.of(in.toFile()), ImageTextures.INSTANCE, warnings);
        }
        if (!Files.isRegularFile(in)) {
            throw InvalidInputException.of(in.toString(), "no such file or folder");
        }
        String name = in.getFileName().toString();
        String lower = name.toLowerCase(Locale.ROOT);
        Path dir = in.toAbsolutePath().getParent();
        if (lower.endsWith(".gltf") || lower.endsWith(".glb")) {
            return GltfReader.read(in, ImageTextures.INSTANCE, warnings);
        }
        if (lower.endsWith(".obj")) {
            ModelFolder folder = ModelFolder.of(dir.toFile());
            if (name.equals(ObjSetReader.NEUTRAL)) {
                return ObjSetReader.read(folder, ImageTextures.INSTANCE, warnings);
            }
            return ObjSetReader.readSingle(folder, name, ImageTextures.INSTANCE, warnings);
        }
        if (lower.endsWith(BINARY_EXTENSION)) {
            try (InputStream s = new BufferedInputStream(Files.newInputStream(in))) {
                return BinaryModelFormat.read(in.toString(), s);
            }
        }
        throw InvalidInputException.of(
                in.toString(),
                "unknown model type (expected a folder, .obj, .gltf, .glb or "
                        + BINARY_EXTENSION
                        + ")");
    }

    /**
     * Writes a model atomically.
     *
     * @param format {@code objset} (out is a folder), {@code gltf}, {@code glb} or {@code binary}
     */
    public static void write(MorphMesh m, Path out, String format) throws IOException {
        Path abs = out.toAbsolutePath();
        switch (format) {
            case "objset" -> writeFolder(ObjSetWriter.write(m, ImageTextures.INSTANCE), abs);
            case "gltf" -> writeFile(GltfWriter.gltf(m, ImageTextures.INSTANCE), abs);
            case "glb" -> writeFile(GltfWriter.glb(m, ImageTextures.INSTANCE), abs);
            case "binary" -> writeStream(abs, s -> BinaryModelFormat.write(m, s));
            default ->
                    throw InvalidInputException.inField(
                            "--format", format, "expected one of " + String.join(", ", FORMATS));
        }
    }

    /**
     * The format {@link #write} gives a path by its name: {@code .glb}, {@code .gltf}, the binary
     * extension, and a name without an extension is an OBJ set's folder.
     *
     * @throws InvalidInputException naming {@code --format} when the name says nothing
     */
    public static String formatOf(Path out) {
        String n = out.getFileName().toString().toLowerCase(Locale.ROOT);
        if (n.endsWith(".glb")) {
            return "glb";
        }
        if (n.endsWith(".gltf")) {
            return "gltf";
        }
        if (n.endsWith(BINARY_EXTENSION)) {
            return "binary";
        }
        if (!n.contains(".")) {
            return "objset";
        }
        throw InvalidInputException.inField(
                "command line",
                "--format",
                "cannot tell the format of " + out + "; give " + String.join(", ", FORMATS));
    }

    /** Something that writes a whole file to a stream (a format's writer). */
    public interface StreamWriter {
        void write(OutputStream out) throws IOException;
    }

    /** Writes bytes to a temporary file beside {@code target}, then renames it over the target. */
    public static void writeFile(byte[] data, Path target) throws IOException {
        writeStream(target, out -> out.write(data));
    }

    /**
     * Lets {@code writer} fill a temporary file beside {@code target}, then renames it over the
     * target; if the writer throws, the target is untouched and the temporary file removed.
     */
    public static void writeStream(Path target, StreamWriter writer) throws IOException {
        AtomicFiles.write(target, writer::write);
    }

    /**
     * Writes files into a temporary folder beside {@code target}, then renames it to the target. An
     * existing target folder is renamed aside first and deleted after, so a reader sees the old set
     * or the new one (there is a moment with neither: no file system renames a folder over a
     * non-empty one atomically).
     */
    static void writeFolder(Map<String, byte[]> files, Path target) throws IOException {
        OutputPaths.checkFolder(target);
        Path tmp;
        try {
            tmp = Files.createTempDirectory(target.getParent(), "." + target.getFileName() + ".");
        } catch (IOException e) {
            throw OutputPaths.cannotWrite(target, e);
        }
        Path old = null;
        try {
            if (Files.getFileStore(tmp).supportsFileAttributeView("posix")) {
                // Temporary folders are owner-only; the set should look like any folder.
                Files.setPosixFilePermissions(tmp, PosixFilePermissions.fromString("rwxr-xr-x"));
            }
            for (Map.Entry<String, byte[]> e : files.entrySet()) {
                Files.write(tmp.resolve(e.getKey()), e.getValue());
            }
            if (Files.exists(target)) {
                old =
                        target.resolveSibling(
                                "." + target.getFileName() + ".old-" + System.nanoTime());
                AtomicFiles.moveOver(target, old);
            }
            AtomicFiles.moveOver(tmp, target);
        } finally {
            AtomicFiles.deleteTree(tmp);
            if (old != null) {
                AtomicFiles.deleteTree(old);
            }
        }
    }
}
