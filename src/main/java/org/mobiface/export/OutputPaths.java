package org.mobiface.export;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.mobiface.core.InvalidInputException;

/**
 * The one check every writer makes before it writes: an output file must not be a folder, its
 * folder must exist (it is never created silently: a typo in a path would otherwise scatter
 * folders) and be writable. Each failure is the user's to fix, so it is an {@link
 * InvalidInputException} naming the path and, for a missing folder, which folder: the command line
 * prints it as one line and exits 2. Commands call these up front, before any slow work; {@link
 * AtomicFiles} and {@link ModelFiles} call them again at the moment of writing. Stateless and
 * thread-safe.
 */
public final class OutputPaths {
    private OutputPaths() {}

    /**
     * Checks that {@code file} can be written as a file.
     *
     * @throws InvalidInputException when it is a folder, its folder is missing, not a folder, or
     *     not writable
     */
    public static void checkFile(Path file) {
        if (Files.isDirectory(file)) {
            throw InvalidInputException.of(
                    file.toString(), "is a folder; expected the name of a file to write");
        }
        checkParent(file);
    }

    /**
     * Checks that {@code dir} can be written as a folder: it is one already, or it does not exist
     * and its parent folder does (then it is created when written).
     */
    public static void checkFolder(Path dir) {
        if (Files.exists(dir)) {
            if (!Files.isDirectory(dir)) {
                throw InvalidInputException.of(
                        dir.toString(),
                        "exists and is not a folder; expected a folder to write to");
            }
            if (!Files.isWritable(dir)) {
                throw InvalidInputException.of(dir.toString(), "folder is not writable");
            }
            return;
        }
        checkParent(dir);
    }

    /**
     * Checks {@code dir} like {@link #checkFolder} and creates it (only it, never a missing
     * parent).
     *
     * @return {@code dir}
     */
    public static Path folder(Path dir) throws IOException {
        checkFolder(dir);
        if (!Files.isDirectory(dir)) {
            try {
                Files.createDirectory(dir);
            } catch (IOException e) {
                throw InvalidInputException.of(dir.toString(), "cannot create the folder: " + e)
                        .withCause(e);
            }
        }
        return dir;
    }

    /**
     * The folder of {@code target} must exist, be a folder and be writable. The folder is named as
     * the user wrote it when the path has one, else as the absolute working folder.
     */
    private static void checkParent(Path target) {
        Path parent = target.toAbsolutePath().getParent();
        if (parent == null) {
            throw InvalidInputException.of(target.toString(), "expected a file or folder name");
        }
        String shown =
                target.getParent() != null ? target.getParent().toString() : parent.toString();
        if (!Files.exists(parent)) {
            throw InvalidInputException.of(
                    target.toString(),
                    "folder "
                            + shown
                            + " does not exist (create it first; it is not made for you)");
        }
        if (!Files.isDirectory(parent)) {
            throw InvalidInputException.of(target.toString(), shown + " is not a folder");
        }
        if (!Files.isWritable(parent)) {
            throw InvalidInputException.of(
                    target.toString(), "folder " + shown + " is not writable");
        }
    }

    /**
     * The one line for an I/O failure while creating the temporary file beside {@code target} (a
     * race with the checks, or a file system that refuses): still the user's to fix.
     */
    static InvalidInputException cannotWrite(Path target, IOException e) {
        String why = e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
        if (e instanceof java.nio.file.FileSystemException fse && fse.getReason() != null) {
            why = fse.getReason();
        }
        return InvalidInputException.of(target.toString(), "cannot write: " + why).withCause(e);
    }
}
