package org.mobiface.bench;

import java.nio.ByteBuffer;
import java.nio.FloatBuffer;
import java.nio.IntBuffer;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.lwjgl.system.MemoryUtil;
import org.lwjgl.util.meshoptimizer.MeshOptimizer;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.PoseDistances;

/**
 * meshoptimizer's simplifier (LWJGL 3.4.3, meshoptimizer 1.0, test scope) on a {@link MorphMesh}:
 * every part's triangles in one index buffer, the neutral positions, no error limit, so that it
 * goes as far toward the triangle count as it can. Its result indexes the input's own vertices (the
 * vertex remap is the identity), so each pose of the result is the input's pose on the kept
 * vertices: {@link #level} wraps it as a one-part model with the input's vertices and targets,
 * which {@link PoseDistances#measure} then measures exactly as {@code mobiface simplify --report}
 * does.
 *
 * <p>Not thread-safe (one instance per benchmark thread); {@link #close} frees the native buffers.
 */
final class OffTheShelfSimplifiers implements AutoCloseable {
    /** The tools, as the benchmark's {@code tool} parameter names them. */
    static final String MESHOPT = "meshopt";

    /**
     * meshopt_simplifyWithAttributes, the attributes being how far each target moves the vertex
     * (one float per target, at most 32, meshoptimizer's limit), weighted by the inverse of the
     * bounding diagonal so that a target's motion costs what the same distance of surface does: the
     * closest meshoptimizer gets to a morph-aware error.
     */
    static final String MESHOPT_MORPH = "meshopt-attributes";

    /**
     * meshopt_simplify with {@code meshopt_SimplifyPermissive}: collapses across attribute seams
     * too (the UV seams and the parts' shared borders), so it reaches the low levels the plain call
     * stops above.
     */
    static final String MESHOPT_PERMISSIVE = "meshopt-permissive";

    private static final int MAX_ATTRIBUTES = 32;

    private final MorphMesh input;
    private final IntBuffer indices;
    private final IntBuffer destination;
    private final FloatBuffer positions;
    private final FloatBuffer attributes;
    private final FloatBuffer weights;
    private final int vertexCount;
    private final int attributeCount;

    OffTheShelfSimplifiers(MorphMesh input) {
        this.input = input;
        Mesh b = input.base();
        vertexCount = b.vertexCount();
        int[] tris = PoseDistances.triangles(b);
        indices = MemoryUtil.memAllocInt(tris.length).put(tris).flip();
        destination = MemoryUtil.memAllocInt(tris.length);
        positions = MemoryUtil.memAllocFloat(vertexCount * 3).put(b.positionsView()).flip();
        attributeCount = Math.min(MAX_ATTRIBUTES, input.targets().size());
        attributes = MemoryUtil.memAllocFloat(Math.max(1, vertexCount * attributeCount));
        for (int t = 0; t < attributeCount; t++) {
            MorphTarget target = input.targets().get(t);
            int[] v = target.verticesView();
            float[] d = target.positionDeltasView();
            for (int i = 0; i < v.length; i++) {
                double len =
                        Math.sqrt(
                                d[3 * i] * d[3 * i]
                                        + d[3 * i + 1] * d[3 * i + 1]
                                        + d[3 * i + 2] * d[3 * i + 2]);
                attributes.put(v[i] * attributeCount + t, (float) len);
            }
        }
        weights = MemoryUtil.memAllocFloat(Math.max(1, attributeCount));
        float w = (float) (1 / Math.max(b.boundsDiagonal(), 1e-30));
        for (int t = 0; t < attributeCount; t++) {
            weights.put(t, w);
        }
        weights.limit(attributeCount);
    }

    /** Runs the tool toward {@code triangles}; the result's index count. */
    int simplify(String tool, int triangles) {
        destination.clear();
        long n;
        switch (tool) {
            case MESHOPT:
            case MESHOPT_PERMISSIVE:
                n =
                        MeshOptimizer.meshopt_simplify(
                                destination,
                                indices,
                                positions,
                                vertexCount,
                                12,
                                3L * triangles,
                                Float.MAX_VALUE,
                                tool.equals(MESHOPT) ? 0 : MeshOptimizer.meshopt_SimplifyPermissive,
                                null);
                break;
            case MESHOPT_MORPH:
                n =
                        MeshOptimizer.meshopt_simplifyWithAttributes(
                                destination,
                                indices,
                                positions,
                                vertexCount,
                                12,
                                attributes,
                                4L * attributeCount,
                                weights,
                                (ByteBuffer) null,
                                3L * triangles,
                                Float.MAX_VALUE,
                                0,
                                null);
                break;
            default:
                throw new IllegalArgumentException("unknown tool " + tool);
        }
        return (int) n;
    }

    /** The last result as a model: one part, the input's vertices, targets and feature points. */
    MorphMesh level(int indexCount) {
        int[] out = new int[indexCount];
        destination.get(0, out);
        Mesh b = input.base();
        MeshPart first = b.parts().get(0);
        Mesh base =
                new Mesh(
                        b.positionsView(),
                        b.normalsView(),
                        b.texCoordsView(),
                        Collections.singletonList(new MeshPart("all", first.material(), out)),
                        new ArrayList<>(b.materials().values()),
                        new ArrayList<>(b.textures().values()));
        List<MorphTarget> targets = input.targets();
        return new MorphMesh(base, targets, new ArrayList<>(input.featurePoints().values()));
    }

    @Override
    public void close() {
        MemoryUtil.memFree(indices);
        MemoryUtil.memFree(destination);
        MemoryUtil.memFree(positions);
        MemoryUtil.memFree(attributes);
        MemoryUtil.memFree(weights);
    }
}
