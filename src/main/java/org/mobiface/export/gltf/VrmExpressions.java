package org.mobiface.export.gltf;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Map;

/**
 * What a VRM avatar says about itself beyond glTF: its expressions (VRM 0.x {@code
 * extensions.VRM.blendShapeMaster.blendShapeGroups}, VRM 1.0 {@code
 * extensions.VRMC_vrm.expressions}) and its humanoid head bone. An expression is a weighted sum of
 * morph targets of one or more meshes; the reader turns each into a target of the model named after
 * it (VRM 1.0 preset names {@code aa ih ou ee oh blink happy ...}, VRM 0.x preset names {@code a i
 * u e o blink joy ...}, custom ones by name), so the role tables and timelines speak VRM's own
 * vocabulary. Material-colour and texture-offset binds are not morphs and are ignored.
 *
 * <p>Immutable once read; package-private.
 */
final class VrmExpressions {
    /** One morph target an expression moves: mesh, target index in it, weight 0..1. */
    static final class Bind {
        final int mesh;
        final int target;
        final float weight;

        Bind(int mesh, int target, float weight) {
            this.mesh = mesh;
            this.target = target;
            this.weight = weight;
        }
    }

    /** One expression: its name and binds. */
    static final class Expression {
        final String name;
        final String ptr;
        final List<Bind> binds = new ArrayList<>();

        Expression(String name, String ptr) {
            this.name = name;
            this.ptr = ptr;
        }
    }

    final String version; // "0.x", "1.0", or null when the file is no VRM
    final List<Expression> expressions = new ArrayList<>();
    final int headNode; // -1 when not named

    private VrmExpressions(String version, int headNode) {
        this.version = version;
        this.headNode = headNode;
    }

    static VrmExpressions read(GltfJson json, JsonNode root) {
        JsonNode ext = json.object(root, "extensions", "");
        JsonNode v1 = ext == null ? null : json.object(ext, "VRMC_vrm", "/extensions");
        JsonNode v0 = ext == null ? null : json.object(ext, "VRM", "/extensions");
        int nodes = root.has("nodes") && root.get("nodes").isArray() ? root.get("nodes").size() : 0;
        int meshes =
                root.has("meshes") && root.get("meshes").isArray() ? root.get("meshes").size() : 0;
        if (v1 != null) {
            String ptr = "/extensions/VRMC_vrm";
            int head = -1;
            JsonNode hum = json.object(v1, "humanoid", ptr);
            JsonNode bones = hum == null ? null : json.object(hum, "humanBones", ptr + "/humanoid");
            JsonNode h =
                    bones == null ? null : json.object(bones, "head", ptr + "/humanoid/humanBones");
            if (h != null) {
                head =
                        (int)
                                json.integer(
                                        h,
                                        "node",
                                        ptr + "/humanoid/humanBones/head",
                                        0,
                                        nodes - 1L);
            }
            VrmExpressions out = new VrmExpressions("1.0", head);
            JsonNode ex = json.object(v1, "expressions", ptr);
            for (String group : new String[] {"preset", "custom"}) {
                JsonNode g = ex == null ? null : json.object(ex, group, ptr + "/expressions");
                if (g == null) {
                    continue;
                }
                Iterator<Map.Entry<String, JsonNode>> it = g.fields();
                while (it.hasNext()) {
                    Map.Entry<String, JsonNode> e = it.next();
                    String eptr = ptr + "/expressions/" + group + "/" + e.getKey();
                    if (!e.getValue().isObject()) {
                        throw json.error(eptr, "expected an object");
                    }
                    Expression x = new Expression(e.getKey(), eptr);
                    JsonNode binds = json.array(e.getValue(), "morphTargetBinds", eptr);
                    for (int i = 0; binds != null && i < binds.size(); i++) {
                        String bptr = eptr + "/morphTargetBinds/" + i;
                        JsonNode b = binds.get(i);
                        int node = (int) json.integer(b, "node", bptr, 0, nodes - 1L);
                        JsonNode n = root.get("nodes").get(node);
                        if (n.get("mesh") == null) {
                            throw json.error(bptr + "/node", "node " + node + " has no mesh");
                        }
                        int mesh = json.index(n, "mesh", "/nodes/" + node);
                        int t = (int) json.integer(b, "index", bptr, 0, 100_000);
                        float w =
                                (float) Math.max(0, Math.min(1, json.number(b, "weight", bptr, 1)));
                        x.binds.add(new Bind(mesh, t, w));
                    }
                    out.expressions.add(x);
                }
            }
            return out;
        }
        if (v0 != null) {
            String ptr = "/extensions/VRM";
            int head = -1;
            JsonNode hum = json.object(v0, "humanoid", ptr);
            JsonNode bones = hum == null ? null : json.array(hum, "humanBones", ptr + "/humanoid");
            for (int i = 0; bones != null && i < bones.size(); i++) {
                JsonNode b = bones.get(i);
                if (b.isObject() && "head".equals(b.path("bone").asText(null))) {
                    head =
                            (int)
                                    json.integer(
                                            b,
                                            "node",
                                            ptr + "/humanoid/humanBones/" + i,
                                            0,
                                            nodes - 1L);
                }
            }
            VrmExpressions out = new VrmExpressions("0.x", head);
            JsonNode master = json.object(v0, "blendShapeMaster", ptr);
            JsonNode groups =
                    master == null
                            ? null
                            : json.array(master, "blendShapeGroups", ptr + "/blendShapeMaster");
            for (int i = 0; groups != null && i < groups.size(); i++) {
                String gptr = ptr + "/blendShapeMaster/blendShapeGroups/" + i;
                JsonNode g = groups.get(i);
                if (!g.isObject()) {
                    throw json.error(gptr, "expected an object");
                }
                String preset = json.string(g, "presetName", gptr);
                String name =
                        preset != null && !preset.isEmpty() && !preset.equals("unknown")
                                ? preset
                                : json.string(g, "name", gptr);
                if (name == null || name.isEmpty()) {
                    continue;
                }
                Expression x = new Expression(name, gptr);
                JsonNode binds = json.array(g, "binds", gptr);
                for (int k = 0; binds != null && k < binds.size(); k++) {
                    String bptr = gptr + "/binds/" + k;
                    JsonNode b = binds.get(k);
                    int mesh = (int) json.integer(b, "mesh", bptr, 0, meshes - 1L);
                    int t = (int) json.integer(b, "index", bptr, 0, 100_000);
                    // VRM 0.x weights run 0..100.
                    float w =
                            (float)
                                    Math.max(
                                            0,
                                            Math.min(1, json.number(b, "weight", bptr, 100) / 100));
                    x.binds.add(new Bind(mesh, t, w));
                }
                out.expressions.add(x);
            }
            return out;
        }
        return new VrmExpressions(null, -1);
    }
}
