package org.mobiface.export.gltf;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.format.ModelLimits;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.VertexNormals;

/**
 * A stage of {@link GltfReader}: the triangle primitives of the meshes the scene shows, put into
 * one vertex array in the world. Each distinct set of attribute accessors under one transform (and
 * one texture transform) becomes a {@link Block} of vertices, read once; primitives that share it
 * share its vertices, as {@link GltfWriter} writes them. Each primitive becomes a {@link MeshPart}.
 *
 * <p>Reads the instances ({@link GltfScene}), each mesh's primitives and {@code
 * extras.targetNames}, the attribute and index accessors, the material of each primitive and its
 * texture transform ({@link GltfReader.Materials}), and the joints of the head (for the bounds of
 * the vertices skinned to it). Produces the vertex arrays, the parts, the blocks (for the morph
 * targets and feature points) and the head bounds. The value is immutable once {@link #read}
 * returns it (its arrays are not copied: do not change them). Package-private.
 */
final class GltfGeometry {
    /** A run of vertices from one set of attribute accessors under one transform. */
    static final class Block {
        final int base; // the first vertex in the model
        final int count;
        final int mesh;
        final Transform transform;
        final JsonNode targets; // the primitive's morph targets, or null
        final String targetsPtr;
        final List<String> targetNames; // mesh.extras.targetNames, or null
        final String meshPtr;

        Block(
                int base,
                int count,
                int mesh,
                Transform transform,
                JsonNode targets,
                String targetsPtr,
                List<String> targetNames) {
            this.base = base;
            this.count = count;
            this.mesh = mesh;
            this.transform = transform;
            this.targets = targets;
            this.targetsPtr = targetsPtr;
            this.targetNames = targetNames;
            this.meshPtr = "/meshes/" + mesh;
        }
    }

    final float[] positions; // 3 per vertex, in the world
    final float[] normals; // 3 per vertex; zero where needsNormals
    final float[] uvs; // 2 per vertex, v = 0 at the bottom of the image
    final boolean[] needsNormals; // per vertex: its primitive had no NORMAL
    final int vertexCount;
    final List<MeshPart> parts;
    final List<Block> blocks; // in the order they were read
    final Map<Integer, Block> firstBlock; // per mesh index, its first primitive's block
    final float[] head; // bounds of the vertices skinned to the head: min xyz, max xyz
    final boolean usesDefaultMaterial; // a primitive without a material

    private GltfGeometry(
            Vertices v,
            List<MeshPart> parts,
            List<Block> blocks,
            Map<Integer, Block> firstBlock,
            float[] head,
            boolean usesDefaultMaterial) {
        this.positions = Arrays.copyOf(v.positions, 3 * v.count);
        this.normals = Arrays.copyOf(v.normals, 3 * v.count);
        this.uvs = Arrays.copyOf(v.uvs, 2 * v.count);
        this.needsNormals = Arrays.copyOf(v.needsNormals, v.count);
        this.vertexCount = v.count;
        this.parts = parts;
        this.blocks = blocks;
        this.firstBlock = firstBlock;
        this.head = head;
        this.usesDefaultMaterial = usesDefaultMaterial;
    }

    /** Whether some vertices are skinned to the head joints (then {@link #head} holds bounds). */
    boolean hasHead() {
        return head[0] <= head[3];
    }

