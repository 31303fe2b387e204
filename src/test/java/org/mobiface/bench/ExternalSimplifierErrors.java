package org.mobiface.bench;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.format.ModelFolder;
import org.mobiface.core.format.ObjSetReader;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.head.HeadLevels;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.PoseDistances;

/**
 * The MeshLab and fast-simplification rows of issue 15, which run in Python ({@code
 * tools/compare-simplifiers.py}) and so cannot be called from the JVM: this side writes the default
 * head's master as the OBJ the script reads ({@code --export DIR}), then reads the script's OBJs
 * back and measures them as {@link SimplifierComparison} measures meshoptimizer's ({@code
 * --external DIR}).
 *
 * <p>The tools move vertices (MeshLab's optimal placement, fast-simplification's quadric solution)
 * and give no map from their vertices to ours, so each of the tool's vertices takes the morph
 * deltas of the master vertex nearest to it in the neutral ({@link #carry}): the tool's neutral is
 * its own output, and every target at weight 1 moves each of its vertices as the master moves the
 * nearest one, as the issue did. Then {@link PoseDistances#measure} with the same samples and seed
 * as the other rows, worst pose.
 *
 * <p>Usage (test scope): {@code ExternalSimplifierErrors --export DIR [--unwelded]} or {@code
 * ExternalSimplifierErrors --external DIR [--samples N] [--level 922,552,..]}; a bad argument or
 * file is one line on stderr and exit code 2.
 */
public final class ExternalSimplifierErrors {
    /** The master's neutral in the export directory. */
    static final String MASTER = "master.obj";

    /** The tools as the script names its output files ({@code <tool>-<level>.obj}). */
    static final List<String> TOOLS = List.of("meshlab-qec", "fast-simplification");

    private ExternalSimplifierErrors() {}

    public static void main(String[] args) throws IOException {
        try {
            run(args);
        } catch (InvalidInputException e) {
            System.err.println(e.getMessage());
            System.exit(2);
        }
    }

    private static void run(String[] args) throws IOException {
        Path export = null;
        Path external = null;
        int samples = 20000;
        int[] levels = HeadLevels.PAPER_LEVELS;
        boolean weld = true;
        for (int i = 0; i < args.length; i++) {
            String a = args[i];
            if (a.equals("--unwelded")) {
                weld = false;
                continue;
            }
            if (i + 1 >= args.length) {
                throw InvalidInputException.of(a, "needs a value (see the class's usage)");
            }
            String v = args[++i];
            switch (a) {
                case "--export" -> export = Path.of(v);
                case "--external" -> external = Path.of(v);
                case "--samples" -> samples = positive(a, v);
                case "--level" -> {
                    String[] s = v.split(",");
                    levels = new int[s.length];
                    for (int k = 0; k < s.length; k++) {
                        levels[k] = positive(a, s[k]);
                    }
                }
                default -> throw InvalidInputException.of(a, "unknown argument");
            }
        }
        if ((export == null) == (external == null)) {
            throw InvalidInputException.of(
                    "arguments", "give one of --export DIR and --external DIR");
        }
        if (external != null) {
            for (int n : levels) {
                for (String tool : TOOLS) {
                    Path f = external.resolve(tool + "-" + n + ".obj");
                    if (!Files.isRegularFile(f)) {
                        throw InvalidInputException.of(
                                f.toString(), "not found (run tools/compare-simplifiers.py first)");
                    }
                }
            }
        }
        MorphMesh master = DefaultHead.generate();
        if (export != null) {
            Files.createDirectories(export);
            writeAtomically(export.resolve(MASTER), neutralObj(master, weld));
            System.out.println(
                    export.resolve(MASTER)
                            + ": the neutral of a master of "
                            + master.base().triangleCount()
                            + " triangles");
        } else {
            System.out.print(table(master, external, levels, samples));
        }
    }

    /**
     * The Markdown table: per level ours ({@link HeadLevels#level}, as the shipped levels are) and
     * each tool's OBJ from {@code dir}, with the worst pose and its Hausdorff distance.
     */
    static String table(MorphMesh master, Path dir, int[] levels, int samples) throws IOException {
        StringBuilder t = new StringBuilder();
        t.append(
                String.format(
                        Locale.ROOT,
                        "%nworst-pose Hausdorff, %% of diagonal (%d samples)%n",
                        samples));
        t.append("| level | tool | triangles | worst pose | worst % | tool / ours |\n");
        t.append("|---|---|---|---|---|---|\n");
        for (int n : levels) {
            MorphMesh ours = HeadLevels.level(master, n);
            PoseDistances.Pose oursWorst = SimplifierComparison.worstPose(master, ours, samples);
            row(t, n, "ours", ours, oursWorst, "");
            for (String tool : TOOLS) {
                MorphMesh level = carry(master, read(dir, tool + "-" + n + ".obj"));
                PoseDistances.Pose w = SimplifierComparison.worstPose(master, level, samples);
                row(
                        t,
                        n,
                        tool,
                        level,
                        w,
                        String.format(
                                Locale.ROOT,
                                "%.2f",
                                w.hausdorffPercent() / oursWorst.hausdorffPercent()));
            }
        }
        return t.toString();
    }

    private static void row(
            StringBuilder t,
            int n,
            String tool,
            MorphMesh level,
            PoseDistances.Pose worst,
            String ratio) {
        t.append(
                String.format(
                        Locale.ROOT,
                        "| %d | %s | %d | %s | %.3f | %s |%n",
                        n,
                        tool,
                        level.base().triangleCount(),
                        worst.name(),
                        worst.hausdorffPercent(),
                        ratio));
    }

