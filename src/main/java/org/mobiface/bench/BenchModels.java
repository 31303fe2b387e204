package org.mobiface.bench;

import java.io.IOException;
import java.nio.file.Paths;
import java.util.ArrayList;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.mesh.MorphAwareSimplifier;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.export.ModelFiles;

/**
 * Where the benchmarks get their model: the benchmarks' {@code model} parameter names one. Built
 * in: {@code default-head} (the default head's master, about 18,600 triangles) and {@code
 * default-head-922} (the same head reduced by the morph-aware simplifier to 922 triangles, the
 * paper's largest handset model). Anything else is a path to a model file ({@code .mfm}, glTF, OBJ
 * set).
 *
 * <p>Thread-safe; the default head is built once per process.
 */
public final class BenchModels {
    private static MorphMesh master;

    private BenchModels() {}

    public static synchronized MorphMesh load(String spec) throws IOException {
        switch (spec) {
            case "default-head":
                return master();
            case "default-head-922":
                return MorphAwareSimplifier.simplify(
                                master(),
                                MorphAwareSimplifier.Options.builder().targetTriangles(922).build())
                        .mesh();
            default:
                return ModelFiles.read(Paths.get(spec), new ArrayList<>());
        }
    }

    private static MorphMesh master() {
        if (master == null) {
            master = DefaultHead.generate();
        }
        return master;
    }
}