    /**
     * Every triangle primitive of every instance, in order.
     *
     * @param headJoints the head joint and the joints under it; empty if there is none
     */
    static GltfGeometry read(
            GltfJson json,
            JsonNode root,
            GltfAccessors acc,
            List<GltfScene.Instance> instances,
            GltfReader.Materials materials,
            Set<Integer> headJoints,
            List<String> warnings)
            throws IOException {
        Vertices vertices = new Vertices();
        List<MeshPart> parts = new ArrayList<>();
        Map<String, Block> blockByKey = new LinkedHashMap<>();
        List<Block> blocks = new ArrayList<>();
        Map<Integer, Block> firstBlock = new LinkedHashMap<>();
        float[] head = {
            Float.MAX_VALUE, Float.MAX_VALUE, Float.MAX_VALUE,
            -Float.MAX_VALUE, -Float.MAX_VALUE, -Float.MAX_VALUE
        };
        boolean usesDefault = false;
        long triangleCount = 0;
        for (GltfScene.Instance inst : instances) {
            String mptr = "/meshes/" + inst.mesh;
            JsonNode mesh = json.element(root, "meshes", inst.mesh, mptr);
            JsonNode prims = json.array(mesh, "primitives", mptr);
            if (prims == null || prims.size() == 0) {
                throw json.error(mptr + "/primitives", "a mesh needs at least one primitive");
            }
            String meshName = json.string(mesh, "name", mptr);
            if (meshName == null) {
                meshName = "mesh" + inst.mesh;
            }
            List<String> names = targetNames(json, mesh, mptr);
            for (int p = 0; p < prims.size(); p++) {
                String pptr = mptr + "/primitives/" + p;
                JsonNode prim = prims.get(p);
                if (!prim.isObject()) {
                    throw json.error(pptr, "expected an object");
                }
                int mode = (int) json.integer(prim, "mode", pptr, 0, 6, 4);
                if (mode < 4) {
                    warnings.add(
                            json.source
                                    + ": "
                                    + pptr
                                    + ": points or lines skipped (only triangles are drawn)");
                    continue;
                }
                JsonNode attrs = json.object(prim, "attributes", pptr);
                if (attrs == null || attrs.get("POSITION") == null) {
                    throw json.error(pptr + "/attributes/POSITION", "required");
                }
                if (parts.size() >= ModelLimits.MAX_PARTS) {
                    throw json.error(pptr, "more than " + ModelLimits.MAX_PARTS + " primitives");
                }
                JsonNode targets = json.array(prim, "targets", pptr);
                String material = materials.material(prim, pptr);
                usesDefault |= material.equals("default");
                GltfTextureTransform uvt = materials.uvTransforms.get(material);
                String key =
                        inst.nodePtr
                                + "|"
                                + attrs.get("POSITION")
                                + "|"
                                + attrs.get("NORMAL")
                                + "|"
                                + attrs.get("TEXCOORD_0")
                                + "|"
                                + (targets == null ? "" : targets.toString())
                                + "|"
                                + (uvt == null ? "" : uvt.key());
                Block b = blockByKey.get(key);
                if (b == null) {
                    b = readBlock(json, acc, vertices, attrs, pptr, inst, targets, names, uvt);
                    checkTargets(json, b, warnings);
                    blocks.add(b);
                    if (inst.skin >= 0 && !headJoints.isEmpty()) {
                        boolean[] in =
                                GltfSkins.headVertices(
                                        json,
                                        root,
                                        acc,
                                        attrs,
                                        pptr + "/attributes",
                                        inst.skin,
                                        headJoints,
                                        b.count);
                        widen(head, vertices.positions, b, in);
                    }
                    blockByKey.put(key, b);
                }
                firstBlock.putIfAbsent(inst.mesh, b);
                int[] tri = triangles(json, indices(json, acc, prim, pptr, b.count), mode, pptr);
                inWorld(tri, b.base, inst.transform.determinant() < 0);
                triangleCount += tri.length / 3;
                if (triangleCount > ModelLimits.MAX_TRIANGLES) {
                    throw json.error(
                            pptr,
                            "more than " + ModelLimits.MAX_TRIANGLES + " triangles in the scene");
                }
                JsonNode extras = json.object(prim, "extras", pptr);
                String partName =
                        extras == null ? null : json.string(extras, "name", pptr + "/extras");
                if (partName == null) {
                    partName = prims.size() == 1 ? meshName : meshName + "_" + p;
                }
                parts.add(new MeshPart(partName, material, tri));
            }
        }
        if (parts.isEmpty()) {
            throw InvalidInputException.of(
                    json.source,
                    "no triangles to show (no mesh with a triangle primitive in the scene)");
        }
        return new GltfGeometry(vertices, parts, blocks, firstBlock, head, usesDefault);
    }

