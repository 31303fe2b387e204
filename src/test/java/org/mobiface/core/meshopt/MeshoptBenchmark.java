package org.mobiface.core.meshopt;

import java.nio.ByteBuffer;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import org.lwjgl.system.MemoryUtil;
import org.lwjgl.util.meshoptimizer.MeshOptimizer;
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
 * The pure-Java {@code EXT_meshopt_compression} decoder against meshoptimizer's native decoder
 * (LWJGL, C with SIMD), on the same streams in one run: the {@code streamBaseline} method is
 * native, so {@link org.mobiface.bench.Benchmarks#ratioTable} shows Java's time as a multiple of
 * it.
 *
 * <p>Streams, as a gltfpack'd avatar has them: {@code vertex} = 100 000 quantised vertices of 8
 * bytes (position as 4 shorts on a smooth surface), {@code triangles} = the 200 000 triangles of a
 * grid, in scan order. Run (test scope, after {@code mvn test-compile}): {@code java -cp
 * target/test-classes:target/classes:$(deps) org.mobiface.bench.Benchmarks MeshoptBenchmark}.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class MeshoptBenchmark {
    @Param({"vertex", "triangles"})
    public String codec;

    private byte[] stream;
    private int count;
    private int stride;
    private ByteBuffer nativeIn;
    private ByteBuffer nativeOut;

    @Setup(Level.Trial)
    public void setUp() {
        Random r = new Random(42);
        if (codec.equals("vertex")) {
            count = 100_000;
            stride = 8;
            byte[] data = new byte[count * stride];
            int side = 316;
            for (int i = 0; i < count; i++) {
                int x = i % side, y = i / side;
                short[] v = {
                    (short) (x * 100 + r.nextInt(8)),
                    (short) (y * 100 + r.nextInt(8)),
                    (short) (3000 * Math.sin(x * 0.05) * Math.cos(y * 0.05)),
                    0
                };
                for (int c = 0; c < 4; c++) {
                    data[i * 8 + 2 * c] = (byte) v[c];
                    data[i * 8 + 2 * c + 1] = (byte) (v[c] >> 8);
                }
            }
            stream = NativeMeshopt.encodeVertices(data, count, stride);
        } else {
            int w = 317, h = 317;
            int[] t = MeshoptDecoderTest.grid(w, h);
            count = t.length;
            stride = 4;
            stream = NativeMeshopt.encodeTriangles(t, w * h);
        }
        nativeIn = NativeMeshopt.direct(stream);
        nativeOut = MemoryUtil.memAlloc(count * stride);
    }

    @TearDown(Level.Trial)
    public void tearDown() {
        MemoryUtil.memFree(nativeIn);
        MemoryUtil.memFree(nativeOut);
    }

    /** meshoptimizer's native decoder (C, SIMD for attributes) into a preallocated buffer. */
    @Benchmark
    public int streamBaseline() {
        return codec.equals("vertex")
                ? MeshOptimizer.meshopt_decodeVertexBuffer(nativeOut, count, stride, nativeIn)
                : MeshOptimizer.meshopt_decodeIndexBuffer(nativeOut, count, stride, nativeIn);
    }

    /** Ours, as the glTF reader calls it (a new output array per call). */
    @Benchmark
    public byte[] pureJava() {
        return MeshoptDecoder.decode(
                codec.equals("vertex") ? "ATTRIBUTES" : "TRIANGLES",
                null,
                count,
                stride,
                new MeshoptStream(stream, 0, stream.length, "bench", "stream"));
    }
}
