package org.mobiface.core.render;

import java.nio.Buffer;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.ShortBuffer;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.TextureImage;

/**
 * What both renderers draw, worked out once per model: all parts' triangle indices in one unsigned
 * short index buffer (OpenGL ES 1.1 and 2.0 core have no 32-bit indices), each part's range,
 * material and texture slot, and whether back faces of the part may be culled.
 *
 * <p>Back faces of a part are culled, and it is lit one-sided, when its material is single-sided
 * ({@link Material#doubleSided()} false: the model says the surface is seen only from its front, as
 * glTF's {@code doubleSided} does) or when the part is a closed surface, whose back faces are
 * hidden anyway: every edge, with vertices welded by position (UV seams duplicate vertices), shared
 * by exactly two of its triangles. Only an open part of a double-sided material (a mouth interior,
 * eyelashes, a face mask without a back, in a format that cannot say otherwise) is drawn two-faced
 * with two-sided lighting. A culled part with inconsistent winding would lose faces; the model
 * loaders are expected to orient triangles counter-clockwise seen from outside, as {@code MeshPart}
 * documents.
 *
 * <p>In the core because every host draws from it: the desktop's JOGL renderers and the Android
 * app's GLSurfaceView renderers issue their draw calls over the same ranges, in the same order.
 *
 * <p>Immutable after construction; the index buffer is read-only to callers by convention.
 * Thread-safe to read.
 */
public final class DrawList {
    /** One part to draw: indices [first, first + count) of {@link #indices()}. Immutable. */
    public static final class Range {
        private final String part;
        private final Material material;
        private final int textureSlot;
        private final int first;
        private final int count;
        private final boolean cull;

        Range(String part, Material material, int textureSlot, int first, int count, boolean cull) {
            this.part = part;
            this.material = material;
            this.textureSlot = textureSlot;
            this.first = first;
            this.count = count;
            this.cull = cull;
        }

        /** The part's name in the mesh. */
        public String part() {
            return part;
        }

        public Material material() {
            return material;
        }

        /** Index into {@link #textureNames()}, or -1 for an untextured part (drawn on white). */
        public int textureSlot() {
            return textureSlot;
        }

        /** First index of the part in {@link #indices()}. */
        public int first() {
            return first;
        }

        /** Number of indices (three per triangle). */
        public int count() {
            return count;
        }

        /**
         * Whether back faces are culled and the part lit one-sided: its material is single-sided or
         * the part is closed. False: both faces drawn, two-sided lighting.
         */
        public boolean cull() {
            return cull;
        }
    }

    private final ShortBuffer indices;
    private final Range[] ranges;
    private final String[] textureNames;

    public DrawList(Mesh mesh) {
        if (mesh.vertexCount() > 65536) {
            throw InvalidInputException.inField(
                    "model",
                    "vertices",
                    mesh.vertexCount()
                            + " vertices; OpenGL ES draws at most 65536 per mesh (16-bit indices)");
        }
        int total = 0;
        for (MeshPart p : mesh.parts()) {
            total += p.indexCount();
        }
        indices =
                ByteBuffer.allocateDirect(Math.max(2, total * 2))
                        .order(ByteOrder.nativeOrder())
                        .asShortBuffer();
        List<MeshPart> parts = mesh.parts();
        ranges = new Range[parts.size()];
        Map<String, Integer> slots = new HashMap<>();
        java.util.ArrayList<String> names = new java.util.ArrayList<>();
        int[] weld = weldByPosition(mesh);
        int first = 0;
        for (int i = 0; i < parts.size(); i++) {
            MeshPart p = parts.get(i);
            Material m = mesh.materials().get(p.material());
            int slot = -1;
            String tex = m.texture();
            if (tex != null && mesh.textures().containsKey(tex)) {
                Integer s = slots.get(tex);
                if (s == null) {
                    s = names.size();
                    slots.put(tex, s);
                    names.add(tex);
                }
                slot = s;
            }
            for (int k = 0; k < p.indexCount(); k++) {
                indices.put((short) p.index(k));
            }
            ranges[i] =
                    new Range(
                            p.name(),
                            m,
                            slot,
                            first,
                            p.indexCount(),
                            !m.doubleSided() || isClosed(p, weld));
            first += p.indexCount();
        }
        ((Buffer) indices).flip(); // Buffer.flip(): ShortBuffer.flip() is newer than Android 26
        textureNames = names.toArray(new String[0]);
    }

