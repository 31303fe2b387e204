package org.mobiface.bench;

import java.util.concurrent.TimeUnit;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.head.HeadLevels;
import org.mobiface.core.mesh.MorphMesh;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;

/**
 * Our simplifier against meshoptimizer's on the default head's master, to each of the paper's
 * levels, in one run: {@code ours} is {@link HeadLevels#simplify} morph-aware (part retries
 * included, eye tucking not), {@code ours-blind} the same target-blind, {@code meshopt} and {@code
 * meshopt-attributes} the native simplifier (see {@link OffTheShelfSimplifiers}). The errors of the
 * same results are measured by {@link SimplifierComparison}, which runs this benchmark first.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class SimplifierComparisonBenchmark {
    /** Target triangle count. */
    @Param({"922", "552", "304", "193", "137"})
    public int level;

    /** Which simplifier. */
    @Param({
        "ours",
        "ours-blind",
        OffTheShelfSimplifiers.MESHOPT,
        OffTheShelfSimplifiers.MESHOPT_MORPH,
        OffTheShelfSimplifiers.MESHOPT_PERMISSIVE
    })
    public String tool;

    private MorphMesh master;
    private OffTheShelfSimplifiers tools;

    @Setup(Level.Trial)
    public void generate() {
        master = DefaultHead.generate();
        tools = new OffTheShelfSimplifiers(master);
    }

    @TearDown(Level.Trial)
    public void free() {
        tools.close();
    }

    @Benchmark
    public Object simplify() {
        switch (tool) {
            case "ours":
                return HeadLevels.simplify(master, level, true);
            case "ours-blind":
                return HeadLevels.simplify(master, level, false);
            default:
                return tools.simplify(tool, level);
        }
    }
}
