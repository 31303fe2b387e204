package org.mobiface.export;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.List;

/**
 * Writes files so that nothing is ever half-written: the content goes to a temporary file in the
 * same folder, which is renamed over the target only when complete. On failure the temporary file
 * is removed and the target is untouched. The target is checked first ({@link
 * OutputPaths#checkFile}): a folder, a missing folder (never created here) or an unwritable one is
 * an {@link org.mobiface.core.InvalidInputException}, one line for the user. Thread-safe (no shared
 * state).
 */
public final class AtomicFiles {
    private AtomicFiles() {}

    /** Writes the content produced by {@code body}. */
    public static void write(Path target, IoConsumer<OutputStream> body) throws IOException {
        Path abs = target.toAbsolutePath();
        OutputPaths.checkFile(target);
        Path tmp;
        try {
            tmp = Files.createTempFile(abs.getParent(), "." + abs.getFileName() + ".", ".tmp");
        } catch (IOException e) {
            throw OutputPaths.cannotWrite(target, e);
        }
        boolean done = false;
        try {
            readableByAll(tmp, abs);
            try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(tmp))) {
                body.accept(out);
            }
            moveOver(tmp, abs);
            done = true;
        } finally {
            if (!done) {
                Files.deleteIfExists(tmp);
            }
        }
    }

    /**
     * Renames a finished temporary file or folder over its target, atomically where the file system
     * can. A target that turned into a folder meanwhile is the user's error, as in {@link
     * OutputPaths#checkFile}.
     */
    public static void moveOver(Path from, Path to) throws IOException {
        try {
            try {
                Files.move(
                        from,
                        to,
                        StandardCopyOption.ATOMIC_MOVE,
                        StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(from, to, StandardCopyOption.REPLACE_EXISTING);
            }
        } catch (java.nio.file.FileSystemException e) {
            throw OutputPaths.cannotWrite(to, e);
        }
    }

    /**
     * Temporary files are created owner-only; the result should look like any file the user writes:
     * the old file's permissions, or rw-r--r--.
     */
    private static void readableByAll(Path tmp, Path target) throws IOException {
        if (!Files.getFileStore(tmp).supportsFileAttributeView("posix")) {
            return;
        }
        Files.setPosixFilePermissions(
                tmp,
                Files.exists(target)
                        ? Files.getPosixFilePermissions(target)
                        : PosixFilePermissions.fromString("rw-r--r--"));
    }

    /** Writes bytes. */
    public static void write(Path target, byte[] content) throws IOException {
        write(target, out -> out.write(content));
    }

    /** Deletes a file or a folder with everything in it; nothing when it does not exist. */
    public static void deleteTree(Path p) throws IOException {
        if (!Files.exists(p)) {
            return;
        }
        if (Files.isDirectory(p)) {
            List<Path> children = new ArrayList<>();
            try (DirectoryStream<Path> ds = Files.newDirectoryStream(p)) {
                ds.forEach(children::add);
            }
            for (Path c : children) {
                deleteTree(c);
            }
        }
        Files.delete(p);
    }

    /** A consumer that may throw IOException. */
    @FunctionalInterface
    public interface IoConsumer<T> {
        void accept(T t) throws IOException;
    }
}
