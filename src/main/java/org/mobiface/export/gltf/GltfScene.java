package org.mobiface.export.gltf;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * A stage of {@link GltfReader}: the node graph of the default scene, walked from its roots, gives
 * the meshes the scene shows, each with the transform that puts its vertices in the world. A
 * skinned mesh gets its skin's bind pose instead of its node's transform (glTF 2.0, "Skins"), once
 * every joint's world transform is known. Without scenes every node that is nobody's child is a
 * root; without nodes every mesh is shown as stored.
 *
 * <p>Reads the JSON's {@code scene}, {@code scenes}, {@code nodes} and {@code skins} (through
 * {@link GltfSkins}, which reads the inverse bind matrices' accessors); writes only the warnings.
 * Package-private; stateless.
 */
final class GltfScene {
    private GltfScene() {}

    /** One mesh the scene shows. */
    static final class Instance {
        final int mesh;
        final Transform transform; // to the world: the node's, or the skin's bind pose
        final String nodePtr; // the JSON pointer of the node, or of the mesh when there are none
        final int skin; // -1 if not skinned

        Instance(int mesh, Transform transform, String nodePtr, int skin) {
            this.mesh = mesh;
            this.transform = transform;
            this.nodePtr = nodePtr;
            this.skin = skin;
        }
    }

    /** The meshes the scene shows, in the order a depth-first walk from the roots meets them. */
    static List<Instance> instances(
            GltfJson json, JsonNode root, GltfAccessors acc, List<String> warnings)
            throws IOException {
        JsonNode nodes = json.array(root, "nodes", "");
        JsonNode scenes = json.array(root, "scenes", "");
        int nodeCount = nodes == null ? 0 : nodes.size();
        if (nodeCount > 1_000_000) {
            throw json.error("/nodes", "more than 1000000 nodes");
        }
        List<Integer> roots;
        if (scenes != null && scenes.size() > 0) {
            roots = sceneRoots(json, root, nodeCount);
        } else if (nodeCount > 0) {
            roots = parentless(json, nodes);
        } else {
            List<Instance> out = new ArrayList<>();
            JsonNode meshes = json.array(root, "meshes", "");
            for (int m = 0; meshes != null && m < meshes.size(); m++) {
                out.add(new Instance(m, Transform.IDENTITY, "/meshes/" + m, -1));
            }
            return out;
        }
        boolean[] seen = new boolean[nodeCount];
        Transform[] world = new Transform[nodeCount]; // per node the walk reached
        List<Instance> out = new ArrayList<>();
        for (int r : roots) {
            visit(json, root, r, Transform.IDENTITY, 0, seen, world, out, warnings);
        }
        return bindPoses(json, root, acc, out, world, warnings);
    }

    /** The root nodes of scene {@code root.scene} (default 0). */
    private static List<Integer> sceneRoots(GltfJson json, JsonNode root, int nodeCount) {
        List<Integer> roots = new ArrayList<>();
        int s = json.index(root, "scene", "", 0);
        JsonNode scene = json.element(root, "scenes", s, "/scene");
        JsonNode list = json.array(scene, "nodes", "/scenes/" + s);
        if (list != null) {
            for (int i = 0; i < list.size(); i++) {
                roots.add(
                        (int)
                                json.integerValue(
                                        list.get(i),
                                        "/scenes/" + s + "/nodes/" + i,
                                        0,
                                        nodeCount - 1L));
            }
        }
        return roots;
    }

    /** Without scenes: every node that no node lists as a child, in file order. */
    private static List<Integer> parentless(GltfJson json, JsonNode nodes) {
        int nodeCount = nodes.size();
        boolean[] child = new boolean[nodeCount];
        for (int n = 0; n < nodeCount; n++) {
            JsonNode c = json.array(nodes.get(n), "children", "/nodes/" + n);
            for (int i = 0; c != null && i < c.size(); i++) {
                child[
                                (int)
                                        json.integerValue(
                                                c.get(i),
                                                "/nodes/" + n + "/children/" + i,
                                                0,
                                                nodeCount - 1L)] =
                        true;
            }
        }
        List<Integer> roots = new ArrayList<>();
        for (int n = 0; n < nodeCount; n++) {
            if (!child[n]) {
                roots.add(n);
            }
        }
        return roots;
    }

