package org.mobiface.core.viseme;

import java.io.File;
import java.io.FileInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.mobiface.core.InvalidInputException;

/**
 * The builtin viseme sets and the way to a user's own table ({@code --visemes NAME|FILE}).
 *
 * <p>Builtins are versioned resources beside this class ({@code <name>.visemes}, one commented row
 * per phone; docs/visemes.md): {@code facegen16} (the paper's Table 1, the default), {@code mpeg4}
 * (MPEG-4 FAP 1), {@code oculus15} (Oculus/Meta Lipsync, Ready Player Me targets) and {@code
 * preston-blair} (Rhubarb Lip Sync's mouth shapes). They are read once, on first use.
 *
 * <p>Thread-safe: the builtins are immutable once read, and reading them is guarded by class
 * initialisation.
 */
public final class VisemeSets {
    /** The set used when none is asked for: the paper's Table 1. */
    public static final String DEFAULT = "facegen16";

    private static final List<String> BUILTIN_NAMES =
            Collections.unmodifiableList(
                    Arrays.asList("facegen16", "mpeg4", "oculus15", "preston-blair", "vrm5"));

    private VisemeSets() {}

    /** Loaded on first use (class initialisation is the lock). */
    private static final class Builtins {
        static final Map<String, VisemeSet> BY_NAME = load();

        private static Map<String, VisemeSet> load() {
            Map<String, VisemeSet> sets = new LinkedHashMap<>();
            for (String name : BUILTIN_NAMES) {
                String resource = name + ".visemes";
                // A broken resource of our own is a build fault, not the user's.
                VisemeSet set = readBuiltin(resource);
                if (!set.name().equals(name)) {
                    throw new IllegalStateException(resource + " names itself " + set.name());
                }
                sets.put(name, set.withIpaRows(readBuiltin(name + ".ipa.visemes")));
            }
            return Collections.unmodifiableMap(sets);
        }
    }

    /** A builtin table resource beside this class. */
    private static VisemeSet readBuiltin(String resource) {
        try (InputStream in = VisemeSets.class.getResourceAsStream(resource)) {
            if (in == null) {
                throw new IllegalStateException("missing builtin viseme table " + resource);
            }
            byte[] bytes = readBounded(in, resource);
            return VisemeTableReader.read(resource, VisemeTableReader.decode(resource, bytes));
        } catch (IOException | InvalidInputException | IllegalArgumentException e) {
            throw new IllegalStateException("bad builtin viseme table " + resource, e);
        }
    }

    /**
     * A builtin set by name.
     *
     * @throws InvalidInputException (field {@code --visemes}) if there is no such builtin
     */
    public static VisemeSet builtin(String name) {
        VisemeSet set = name == null ? null : Builtins.BY_NAME.get(name);
        if (set == null) {
            throw InvalidInputException.inField(
                    String.valueOf(name), "--visemes", "expected one of " + namesText());
        }
        return set;
    }

    /** The builtin sets' names: facegen16, mpeg4, oculus15, preston-blair. */
    public static List<String> builtinNames() {
        return BUILTIN_NAMES;
    }

    /**
     * Reads a table from text (format: docs/visemes.md).
     *
     * @param sourceName how errors name the text, e.g. the file name or {@code <text>}
     * @throws InvalidInputException naming the source and the line of the first mistake
     */
    public static VisemeSet parse(String sourceName, String text) {
        return VisemeTableReader.read(sourceName, text);
    }

    /**
     * A builtin set if {@code nameOrPath} names one, else the table file at that path (read as
     * UTF-8, at most 256 KiB).
     *
     * @throws InvalidInputException if it is neither a builtin nor a readable file, or the file is
     *     not a valid table
     */
    public static VisemeSet resolve(String nameOrPath) {
        if (nameOrPath != null && Builtins.BY_NAME.containsKey(nameOrPath)) {
            return Builtins.BY_NAME.get(nameOrPath);
        }
        if (nameOrPath == null || nameOrPath.isEmpty()) {
            throw InvalidInputException.inField(
                    String.valueOf(nameOrPath),
                    "--visemes",
                    "expected one of " + namesText() + " or a table file");
        }
        File file = new File(nameOrPath);
        if (!file.isFile()) {
            throw InvalidInputException.inField(
                    nameOrPath,
                    "--visemes",
                    (file.exists() ? "not a regular file" : "no such builtin set or file")
                            + "; expected one of "
                            + namesText()
                            + " or a table file");
        }
        byte[] bytes;
        try (InputStream in = new FileInputStream(file)) {
            bytes = readBounded(in, nameOrPath);
        } catch (IOException e) {
            throw InvalidInputException.of(nameOrPath, "cannot read: " + e.getMessage())
                    .withCause(e);
        }
        return read(nameOrPath, bytes);
    }

    /**
     * Reads a table from a file's bytes: UTF-8 (a leading byte-order mark is dropped), at most 256
     * KiB.
     *
     * @throws InvalidInputException naming the source and the place of the first mistake
     */
    public static VisemeSet read(String sourceName, byte[] bytes) {
        return VisemeTableReader.read(sourceName, VisemeTableReader.decode(sourceName, bytes));
    }

    /** Reads at most {@link VisemeTableReader#MAX_BYTES}; one byte more means "too large". */
    private static byte[] readBounded(InputStream in, String source) throws IOException {
        byte[] buf = new byte[8192];
        int n = 0;
        int limit = VisemeTableReader.MAX_BYTES + 1;
        while (n < limit) {
            if (n == buf.length) {
                buf = Arrays.copyOf(buf, Math.min(limit, buf.length * 2));
            }
            int r = in.read(buf, n, buf.length - n);
            if (r < 0) {
                break;
            }
            n += r;
        }
        if (n > VisemeTableReader.MAX_BYTES) {
            throw InvalidInputException.of(
                    source,
                    "too large for a viseme table (more than "
                            + VisemeTableReader.MAX_BYTES
                            + " bytes)");
        }
        return Arrays.copyOf(buf, n);
    }

    private static String namesText() {
        return String.join(", ", BUILTIN_NAMES);
    }
}
