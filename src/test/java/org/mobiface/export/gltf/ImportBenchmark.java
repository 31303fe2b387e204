package org.mobiface.export.gltf;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.concurrent.TimeUnit;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.export.ModelFiles;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.State;

/**
 * Importing an avatar: {@link ModelFiles#read} of the avatar fixtures ({@link AvatarFixtures}, made
 * first by the tests into target/avatar-fixtures), against reading the same file's bytes ({@code
 * streamBaseline}) in the same run. Warm: JMH's average time after warm-up. Cold: run with {@code
 * -bm ss -wi 0 -i 1 -f 5} (single shot in five fresh JVMs: class loading, JIT and the ImageIO
 * readers' start-up included).
 *
 * <p>Files: {@code ours.glb} (2.5 MB, the default head as GltfWriter writes it), {@code oculus.glb}
 * (5.1 MB: three meshes, dense float targets, skins), {@code oculus-c.glb} (0.57 MB: the same
 * through gltfpack -c, quantised and meshopt-compressed), {@code vrm1-webp-c.glb} (0.2 MB, WebP
 * textures).
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class ImportBenchmark {
    @Param({"ours.glb", "oculus.glb", "oculus-c.glb", "vrm1-webp-c.glb"})
    public String file;

    private Path path() {
        return Paths.get(System.getProperty("mobiface.fixtures", "target/avatar-fixtures"), file);
    }

    @Benchmark
    public byte[] streamBaseline() throws Exception {
        return Files.readAllBytes(path());
    }

    @Benchmark
    public MorphMesh importModel() throws Exception {
        return ModelFiles.read(path(), new ArrayList<>());
    }
}