    /** {@code mesh.extras.targetNames}, or null. */
    private static List<String> targetNames(GltfJson json, JsonNode mesh, String mptr) {
        JsonNode extras = json.object(mesh, "extras", mptr);
        JsonNode names =
                extras == null ? null : json.array(extras, "targetNames", mptr + "/extras");
        if (names == null) {
            return null;
        }
        List<String> out = new ArrayList<>();
        for (int i = 0; i < names.size(); i++) {
            if (!names.get(i).isTextual() || names.get(i).textValue().isEmpty()) {
                throw json.error(mptr + "/extras/targetNames/" + i, "expected a non-empty string");
            }
            out.add(names.get(i).textValue());
        }
        return out;
    }

    /**
     * Reads a primitive's POSITION, NORMAL and TEXCOORD_0, puts them in the world (and the texture
     * transform on the UVs) and appends them to {@code vertices}.
     */
    private static Block readBlock(
            GltfJson json,
            GltfAccessors acc,
            Vertices vertices,
            JsonNode attrs,
            String pptr,
            GltfScene.Instance inst,
            JsonNode targets,
            List<String> names,
            GltfTextureTransform uvTransform)
            throws IOException {
        String aptr = pptr + "/attributes";
        long room = ModelLimits.MAX_VERTICES - (long) vertices.count;
        if (room < 1) {
            throw json.error(
                    aptr + "/POSITION",
                    "more than " + ModelLimits.MAX_VERTICES + " vertices in the scene");
        }
        Transform t = inst.transform;
        int pa = json.index(attrs, "POSITION", aptr);
        int n = acc.count(pa, aptr + "/POSITION", room);
        float[] p = acc.floats(pa, aptr + "/POSITION", 3, n);
        float[] nn = null;
        if (attrs.get("NORMAL") != null) {
            int na = json.index(attrs, "NORMAL", aptr);
            nn = sameCount(json, acc, na, aptr + "/NORMAL", n, 3);
        }
        float[] uv = null;
        if (attrs.get("TEXCOORD_0") != null) {
            int ta = json.index(attrs, "TEXCOORD_0", aptr);
            uv = sameCount(json, acc, ta, aptr + "/TEXCOORD_0", n, 2);
            if (uvTransform != null) {
                uvTransform.apply(uv);
            }
        }
        if (!t.isIdentity()) {
            t.points(p);
            if (nn != null) {
                t.normals(nn);
            }
            requireFinite(json, p, aptr + "/POSITION");
        }
        if (nn != null) {
            VertexNormals.normalise(nn);
        }
        int base = vertices.append(p, nn, uv, n);
        return new Block(base, n, inst.mesh, t, targets, pptr + "/targets", names);
    }

    /** The limits on a block's morph targets, and a warning when the names do not match them. */
    private static void checkTargets(GltfJson json, Block b, List<String> warnings) {
        if (b.targets == null) {
            return;
        }
        if (b.targets.size() > ModelLimits.MAX_TARGETS) {
            throw json.error(
                    b.targetsPtr, "more than " + ModelLimits.MAX_TARGETS + " morph targets");
        }
        if (b.targetNames != null && b.targetNames.size() != b.targets.size()) {
            warnings.add(
                    json.source
                            + ": "
                            + b.meshPtr
                            + "/extras/targetNames: "
                            + b.targetNames.size()
                            + " names for "
                            + b.targets.size()
                            + " targets; unnamed ones are called targetN");
        }
    }

    /** Widens {@code head} by the block's vertices that {@code in} marks (null: none). */
    private static void widen(float[] head, float[] positions, Block b, boolean[] in) {
        for (int i = 0; in != null && i < b.count; i++) {
            if (in[i]) {
                for (int c = 0; c < 3; c++) {
                    float v = positions[3 * (b.base + i) + c];
                    head[c] = Math.min(head[c], v);
                    head[c + 3] = Math.max(head[c + 3], v);
                }
            }
        }
    }

    /** The primitive's indices, or 0..count-1 when it has none. */
    private static int[] indices(
            GltfJson json, GltfAccessors acc, JsonNode prim, String pptr, int count)
            throws IOException {
        if (prim.get("indices") != null) {
            return acc.indices(json.index(prim, "indices", pptr), pptr + "/indices", count);
        }
        int[] idx = new int[count];
        for (int i = 0; i < idx.length; i++) {
            idx[i] = i;
        }
        return idx;
    }

