package org.mobiface.core.format;

import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.FileInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.mobiface.core.InvalidInputException;

/**
 * A flat folder of model files (an OBJ set, a glTF file beside its buffers and images), seen by
 * name so the readers work the same on a file system, in Android assets or in memory. The names are
 * plain file names, never paths: a reader asks for {@code "neutral.obj"} or {@code "skin.png"}.
 * Implementations must be safe for concurrent reads.
 */
public interface ModelFolder {
    /** A name for messages, e.g. the folder's path. */
    String name();

    /** The file names in the folder, sorted. */
    List<String> list() throws IOException;

    /**
     * The whole content of a file, or null if there is none of that name.
     *
     * @throws InvalidInputException if the file exceeds {@link ModelLimits#MAX_FILE_BYTES}
     */
    byte[] read(String fileName) throws IOException;

    /** The folder of a {@link File} directory. File names with a path separator are refused. */
    static ModelFolder of(File dir) {
        return new ModelFolder() {
            @Override
            public String name() {
                return dir.getPath();
            }

            @Override
            public List<String> list() throws IOException {
                String[] names = dir.list();
                if (names == null) {
                    throw new IOException("cannot list " + dir);
                }
                Arrays.sort(names);
                List<String> files = new ArrayList<>();
                for (String n : names) {
                    if (new File(dir, n).isFile()) {
                        files.add(n);
                    }
                }
                return files;
            }

            @Override
            public byte[] read(String fileName) throws IOException {
                if (fileName.isEmpty()
                        || fileName.indexOf('/') >= 0
                        || fileName.indexOf('\\') >= 0
                        || fileName.equals("..")
                        || fileName.equals(".")) {
                    // A model must not reach outside its folder (no "../../etc/passwd" textures).
                    return null;
                }
                File f = new File(dir, fileName);
                if (!f.isFile()) {
                    return null;
                }
                if (f.length() > ModelLimits.MAX_FILE_BYTES) {
                    throw InvalidInputException.of(
                            f.getPath(),
                            "file of "
                                    + f.length()
                                    + " bytes exceeds the limit of "
                                    + ModelLimits.MAX_FILE_BYTES);
                }
                try (InputStream in = new FileInputStream(f)) {
                    return readBounded(in, f.getPath());
                }
            }
        };
    }

    /**
     * Reads a stream to its end, refusing more than {@link ModelLimits#MAX_FILE_BYTES}.
     *
     * @param source name for the error message
     */
    public static byte[] readBounded(InputStream in, String source) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        byte[] buf = new byte[65536];
        long total = 0;
        int n;
        while ((n = in.read(buf)) > 0) {
            total += n;
            if (total > ModelLimits.MAX_FILE_BYTES) {
                throw InvalidInputException.of(
                        source,
                        "file exceeds the limit of " + ModelLimits.MAX_FILE_BYTES + " bytes");
            }
            out.write(buf, 0, n);
        }
        return out.toByteArray();
    }
}
