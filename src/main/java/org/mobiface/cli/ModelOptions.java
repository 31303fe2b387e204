package org.mobiface.cli;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.rig.RoleMapping;
import org.mobiface.core.rig.TargetRoles;
import picocli.CommandLine.Mixin;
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

    @Mixin RolesOption roles;

    /** The user's mapping, or null without {@code --roles}. */
    RoleMapping mapping() throws IOException {
        return roles.mapping();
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