    /** Triangles, strips (mode 5) and fans (6) as a triangle list. */
    private static int[] triangles(GltfJson json, int[] idx, int mode, String pptr) {
        if (mode == 4) {
            if (idx.length % 3 != 0) {
                throw json.error(pptr, idx.length + " indices is no whole number of triangles");
            }
            return idx;
        }
        if (idx.length < 3) {
            return new int[0];
        }
        int[] out = new int[3 * (idx.length - 2)];
        for (int i = 0; i + 2 < idx.length; i++) {
            int a, b, c;
            if (mode == 5) { // strip: every other triangle flips to keep the winding
                a = idx[i];
                b = (i & 1) == 0 ? idx[i + 1] : idx[i + 2];
                c = (i & 1) == 0 ? idx[i + 2] : idx[i + 1];
            } else { // fan
                a = idx[0];
                b = idx[i + 1];
                c = idx[i + 2];
            }
            out[3 * i] = a;
            out[3 * i + 1] = b;
            out[3 * i + 2] = c;
        }
        return out;
    }

    /**
     * Block indices to model indices, in place; a mirroring transform flips each triangle's winding
     * so that front faces stay front faces.
     */
    private static void inWorld(int[] tri, int base, boolean mirror) {
        for (int i = 0; i < tri.length; i += 3) {
            tri[i] += base;
            tri[i + 1] += base;
            tri[i + 2] += base;
            if (mirror) {
                int s = tri[i + 1];
                tri[i + 1] = tri[i + 2];
                tri[i + 2] = s;
            }
        }
    }

    /** A node transform can overflow floats that were fine in the file. */
    static void requireFinite(GltfJson json, float[] v, String ptr) {
        for (float f : v) {
            if (Float.isNaN(f) || Float.isInfinite(f)) {
                throw json.error(ptr, "values are not finite after the node transform");
            }
        }
    }

    /** Accessor {@code a}'s floats, which must be {@code n}, as many as the block's POSITION. */
    static float[] sameCount(GltfJson json, GltfAccessors acc, int a, String ptr, int n, int comps)
            throws IOException {
        int c = acc.count(a, ptr, ModelLimits.MAX_VERTICES);
        if (c != n) {
            throw json.error(
                    "/accessors/" + a + "/count", c + " but POSITION has " + n + " (" + ptr + ")");
        }
        return acc.floats(a, ptr, comps, n);
    }

    /** The growing vertex arrays of one read: append only. */
    private static final class Vertices {
        float[] positions = new float[3 * 256];
        float[] normals = new float[3 * 256];
        float[] uvs = new float[2 * 256];
        boolean[] needsNormals = new boolean[256];
        int count;

        /**
         * Appends {@code n} vertices; a null {@code nn} marks them as needing computed normals, a
         * null {@code uv} leaves their UVs zero. glTF puts v = 0 at the top of the image, OBJ and
         * OpenGL at the bottom: v is flipped here.
         *
         * @return the index of the first
         */
        int append(float[] p, float[] nn, float[] uv, int n) {
            int need = count + n;
            if (need > needsNormals.length) {
                int cap = Math.max(need, needsNormals.length * 2);
                positions = Arrays.copyOf(positions, 3 * cap);
                normals = Arrays.copyOf(normals, 3 * cap);
                uvs = Arrays.copyOf(uvs, 2 * cap);
                needsNormals = Arrays.copyOf(needsNormals, cap);
            }
            int base = count;
            System.arraycopy(p, 0, positions, 3 * base, 3 * n);
            if (nn != null) {
                System.arraycopy(nn, 0, normals, 3 * base, 3 * n);
            } else {
                Arrays.fill(needsNormals, base, base + n, true);
            }
            if (uv != null) {
                for (int i = 0; i < n; i++) {
                    uvs[2 * (base + i)] = uv[2 * i];
                    uvs[2 * (base + i) + 1] = 1f - uv[2 * i + 1];
                }
            }
            count += n;
            return base;
        }
    }
}