    /**
     * Node {@code n} and its subtree: sets {@code seen[n]} and {@code world[n]}, adds the meshes to
     * {@code out} (a skinned one with a null transform, filled in by {@link #bindPoses}).
     */
    private static void visit(
            GltfJson json,
            JsonNode root,
            int n,
            Transform parent,
            int depth,
            boolean[] seen,
            Transform[] world,
            List<Instance> out,
            List<String> warnings)
            throws IOException {
        String ptr = "/nodes/" + n;
        if (seen[n]) {
            throw json.error(
                    ptr, "reached twice: the node graph has a cycle or a node with two parents");
        }
        if (depth > 256) {
            throw json.error(ptr, "nodes nested more than 256 deep");
        }
        seen[n] = true;
        JsonNode node = json.element(root, "nodes", n, ptr);
        Transform local = local(json, node, ptr);
        Transform w =
                local.isIdentity() ? parent : parent.isIdentity() ? local : parent.times(local);
        world[n] = w;
        if (node.get("mesh") != null) {
            int mesh = json.index(node, "mesh", ptr);
            // A skinned mesh: the node's transform does not apply to it (glTF 2.0, "Skins");
            // its bind pose comes from the joints once all are known (GltfSkins).
            int skin = node.get("skin") != null ? json.index(node, "skin", ptr) : -1;
            if (skin >= 0) {
                json.element(root, "skins", skin, ptr + "/skin");
                out.add(new Instance(mesh, null, ptr, skin));
            } else if (!w.isFinite() || Math.abs(w.determinant()) < 1e-30) {
                warnings.add(
                        json.source
                                + ": "
                                + ptr
                                + ": degenerate transform (zero scale); mesh skipped");
            } else {
                out.add(new Instance(mesh, w, ptr, -1));
            }
        }
        JsonNode children = json.array(node, "children", ptr);
        for (int i = 0; children != null && i < children.size(); i++) {
            int c =
                    (int)
                            json.integerValue(
                                    children.get(i), ptr + "/children/" + i, 0, seen.length - 1L);
            visit(json, root, c, w, depth + 1, seen, world, out, warnings);
        }
    }

    /** The node's own transform: its matrix, or its translation, rotation and scale. */
    private static Transform local(GltfJson json, JsonNode node, String ptr) {
        double[] matrix = json.numbers(node, "matrix", ptr, 16);
        if (matrix != null) {
            return new Transform(matrix);
        }
        double[] t = json.numbers(node, "translation", ptr, 3);
        double[] q = json.numbers(node, "rotation", ptr, 4);
        double[] s = json.numbers(node, "scale", ptr, 3);
        if (q != null) {
            double len = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            if (len < 1e-12) {
                throw json.error(ptr + "/rotation", "a zero quaternion is no rotation");
            }
            for (int i = 0; i < 4; i++) {
                q[i] /= len;
            }
        }
        return t == null && q == null && s == null
                ? Transform.IDENTITY
                : Transform.trs(
                        t == null ? new double[3] : t,
                        q == null ? new double[] {0, 0, 0, 1} : q,
                        s == null ? new double[] {1, 1, 1} : s);
    }

    /**
     * The instances with each skinned mesh's transform set to its skin's bind pose (computed once
     * per skin from {@code world}); a mesh whose bind pose is degenerate is dropped with a warning.
     */
    private static List<Instance> bindPoses(
            GltfJson json,
            JsonNode root,
            GltfAccessors acc,
            List<Instance> found,
            Transform[] world,
            List<String> warnings)
            throws IOException {
        Map<Integer, Transform> bind = new LinkedHashMap<>();
        List<Instance> kept = new ArrayList<>();
        for (Instance inst : found) {
            if (inst.skin < 0) {
                kept.add(inst);
                continue;
            }
            if (!bind.containsKey(inst.skin)) {
                Transform b = GltfSkins.bindTransform(json, root, acc, inst.skin, world);
                if (b == null) {
                    warnings.add(
                            json.source
                                    + ": /skins/"
                                    + inst.skin
                                    + ": the joints are not in one bind pose; the mesh is"
                                    + " drawn as stored");
                    b = Transform.IDENTITY;
                }
                bind.put(inst.skin, b);
            }
            Transform use = bind.get(inst.skin);
            if (!use.isFinite() || Math.abs(use.determinant()) < 1e-30) {
                warnings.add(
                        json.source
                                + ": "
                                + inst.nodePtr
                                + ": degenerate skin transform (zero scale); mesh skipped");
                continue;
            }
            kept.add(new Instance(inst.mesh, use, inst.nodePtr, inst.skin));
        }
        return kept;
    }
}
