package org.mobiface.cli;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.rig.RoleMapping;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Parameters;

/** The optional MODEL argument of the model commands, read with its warnings printed. */
final class ModelArgument {
    @Parameters(
            arity = "0..1",
            paramLabel = "MODEL",
            description = "OBJ set folder, .gltf, .glb or .mfm file (default: the default head).")
    String model;

    @Mixin RolesOption roles;

    RoleMapping mapping() throws IOException {
        return roles.mapping();
    }

    boolean isDefault() {
        return FaceModels.isDefault(model);
    }

    MorphMesh read() throws IOException {
        List<String> warnings = new ArrayList<>();
        MorphMesh m = FaceModels.read(model, warnings);
        ModelCommand.warnAll(warnings);
        return m;
    }

    String name() {
        return FaceModels.isDefault(model) ? "default head" : model;
    }
}
