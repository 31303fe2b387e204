package org.mobiface.android;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import org.mobiface.core.format.BinaryModelFormat;
import org.mobiface.core.mesh.MorphMesh;

/** The repository's files the tests read (the build passes its root as mobiface.home). */
final class Models {
    private Models() {}

    static Path home() {
        return Paths.get(System.getProperty("mobiface.home", ".."));
    }

    static MorphMesh level(int triangles) throws IOException {
        Path p = home().resolve("assets").resolve(HandsetHead.asset(triangles));
        try (InputStream in = Files.newInputStream(p)) {
            return BinaryModelFormat.read(p.getFileName().toString(), in);
        }
    }

    /** The pose of the desktop's Es1CallSequenceTest: viseme2 at 1, joy at 0.5. */
    static float[] pose(MorphMesh m) {
        float[] w = new float[m.targets().size()];
        w[m.targetIndex("viseme2")] = 1f;
        w[m.targetIndex("joy")] = 0.5f;
        return w;
    }
}
