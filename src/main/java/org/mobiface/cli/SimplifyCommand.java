package org.mobiface.cli;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.TreeSet;
import java.util.concurrent.Callable;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.format.BinaryModelFormat;
import org.mobiface.core.head.HeadLevels;
import org.mobiface.core.mesh.MorphAwareSimplifier;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.PoseDistances;
import org.mobiface.export.AtomicFiles;
import org.mobiface.export.ModelFiles;
import org.mobiface.export.OutputPaths;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code mobiface simplify}: levels of detail of a face model, one file per level, and a report of
 * how far each level is from the full model in every pose (docs/simplification.md).
 */
@Command(
        name = "simplify",
        mixinStandardHelpOptions = true,
        description = {
            "Makes levels of detail of a face model with the morph-aware simplifier: one model per"
                    + " level, every morph target kept valid.",
            "The report gives, per level and per pose (neutral and each target at weight 1), the"
                    + " two-sided Hausdorff and RMS distance to the full model in %% of its"
                    + " bounding-box diagonal, with triangles, vertices, memory bytes and time."
        },
        footer = {
            "",
            "The default head keeps every part while the budget allows; below that the eye"
                    + " sockets, tongue and teeth are left out in that order (the mouth cavity"
                    + " never is). A level the mesh cannot reach is written at the smallest count"
                    + " reached, with a note (best effort).",
            "",
            "Examples:",
            "  mobiface simplify -t 922,552,304,193,137 -o lod --report lod/report.json",
            "  mobiface simplify head.glb -t 500 -o out --format glb",
            ""
        })
final class SimplifyCommand implements Callable<Integer> {
    /** Most levels one run makes. */
    static final int MAX_LEVELS = 32;

    @Parameters(
            index = "0",
            arity = "0..1",
            paramLabel = "MODEL",
            description =
                    "Face model: an OBJ set folder, .gltf, .glb or .mfm file (default: the default"
                            + " head's master).")
    String model;

    @Option(
            names = {"-t", "--triangles"},
            paramLabel = "N,N,...",
            split = ",",
            required = true,
            description = "Triangle counts of the levels, e.g. 922,552,304,193,137.")
    List<Integer> triangles;

    @Option(
            names = {"-o", "--output"},
            paramLabel = "DIR",
            required = true,
            description = "Folder to write the levels to (NAME-N.mfm, NAME-N.glb or NAME-N/).")
    Path output;

    @Option(
            names = "--format",
            paramLabel = "FORMAT",
            defaultValue = "binary",
            description = "objset, glb or binary (default: ${DEFAULT-VALUE}, the compact .mfm).")
    String format;

    @Option(
            names = "--report",
            paramLabel = "FILE",
            description = "Also write the JSON report there.")
    Path report;

    @Option(
            names = "--target-blind",
            description = "Rank collapses by the neutral pose only (the baseline of the report).")
    boolean targetBlind;

    @Option(
            names = "--samples",
            paramLabel = "N",
            defaultValue = "20000",
            description = "Surface samples per side and pose for the distances (default: 20000).")
    int samples;

    @Option(
            names = "--place",
            paramLabel = "PART[,PART...]",
            split = ",",
            description =
                    "Move the kept vertex to the error quadric's optimum where its position is"
                            + " free (both ends interior and moved by no target) in these parts;"
                            + " off by default: on the default head it lowers 922 and 552 and"
                            + " raises the lower levels (docs/simplification.md).")
    List<String> place = new ArrayList<>();

    @Option(
            names = "--interior",
            description =
                    "Also charge each collapse for the master's points it leaves off the new"
                            + " triangles, in every pose (memory-based error); off by default: on"
                            + " the default head, with --place skin,eyes,eyeSockets, it lowers"
                            + " every level, but the target-blind ones too, and it takes about"
                            + " four times as long (docs/simplification.md).")
    boolean interior;