    /**
     * The neutral as OBJ text, positions and triangles only, every part in one mesh. With {@code
     * weld}, vertices at the same position (the UV seams and the parts' shared borders, which our
     * model splits) are welded, so the tools see one connected surface instead of cuts they would
     * treat as boundaries, as meshoptimizer, which welds by position itself, does; a triangle
     * welding makes degenerate is left out.
     *
     * @param weld false writes every vertex of ours as its own, seams split: the input the issue's
     *     fast-simplification figures evidently came from (BENCHMARKS.md)
     */
    static byte[] neutralObj(MorphMesh m, boolean weld) {
        Mesh b = m.base();
        float[] p = b.positionsView();
        int[] tris = PoseDistances.triangles(b);
        Map<List<Integer>, Integer> welded = new HashMap<>();
        int[] to = new int[b.vertexCount()];
        StringBuilder s = new StringBuilder();
        s.append("# mobiface master neutral, positions ")
                .append(weld ? "welded, " : "as our vertices (seams split), ")
                .append(tris.length / 3)
                .append(" triangles before dropping degenerate ones\n");
        for (int v = 0; v < to.length; v++) {
            List<Integer> key =
                    weld
                            ? List.of(
                                    Float.floatToIntBits(p[3 * v]),
                                    Float.floatToIntBits(p[3 * v + 1]),
                                    Float.floatToIntBits(p[3 * v + 2]))
                            : List.of(v);
            Integer w = welded.get(key);
            if (w == null) {
                w = welded.size();
                welded.put(key, w);
                s.append("v ")
                        .append(p[3 * v])
                        .append(' ')
                        .append(p[3 * v + 1])
                        .append(' ')
                        .append(p[3 * v + 2])
                        .append('\n');
            }
            to[v] = w;
        }
        for (int i = 0; i < tris.length; i += 3) {
            int a = to[tris[i]], c = to[tris[i + 1]], d = to[tris[i + 2]];
            if (a != c && c != d && d != a) {
                s.append("f ")
                        .append(a + 1)
                        .append(' ')
                        .append(c + 1)
                        .append(' ')
                        .append(d + 1)
                        .append('\n');
            }
        }
        return s.toString().getBytes(StandardCharsets.UTF_8);
    }

    /** Writes to a temporary file beside {@code file} and renames it, so no reader sees half. */
    static void writeAtomically(Path file, byte[] data) throws IOException {
        Path tmp = Files.createTempFile(file.toAbsolutePath().getParent(), ".export-", ".tmp");
        try {
            Files.write(tmp, data);
            Files.move(
                    tmp, file, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
        } finally {
            Files.deleteIfExists(tmp);
        }
    }

    /**
     * One tool's OBJ from {@code dir} as a mesh (its positions and triangles; the reader adds
     * normals and a default material); a missing or malformed file is one line.
     */
    static Mesh read(Path dir, String fileName) throws IOException {
        File d = dir.toFile();
        if (!d.isDirectory()) {
            throw InvalidInputException.of(dir.toString(), "not a directory");
        }
        return ObjSetReader.readSingle(ModelFolder.of(d), fileName, null, new ArrayList<>()).base();
    }

    /**
     * {@code simplified} with the master's targets carried to it: each of its vertices takes the
     * position and normal deltas of the master vertex nearest to it in the neutral (the lowest
     * index among equally near ones, so a welded seam vertex takes its first copy's).
     */
    static MorphMesh carry(MorphMesh master, Mesh simplified) {
        float[] mp = master.base().positionsView();
        float[] sp = simplified.positionsView();
        int n = simplified.vertexCount();
        int[] nearest = new int[n];
        for (int i = 0; i < n; i++) {
            double best = Double.POSITIVE_INFINITY;
            for (int v = 0; v < mp.length / 3; v++) {
                double dx = mp[3 * v] - sp[3 * i];
                double dy = mp[3 * v + 1] - sp[3 * i + 1];
                double dz = mp[3 * v + 2] - sp[3 * i + 2];
                double d = dx * dx + dy * dy + dz * dz;
                if (d < best) {
                    best = d;
                    nearest[i] = v;
                }
            }
        }
        int masterCount = master.base().vertexCount();
        List<MorphTarget> targets = new ArrayList<>();
        for (MorphTarget t : master.targets()) {
            float[] dp = new float[3 * masterCount];
            float[] dn = new float[3 * masterCount];
            int[] v = t.verticesView();
            for (int k = 0; k < v.length; k++) {
                System.arraycopy(t.positionDeltasView(), 3 * k, dp, 3 * v[k], 3);
                System.arraycopy(t.normalDeltasView(), 3 * k, dn, 3 * v[k], 3);
            }
            float[] lp = new float[3 * n];
            float[] ln = new float[3 * n];
            for (int i = 0; i < n; i++) {
                System.arraycopy(dp, 3 * nearest[i], lp, 3 * i, 3);
                System.arraycopy(dn, 3 * nearest[i], ln, 3 * i, 3);
            }
            targets.add(MorphTarget.fromDeltas(t.name(), n, lp, ln, 0f));
        }
        return new MorphMesh(simplified, targets, List.of());
    }

    /** {@code value} as a positive int, else one line naming {@code option} (a user error). */
    public static int positive(String option, String value) {
        try {
            int v = Integer.parseInt(value.trim());
            if (v > 0) {
                return v;
            }
        } catch (NumberFormatException e) {
            // the message below
        }
        throw InvalidInputException.of(option, "expected a positive integer, got '" + value + "'");
    }
}