    /** All parts' indices, unsigned shorts, direct and in native order. */
    public ShortBuffer indices() {
        return indices;
    }

    /** The parts in drawing order. The array is shared: do not change it. */
    public Range[] ranges() {
        return ranges;
    }

    /** The distinct textures the parts use, by slot. */
    public String[] textureNames() {
        return textureNames.clone();
    }

    /**
     * The textures of {@link #textureNames()}, by slot, taken from the mesh the list was made of.
     */
    public TextureImage[] textureImages(Mesh mesh) {
        TextureImage[] images = new TextureImage[textureNames.length];
        for (int i = 0; i < images.length; i++) {
            images[i] = mesh.textures().get(textureNames[i]);
        }
        return images;
    }

    /** Maps each vertex to the first vertex at the same position (bit-exact). */
    private static int[] weldByPosition(Mesh mesh) {
        float[] p = mesh.positionsView();
        int n = mesh.vertexCount();
        int[] weld = new int[n];
        Map<String, Integer> seen = new HashMap<>();
        for (int v = 0; v < n; v++) {
            String key =
                    Float.floatToIntBits(p[3 * v] + 0f)
                            + ","
                            + Float.floatToIntBits(p[3 * v + 1] + 0f)
                            + ","
                            + Float.floatToIntBits(p[3 * v + 2] + 0f);
            Integer first = seen.putIfAbsent(key, v);
            weld[v] = first == null ? v : first;
        }
        return weld;
    }

    private static boolean isClosed(MeshPart part, int[] weld) {
        if (part.triangleCount() == 0) {
            return false;
        }
        Map<Long, Integer> edgeUses = new HashMap<>();
        for (int t = 0; t < part.indexCount(); t += 3) {
            int a = weld[part.index(t)];
            int b = weld[part.index(t + 1)];
            int c = weld[part.index(t + 2)];
            if (a == b || b == c || c == a) {
                continue; // degenerate after welding (a pole, a seam): says nothing about closure
            }
            countEdge(edgeUses, a, b);
            countEdge(edgeUses, b, c);
            countEdge(edgeUses, c, a);
        }
        for (int uses : edgeUses.values()) {
            if (uses != 2) {
                return false;
            }
        }
        return true;
    }

    /**
     * Every distinct triangle edge of the mesh once, as pairs of vertex indices for {@code
     * GL_LINES} (the wireframe view). Edges are distinct by vertex index, not welded by position,
     * so a UV seam is drawn twice over itself; harmless. Built on each call: callers keep it.
     */
    public ShortBuffer lineIndices() {
        java.util.LinkedHashSet<Long> edges = new java.util.LinkedHashSet<>();
        for (int t = 0; t + 2 < indices.limit(); t += 3) {
            int a = indices.get(t) & 0xFFFF;
            int b = indices.get(t + 1) & 0xFFFF;
            int c = indices.get(t + 2) & 0xFFFF;
            edges.add(edgeKey(a, b));
            edges.add(edgeKey(b, c));
            edges.add(edgeKey(c, a));
        }
        ShortBuffer lines =
                ByteBuffer.allocateDirect(Math.max(2, edges.size() * 4))
                        .order(ByteOrder.nativeOrder())
                        .asShortBuffer();
        for (long e : edges) {
            lines.put((short) (e >>> 32)).put((short) e);
        }
        ((Buffer) lines).flip();
        return lines;
    }

    private static long edgeKey(int a, int b) {
        return (long) Math.min(a, b) << 32 | Math.max(a, b);
    }

    private static void countEdge(Map<Long, Integer> edgeUses, int a, int b) {
        long key = (long) Math.min(a, b) << 32 | Math.max(a, b);
        edgeUses.merge(key, 1, Integer::sum);
    }
}