    @Option(
            names = "--fit",
            description =
                    "After simplifying, move each level's vertices toward the model's surface in"
                            + " every pose (in the neutral with --target-blind; least squares over"
                            + " samples of both surfaces; locked vertices, feature points and"
                            + " closures stay; docs/simplification.md).")
    boolean fit;

    @Option(
            names = "--swap",
            description =
                    "After simplifying (and fitting), swap each quad's diagonal where the other"
                            + " one follows the model's surface more closely in every pose (in the"
                            + " neutral with --target-blind) and the texture does not move;"
                            + " vertices, texture coordinates and deltas stay. The default head's"
                            + " shipped levels are made so (docs/simplification.md).")
    boolean swap;

    @Option(
            names = {"-q", "--quiet"},
            description = "No messages on stderr, only errors.")
    boolean quiet;

    @Override
    public Integer call() throws IOException {
        if (!List.of("objset", "glb", "binary").contains(format)) {
            throw InvalidInputException.inField(
                    "command line", "--format", "expected objset, glb or binary, got " + format);
        }
        if (triangles.isEmpty() || triangles.size() > MAX_LEVELS) {
            throw InvalidInputException.inField(
                    "command line", "--triangles", "expected 1 to " + MAX_LEVELS + " counts");
        }
        for (Integer n : triangles) {
            if (n == null || n <= 0) {
                throw InvalidInputException.inField(
                        "command line",
                        "--triangles",
                        "expected positive triangle counts, got " + n);
            }
        }
        if (samples < 0 || samples > 1_000_000) {
            throw InvalidInputException.inField(
                    "command line", "--samples", "expected 0 to 1000000, got " + samples);
        }
        OutputPaths.checkFolder(output);
        if (report != null
                && !output.toAbsolutePath().equals(report.toAbsolutePath().getParent())) {
            // (A report inside the output folder is checked once that folder exists.)
            OutputPaths.checkFile(report);
        }
        List<String> warnings = new ArrayList<>();
        boolean isDefault = FaceModels.isDefault(model);
        MorphMesh full = FaceModels.read(model, warnings);
        ModelCommand.warnAll(warnings);
        String name = isDefault ? AssetsCommand.MASTER : stem(Paths.get(model));
        // Each count once, finest first.
        TreeSet<Integer> counts = new TreeSet<>(java.util.Comparator.reverseOrder());
        counts.addAll(triangles);

        String[] placed = place.toArray(new String[0]);
        List<String> parts = new ArrayList<>();
        for (var part : full.base().parts()) {
            parts.add(part.name());
        }
        for (String p : placed) {
            if (!parts.contains(p)) {
                throw InvalidInputException.inField(
                        "command line",
                        "--place",
                        "the model has no part '"
                                + p
                                + "'; its parts: "
                                + String.join(", ", parts));
            }
        }
        ByteArrayOutputStream json = new ByteArrayOutputStream();
        try (JsonGenerator g = new JsonFactory().createGenerator(json, JsonEncoding.UTF8)) {
            g.useDefaultPrettyPrinter();
            g.writeStartObject();
            g.writeStringField("model", isDefault ? "default" : model);
            g.writeNumberField("triangles", full.base().triangleCount());
            g.writeNumberField("vertices", full.base().vertexCount());
            g.writeNumberField("memoryBytes", BinaryModelFormat.memoryBytes(full));
            g.writeStringField("error", targetBlind ? "target-blind" : "morph-aware");
            g.writeNumberField("samples", samples);
            g.writeBooleanField("interiorError", interior);
            g.writeBooleanField("fit", fit);
            g.writeBooleanField("swap", swap);
            g.writeArrayFieldStart("placedParts");
            for (String part : placed) {
                g.writeString(part);
            }
            g.writeEndArray();
            g.writeArrayFieldStart("levels");
            for (int n : counts) {
                long t0 = System.nanoTime();
                MorphAwareSimplifier.Result r =
                        isDefault
                                ? HeadLevels.simplify(full, n, !targetBlind, interior, placed)
                                : MorphAwareSimplifier.simplify(
                                        full,
                                        MorphAwareSimplifier.Options.builder()
                                                .targetTriangles(n)
                                                .morphAware(!targetBlind)
                                                .optimalPlacement(placed)
                                                .interiorError(interior)
                                                .fitPositions(fit)
                                                .swapEdges(swap)
                                                .build());
                if (fit && isDefault) {
                    r = HeadLevels.fitted(full, r, !targetBlind);
                }
                if (swap && isDefault) {
                    r = r.swap(full, !targetBlind);
                }
                MorphMesh level = isDefault ? HeadLevels.tuckEyes(r.mesh()) : r.mesh();
                double seconds = (System.nanoTime() - t0) / 1e9;
                Path out = OutputPaths.folder(output).resolve(name + "-" + n + extension());
                ModelFiles.write(level, out, format);
                List<PoseDistances.Pose> poses = PoseDistances.measure(full, level, samples, 1);
                if (!quiet) {
                    System.err.printf(
                            Locale.ROOT,
                            "mobiface: simplify: %d -> %d triangles in %.2f s, worst pose %.3f %%"
                                    + " of the diagonal (Hausdorff), %s%n",
                            n,
                            r.triangleCount(),
                            seconds,
                            PoseDistances.worstHausdorff(poses),
                            out);
                    if (!r.reachedTarget() || r.nonManifoldEdgeCount() > 0) {
                        System.err.println("mobiface: simplify: note: " + r.note());
                    }
                    if (r.nonManifoldEdgeCount() > 0) {
                        System.err.println(
                                "mobiface: simplify: note: "
                                        + r.nonManifoldEdgeCount()
                                        + " non-manifold edges kept as they are (their ends"
                                        + " locked)");
                    }
                }
                g.writeStartObject();
                g.writeNumberField("target", n);
                g.writeNumberField("triangles", r.triangleCount());
                g.writeNumberField("vertices", level.base().vertexCount());
                g.writeNumberField("memoryBytes", BinaryModelFormat.memoryBytes(level));
                g.writeNumberField("seconds", ModelCommand.round(seconds, 3));
                g.writeBooleanField("reachedTarget", r.reachedTarget());
                g.writeStringField("note", r.note());
                g.writeStringField("file", out.getFileName().toString());
                g.writeArrayFieldStart("parts");
                for (var p : level.base().parts()) {
                    g.writeStartObject();
                    g.writeStringField("name", p.name());
                    g.writeNumberField("triangles", p.triangleCount());
                    g.writeEndObject();
                }
                g.writeEndArray();
                g.writeNumberField(
                        "worstHausdorffPercent",
                        ModelCommand.round(PoseDistances.worstHausdorff(poses), 4));
                g.writeArrayFieldStart("poses");
                for (PoseDistances.Pose p : poses) {
                    g.writeStartObject();
                    g.writeStringField("pose", p.name());
                    g.writeNumberField(
                            "hausdorffPercent", ModelCommand.round(p.hausdorffPercent(), 4));
                    g.writeNumberField("rmsPercent", ModelCommand.round(p.rmsPercent(), 4));
                    g.writeEndObject();
                }
                g.writeEndArray();
                g.writeEndObject();
            }
            g.writeEndArray();
            g.writeEndObject();
        }
        json.write('\n');
        if (report != null) {
            AtomicFiles.write(report, json.toByteArray());
        }
        return 0;
    }

    private String extension() {
        return switch (format) {
            case "glb" -> ".glb";
            case "binary" -> ModelFiles.BINARY_EXTENSION;
            default -> "";
        };
    }

    private static String stem(Path p) {
        String s = p.getFileName() == null ? "model" : p.getFileName().toString();
        int dot = s.lastIndexOf('.');
        return dot > 0 ? s.substring(0, dot) : s;
    }
}
