package org.mobiface.bench;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.IntBuffer;
import java.util.concurrent.TimeUnit;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.head.HeadLevels;
import org.mobiface.core.mesh.FixedPointBlender;
import org.mobiface.core.mesh.FloatBlender;
import org.mobiface.core.mesh.MorphAwareSimplifier;
import org.mobiface.core.mesh.MorphMesh;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;

/**
 * The levels of detail of the default head: what making them costs and what they save.
 *
 * <ul>
 *   <li>{@code simplify}: the master (18,612 triangles, 26 targets) to 922 triangles, morph-aware
 *       against target-blind ({@code mode}); their difference divided by the 26 target poses is the
 *       time each pose adds (the per-pose quadrics and their evaluation; the fold checks run in
 *       every pose in both modes).
 *   <li>{@code floatBlend}, {@code fixedBlend}: one frame's blend per level ({@code level}: master,
 *       922 ... 137) with three targets active as in speech (a viseme, joy, blink); {@code
 *       fixedFrame}: the ES 1.1 path's CPU side of a frame, the 16.16 blend written into direct
 *       buffers as the renderer uploads them. Report each as a ratio to the master's.
 * </ul>
 *
 * Run: {@code java -cp target/mobiface.jar org.mobiface.bench.Benchmarks SimplifyBenchmark}.
 */
@BenchmarkMode(Mode.AverageTime)
public class SimplifyBenchmark {
    /** The master, generated once per trial. */
    @State(Scope.Benchmark)
    public static class Master {
        @Param({"morph-aware", "target-blind"})
        public String mode;

        MorphMesh master;

        @Setup
        public void generate() {
            master = DefaultHead.generate();
        }
    }

    /** One level and its blenders. */
    @State(Scope.Thread)
    public static class Level {
        @Param({"master", "922", "552", "304", "193", "137"})
        public String level;

        FloatBlender floatBlender;
        FixedPointBlender fixedBlender;
        float[] weights;
        float[] positions;
        float[] normals;
        int[] fixedPositions;
        int[] fixedNormals;
        IntBuffer bufferPositions;
        IntBuffer bufferNormals;

        @Setup
        public void build() {
            MorphMesh master = DefaultHead.generate();
            MorphMesh m =
                    level.equals("master")
                            ? master
                            : HeadLevels.level(master, Integer.parseInt(level));
            floatBlender = new FloatBlender(m);
            fixedBlender = new FixedPointBlender(m);
            weights = new float[m.targets().size()];
            weights[m.targetIndex("viseme2")] = 0.6f;
            weights[m.targetIndex("joy")] = 0.3f;
            weights[m.targetIndex("blink")] = 1f;
            int n = m.base().vertexCount() * 3;
            positions = new float[n];
            normals = new float[n];
            fixedPositions = new int[n];
            fixedNormals = new int[n];
            bufferPositions = direct(n);
            bufferNormals = direct(n);
        }

        private static IntBuffer direct(int ints) {
            return ByteBuffer.allocateDirect(ints * 4).order(ByteOrder.nativeOrder()).asIntBuffer();
        }
    }

    @Benchmark
    @OutputTimeUnit(TimeUnit.MILLISECONDS)
    public MorphAwareSimplifier.Result simplify(Master s) {
        return HeadLevels.simplify(s.master, 922, s.mode.equals("morph-aware"));
    }

    @Benchmark
    @OutputTimeUnit(TimeUnit.MICROSECONDS)
    public void floatBlend(Level l) {
        l.floatBlender.blend(l.weights, l.positions, l.normals);
    }

    @Benchmark
    @OutputTimeUnit(TimeUnit.MICROSECONDS)
    public void fixedBlend(Level l) {
        l.fixedBlender.blend(l.weights, l.fixedPositions, l.fixedNormals);
    }

    @Benchmark
    @OutputTimeUnit(TimeUnit.MICROSECONDS)
    public void fixedFrame(Level l) {
        l.fixedBlender.blend(l.weights, l.bufferPositions, l.bufferNormals);
    }
}
