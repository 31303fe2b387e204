package org.mobiface.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.PrintStream;
import java.math.BigDecimal;
import java.math.RoundingMode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.format.BinaryModelFormat;
import org.mobiface.core.mesh.HeadBounds;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mpeg4.MouthMetrics;
import org.mobiface.core.render.Framing;
import org.mobiface.core.rig.TargetRoles;
import org.mobiface.emulator.gl.GlApi;
import org.mobiface.emulator.gl.OffscreenRenderer;
import org.mobiface.export.ContactSheet;
import org.mobiface.export.ModelFiles;
import org.mobiface.export.OutputPaths;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code mobiface model}: look at, measure, convert and picture face models. */
@Command(
        name = "model",
        mixinStandardHelpOptions = true,
        description =
                "Looks at, measures, converts and pictures face models (info, mouth, convert,"
                        + " sheet, assets).",
        subcommands = {
            ModelCommand.Info.class,
            ModelCommand.Mouth.class,
            ModelCommand.Convert.class,
            ModelCommand.Sheet.class,
            AssetsCommand.class
        })
final class ModelCommand implements Runnable {
    @picocli.CommandLine.Spec picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getErr());
    }

    private static final ObjectMapper JSON = new ObjectMapper();

    /** A JSON document to stdout, pretty-printed, with a final newline. */
    static void print(ObjectNode document) throws IOException {
        System.out.println(JSON.writerWithDefaultPrettyPrinter().writeValueAsString(document));
    }

    static BigDecimal round(double v, int decimals) {
        BigDecimal d = new BigDecimal(v).setScale(decimals, RoundingMode.HALF_EVEN);
        return d.signum() == 0 ? BigDecimal.ZERO : d.stripTrailingZeros();
    }

    static List<String> warnAll(List<String> warnings) {
        for (String w : warnings) {
            System.err.println("mobiface: warning: " + w);
        }
        return warnings;
    }

    /** {@code model info}. */
    @Command(
            name = "info",
            mixinStandardHelpOptions = true,
            description = {
                "Describes a model: vertices, triangles, parts, targets, roles and feature points.",
                "Also the bytes it takes in the compact binary format against a naive set of"
                        + " dense float meshes (one per target)."
            })
    static final class Info implements Callable<Integer> {
        @Mixin ModelArgument model;

        @Option(names = "--json", description = "Machine-readable output.")
        boolean json;

        @Override
        public Integer call() throws IOException {
            MorphMesh m = model.read();
            List<String> names = new ArrayList<>();
            for (MorphTarget t : m.targets()) {
                names.add(t.name());
            }
            TargetRoles roles = ModelOptions.roles(m, model.mapping());
            String visemes = roles.autoVisemes();
            String framing =
                    switch (HeadBounds.source(m)) {
                        case HEAD_JOINT -> "on the head (the vertices skinned to its head joint)";
                        case FACE_TARGETS -> "on the face (the region its morph targets move)";
                        default -> "on the whole model";
                    };
            long compact = BinaryModelFormat.memoryBytes(m);
            long dense = BinaryModelFormat.denseFloatBytes(m);
            PrintStream out = System.out;
            if (json) {
                ObjectNode o = JSON.createObjectNode();
                o.put("model", model.name());
                o.put("vertices", m.base().vertexCount());
                o.put("triangles", m.base().triangleCount());
                ArrayNode parts = o.putArray("parts");
                for (MeshPart p : m.base().parts()) {
                    parts.addObject()
                            .put("name", p.name())
                            .put("material", p.material())
                            .put("triangles", p.triangleCount());
                }
                ArrayNode targets = o.putArray("targets");
                for (MorphTarget t : m.targets()) {
                    targets.addObject().put("name", t.name()).put("vertices", t.size());
                }
                ArrayNode roleNames = o.putArray("roles");
                roles.roles().keySet().forEach(roleNames::add);
                o.put("visemeSet", visemes);
                o.put("visemeSetReason", roles.autoVisemesReason());
                o.put("framing", HeadBounds.source(m).name().toLowerCase(Locale.ROOT));
                ArrayNode missing = o.putArray("missingRoles");
                roles.missingRoles().forEach(missing::add);
                ArrayNode points = o.putArray("featurePoints");
                m.featurePoints().keySet().forEach(points::add);
                o.putObject("memory")
                        .put("compactBytes", compact)
                        .put("denseFloatBytes", dense)
                        .put("ratio", round(dense / (double) compact, 2));
                print(o);
            } else {
                out.printf(Locale.ROOT, "model         %s%n", model.name());
                out.printf(
                        Locale.ROOT,
                        "vertices      %d%ntriangles     %d%n",
                        m.base().vertexCount(),
                        m.base().triangleCount());
                StringBuilder parts = new StringBuilder();
                for (MeshPart p : m.base().parts()) {
                    parts.append(parts.length() == 0 ? "" : ", ")
                            .append(p.name())
                            .append(" (")
                            .append(p.triangleCount())
                            .append(')');
                }
                out.printf(Locale.ROOT, "parts         %s%n", parts);
                out.printf(
                        Locale.ROOT,
                        "targets       %d: %s%n",
                        names.size(),
                        String.join(" ", names));
                out.printf(
                        Locale.ROOT,
                        "roles         %d: %s%n",
                        roles.roles().size(),
                        String.join(" ", roles.roles().keySet()));
                if (!roles.missingRoles().isEmpty()) {
                    out.printf(Locale.ROOT, "missing roles %s%n", roles.message());
                }
                out.printf(
                        Locale.ROOT,
                        "visemes       %s (--visemes auto: %s)%n",
                        visemes,
                        roles.autoVisemesReason());
                if (!model.isDefault()) {
                    out.printf(Locale.ROOT, "framing       %s%n", framing);
                }
                out.printf(
                        Locale.ROOT,
                        "landmarks     %d MPEG-4 feature points: %s%n",
                        m.featurePoints().size(),
                        String.join(" ", m.featurePoints().keySet()));
                out.printf(
                        Locale.ROOT,
                        "memory        %,d bytes in the compact binary format; %,d as dense float"
                                + " meshes (%.1fx)%n",
                        compact,
                        dense,
                        dense / (double) compact);
            }
            return 0;
        }
    }

    /** {@code model mouth}. */
    @Command(
            name = "mouth",
            mixinStandardHelpOptions = true,
            description = {
                "Measures the mouth of every target at weight 1: how open and how wide.",
                "Open is the inner-lip distance / MNS0, width the lip-corner distance / MW0,"
                        + " measured at the MPEG-4 feature points 2.2/2.3 and 8.3/8.4."
            })
    static final class Mouth implements Callable<Integer> {
        @Mixin ModelArgument model;

        @Option(
                names = "--json",
                description = "Print {\"targets\": {name: {\"open\": x, \"width\": y}}}.")
        boolean json;

        @Override
        public Integer call() throws IOException {
            MorphMesh m = model.read();
            for (String id : new String[] {"2.2", "2.3", "8.3", "8.4", "9.15"}) {
                if (!m.featurePoints().containsKey(id)) {
                    throw InvalidInputException.of(
                            model.name(),
                            "has no MPEG-4 feature point " + id + "; the mouth cannot be measured");
                }
            }
            Map<String, MouthMetrics.Shape> shapes = new java.util.LinkedHashMap<>();
            shapes.put(
                    "neutral",
                    new MouthMetrics.Shape(
                            MouthMetrics.open(m, m.base().positionsView()),
                            MouthMetrics.width(m, m.base().positionsView())));
            shapes.putAll(MouthMetrics.measureAll(m));
            PrintStream out = System.out;
            if (json) {
                ObjectNode o = JSON.createObjectNode();
                ObjectNode targets = o.putObject("targets");
                for (Map.Entry<String, MouthMetrics.Shape> e : shapes.entrySet()) {
                    targets.putObject(e.getKey())
                            .put("open", round(e.getValue().open(), 4))
                            .put("width", round(e.getValue().width(), 4));
                }
                print(o);
            } else {
                out.println("target        open   width");
                for (Map.Entry<String, MouthMetrics.Shape> e : shapes.entrySet()) {
                    out.printf(
                            Locale.ROOT,
                            "%-12s %6.3f %7.3f%n",
                            e.getKey(),
                            e.getValue().open(),
                            e.getValue().width());
                }
            }
            return 0;
        }
    }

    /** {@code model convert}. */
    @Command(
            name = "convert",
            mixinStandardHelpOptions = true,
            description =
                    "Converts a model between OBJ set, glTF, GLB and the compact binary format.")
    static final class Convert implements Callable<Integer> {
        @Parameters(
                index = "0",
                paramLabel = "IN",
                description = "Model, or 'default' for the default head.")
        String in;

        @Parameters(
                index = "1",
                paramLabel = "OUT",
                description = "Where to write (a folder for objset).")
        Path out;

        @Option(
                names = "--format",
                paramLabel = "FORMAT",
                description = "objset, gltf, glb or binary (default: from OUT's extension).")
        String format;

        @Override
        public Integer call() throws IOException {
            List<String> warnings = new ArrayList<>();
            String f = format != null ? format : ModelFiles.formatOf(out);
            if (f.equals("objset")) {
                OutputPaths.checkFolder(out);
            } else {
                OutputPaths.checkFile(out);
            }
            MorphMesh m = FaceModels.read(in, warnings);
            warnAll(warnings);
            ModelFiles.write(m, out, f);
            System.err.printf(
                    Locale.ROOT,
                    "mobiface: wrote %s (%s): %d triangles, %d targets%n",
                    out,
                    f,
                    m.base().triangleCount(),
                    m.targets().size());
            return 0;
        }
    }

    /** {@code model sheet}. */
    @Command(
            name = "sheet",
            mixinStandardHelpOptions = true,
            description =
                    "A labelled contact sheet of every target (like the paper's figures 7 and 8), as PNG.")
    static final class Sheet implements Callable<Integer> {
        @Mixin ModelArgument model;

        @Option(
                names = {"-o", "--output"},
                required = true,
                paramLabel = "FILE.png",
                description = "The PNG to write.")
        Path output;

        @Option(
                names = "--gl",
                paramLabel = "PATH",
                defaultValue = "es2",
                description = "es1, es2 or es1-emulated (default ${DEFAULT-VALUE}).")
        String gl;

        @Option(
                names = "--cell",
                paramLabel = "WxH",
                defaultValue = "200x240",
                description = "Size of each cell (default ${DEFAULT-VALUE}).")
        String cell;

        @Option(
                names = "--framing",
                paramLabel = "WHAT",
                defaultValue = "face",
                description =
                        "What each cell's camera fits: face (default), head or full, as in"
                                + " render and say.")
        String framing;

        @Override
        public Integer call() throws IOException {
            GlApi api = GlApi.parse(gl);
            int[] wh = parseSize(cell, "--cell");
            OutputPaths.checkFile(output);
            Framing f = Framing.fromName(framing);
            OffscreenRenderer.prepare(); // JOGL's probe, while the model is read
            MorphMesh m = model.read();
            ContactSheet.write(m, output, api, wh[0], wh[1], 0.0, f);
            System.err.printf(
                    Locale.ROOT, "mobiface: wrote %s: %d cells%n", output, m.targets().size() + 1);
            return 0;
        }
    }

    static int[] parseSize(String s, String option) {
        String[] p = s.split("x");
        try {
            int w = Integer.parseInt(p[0]);
            int h = Integer.parseInt(p[1]);
            if (p.length == 2 && w >= 16 && h >= 16 && w <= 4096 && h <= 4096) {
                return new int[] {w, h};
            }
        } catch (NumberFormatException | ArrayIndexOutOfBoundsException e) {
            // fall through to the message
        }
        throw InvalidInputException.inField(
                "command line", option, "expected WxH from 16x16 to 4096x4096, got " + s);
    }
}
