package org.mobiface.core.meshopt;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.FloatBuffer;
import java.nio.IntBuffer;
import org.lwjgl.system.MemoryUtil;
import org.lwjgl.util.meshoptimizer.MeshOptimizer;

/**
 * meshoptimizer's own encoder and native decoder through LWJGL (test scope only), set to the stream
 * versions {@code EXT_meshopt_compression} specifies (vertex codec 0, index codec 1).
 */
final class NativeMeshopt {
    static {
        MeshOptimizer.meshopt_encodeVertexVersion(0);
        MeshOptimizer.meshopt_encodeIndexVersion(1);
    }

    private NativeMeshopt() {}

    static byte[] encodeVertices(byte[] data, int count, int stride) {
        ByteBuffer in = direct(data);
        ByteBuffer out =
                MemoryUtil.memAlloc(
                        (int) MeshOptimizer.meshopt_encodeVertexBufferBound(count, stride));
        try {
            long n = MeshOptimizer.meshopt_encodeVertexBuffer(out, in, count, stride);
            if (n == 0) {
                throw new IllegalStateException("encoder failed");
            }
            return bytes(out, (int) n);
        } finally {
            MemoryUtil.memFree(out);
            MemoryUtil.memFree(in);
        }
    }

    static byte[] encodeTriangles(int[] indices, int vertexCount) {
        IntBuffer in = MemoryUtil.memAllocInt(indices.length).put(indices).flip();
        ByteBuffer out =
                MemoryUtil.memAlloc(
                        (int)
                                MeshOptimizer.meshopt_encodeIndexBufferBound(
                                        indices.length, vertexCount));
        try {
            long n = MeshOptimizer.meshopt_encodeIndexBuffer(out, in);
            return bytes(out, (int) n);
        } finally {
            MemoryUtil.memFree(out);
            MemoryUtil.memFree(in);
        }
    }

    static byte[] encodeSequence(int[] indices, int vertexCount) {
        IntBuffer in = MemoryUtil.memAllocInt(indices.length).put(indices).flip();
        ByteBuffer out =
                MemoryUtil.memAlloc(
                        (int)
                                MeshOptimizer.meshopt_encodeIndexSequenceBound(
                                        indices.length, vertexCount));
        try {
            long n = MeshOptimizer.meshopt_encodeIndexSequence(out, in);
            return bytes(out, (int) n);
        } finally {
            MemoryUtil.memFree(out);
            MemoryUtil.memFree(in);
        }
    }

    /** Native decode of an attribute stream; null if meshoptimizer rejects it. */
    static byte[] decodeVertices(byte[] stream, int count, int stride) {
        ByteBuffer in = direct(stream);
        ByteBuffer out = MemoryUtil.memAlloc(count * stride);
        try {
            int rc = MeshOptimizer.meshopt_decodeVertexBuffer(out, count, stride, in);
            return rc == 0 ? bytes(out, count * stride) : null;
        } finally {
            MemoryUtil.memFree(out);
            MemoryUtil.memFree(in);
        }
    }

    /** Octahedral-encoded vectors (stride 4 or 8) of unit vectors {@code xyz0...}. */
    static byte[] encodeOct(float[] xyzw, int count, int stride, int bits) {
        return encodeFilter(xyzw, count, stride, bits, 'o');
    }

    static byte[] encodeQuat(float[] xyzw, int count, int bits) {
        return encodeFilter(xyzw, count, 8, bits, 'q');
    }

    static byte[] encodeExp(float[] v, int count, int stride, int bits) {
        return encodeFilter(v, count, stride, bits, 'e');
    }

    private static byte[] encodeFilter(float[] v, int count, int stride, int bits, char kind) {
        FloatBuffer in = MemoryUtil.memAllocFloat(v.length).put(v).flip();
        ByteBuffer out = MemoryUtil.memAlloc(count * stride);
        try {
            switch (kind) {
                case 'o' -> MeshOptimizer.meshopt_encodeFilterOct(out, count, stride, bits, in);
                case 'q' -> MeshOptimizer.meshopt_encodeFilterQuat(out, count, stride, bits, in);
                default ->
                        MeshOptimizer.meshopt_encodeFilterExp(
                                out,
                                count,
                                stride,
                                bits,
                                in,
                                MeshOptimizer.meshopt_EncodeExpSeparate);
            }
            return bytes(out, count * stride);
        } finally {
            MemoryUtil.memFree(out);
            MemoryUtil.memFree(in);
        }
    }

    /** Native filter decode in place of a copy. */
    static byte[] decodeFilter(byte[] data, int count, int stride, char kind) {
        ByteBuffer b = direct(data);
        try {
            switch (kind) {
                case 'o' -> MeshOptimizer.meshopt_decodeFilterOct(b, count, stride);
                case 'q' -> MeshOptimizer.meshopt_decodeFilterQuat(b, count, stride);
                default -> MeshOptimizer.meshopt_decodeFilterExp(b, count, stride);
            }
            return bytes(b, data.length);
        } finally {
            MemoryUtil.memFree(b);
        }
    }

    static ByteBuffer direct(byte[] data) {
        ByteBuffer b = MemoryUtil.memAlloc(Math.max(1, data.length)).order(ByteOrder.LITTLE_ENDIAN);
        b.put(data).flip();
        return b;
    }

    private static byte[] bytes(ByteBuffer b, int n) {
        byte[] out = new byte[n];
        b.position(0);
        b.get(out, 0, n);
        return out;
    }
}
