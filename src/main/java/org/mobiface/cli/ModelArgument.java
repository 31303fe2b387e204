package org.mobiface.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.rig.RoleMapping;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** The optional MODEL argument of the model commands, read with its warnings printed. */
final class ModelArgument {
    @Parameters(
            arity = "0..1",
            paramLabel = "MODEL",
            description = "OBJ set folder, .gltf, .glb or .mfm file (default: the default head).")
    String model;

    @Option(
            names = "--roles",
            paramLabel = "FILE",
            description =
                    "Role mapping file (role = target * weight + ...; docs/model-formats.md), tried"
                            + " before the built-in tables.")
    Path roles;

    RoleMapping mapping() throws IOException {
        return ModelOptions.read(roles);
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
