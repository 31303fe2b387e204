package org.mobiface.cli;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.rig.RoleMapping;
import org.mobiface.core.rig.TargetRoles;
import picocli.CommandLine.Option;

/**
 * The options of every command that speaks with or looks at a face model: which model, and the
 * user's role mapping file that says which of its targets play which role (docs/model-formats.md,
 * "Target roles"). Shared as a mixin (render, say, timeline; the model commands take the model as
 * an argument and {@code --roles} from here).
 */
final class ModelOptions {
    @Option(
            names = "--model",
            paramLabel = "MODEL",
            description =
                    "Face model: an OBJ set folder, .gltf, .glb or .mfm file (default: the"
                            + " default head).")
    String model;

    @Option(
            names = "--roles",
            paramLabel = "FILE",
            description =
                    "Role mapping file (role = target * weight + ...; docs/model-formats.md), tried"
                            + " before the built-in tables.")
    Path roles;

    /** The user's mapping, or null without {@code --roles}. */
    RoleMapping mapping() throws IOException {
        return read(roles);
    }

    static RoleMapping read(Path roles) throws IOException {
        if (roles == null) {
            return null;
        }
        try (InputStream in = Files.newInputStream(roles)) {
            return RoleMapping.read(roles.toString(), in);
        } catch (NoSuchFileException e) {
            throw InvalidInputException.inField("command line", "--roles", "no such file " + roles);
        }
    }

    /** The roles of a model's targets under a mapping (null: the built-in tables only). */
    static TargetRoles roles(MorphMesh m, RoleMapping mapping) {
        List<String> names = new ArrayList<>();
        for (MorphTarget t : m.targets()) {
            names.add(t.name());
        }
        return TargetRoles.resolve(names, mapping);
    }
}
