package org.mobiface.cli;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.rig.RoleMapping;
import picocli.CommandLine.Option;

/**
 * {@code --roles FILE}: the user's role mapping (docs/model-formats.md, "Target roles"), tried
 * before the built-in tables. A mixin of {@link ModelOptions} and {@link ModelArgument}, so every
 * command that takes a model takes it.
 */
final class RolesOption {
    @Option(
            names = "--roles",
            paramLabel = "FILE",
            description =
                    "Role mapping file (role = target * weight + ...; docs/model-formats.md), tried"
                            + " before the built-in tables.")
    Path roles;

    /** The user's mapping, or null without {@code --roles}. */
    RoleMapping mapping() throws IOException {
        if (roles == null) {
            return null;
        }
        try (InputStream in = Files.newInputStream(roles)) {
            return RoleMapping.read(roles.toString(), in);
        } catch (NoSuchFileException e) {
            throw InvalidInputException.inField("command line", "--roles", "no such file " + roles);
        }
    }
}
