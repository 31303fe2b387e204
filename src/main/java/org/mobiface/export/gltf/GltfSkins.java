package org.mobiface.export.gltf;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.util.HashSet;
import java.util.Locale;
import java.util.Set;

/**
 * Skins, as far as showing an avatar in its bind pose and finding its head needs them.
 *
 * <p><b>Bind transform.</b> glTF ignores a skinned mesh node's own transform: a vertex lands at
 * {@code sum_j w_j * world(joint_j) * inverseBind_j * v}. In the bind pose every {@code world *
 * inverseBind} is the same matrix, usually the identity; gltfpack folds its dequantisation (scale
 * and offset of quantised positions) into the inverse bind matrices, so there it is that scale and
 * offset. When all joints agree this matrix is the mesh's transform; when they do not (a file saved
 * out of its bind pose) the mesh is drawn as stored, with a warning.
 *
 * <p><b>Head.</b> The head joint is the VRM humanoid {@code head} bone when the file names one,
 * else the first joint named {@code Head}, {@code head}, {@code J_Bip_C_Head} or {@code *:Head}
 * (Mixamo). Vertices weighted mostly to it or the joints under it (jaw, eyes) are the head.
 * Package-private; stateless.
 */
final class GltfSkins {
    private GltfSkins() {}

    /** Whether a joint name is one of the head conventions. */
    static boolean isHeadName(String name) {
        if (name == null) {
            return false;
        }
        return name.equals("Head")
                || name.equals("head")
                || name.equals("J_Bip_C_Head")
                || name.toLowerCase(Locale.ROOT).endsWith(":head");
    }

    /**
     * The transform that puts skin {@code s}'s vertices in the bind pose, or null if its joints
     * disagree (then the caller draws the mesh as stored).
     *
     * @param world the world transform of each node the scene reached (null for the others)
     */
    static Transform bindTransform(
            GltfJson json, JsonNode root, GltfAccessors acc, int s, Transform[] world)
            throws IOException {
        String ptr = "/skins/" + s;
        JsonNode skin = json.element(root, "skins", s, ptr);
        JsonNode joints = json.array(skin, "joints", ptr);
        if (joints == null || joints.size() == 0) {
            throw json.error(ptr + "/joints", "a skin needs at least one joint");
        }
        int n = joints.size();
        float[] ibm = null;
        if (skin.get("inverseBindMatrices") != null) {
            int a = json.index(skin, "inverseBindMatrices", ptr);
            int c = acc.count(a, ptr + "/inverseBindMatrices", n);
            if (c != n) {
                throw json.error(
                        "/accessors/" + a + "/count",
                        c + " inverse bind matrices for " + n + " joints (" + ptr + ")");
            }
            ibm = acc.floats(a, ptr + "/inverseBindMatrices", 16, n);
        }
        Transform first = null;
        for (int j = 0; j < n; j++) {
            int node =
                    (int)
                            json.integerValue(
                                    joints.get(j), ptr + "/joints/" + j, 0, world.length - 1L);
            Transform w = world[node];
            if (w == null) {
                return null; // a joint outside the scene: no pose to evaluate
            }
            Transform m = w;
            if (ibm != null) {
                double[] b = new double[16];
                for (int k = 0; k < 16; k++) {
                    b[k] = ibm[16 * j + k];
                }
                m = w.times(new Transform(b));
            }
            if (first == null) {
                first = m;
            } else if (!close(first, m)) {
                return null;
            }
        }
        return first;
    }

    private static boolean close(Transform a, Transform b) {
        double scale = 0;
        for (int k = 0; k < 16; k++) {
            scale = Math.max(scale, Math.abs(a.m[k]));
        }
        for (int k = 0; k < 16; k++) {
            if (Math.abs(a.m[k] - b.m[k]) > 1e-4 * Math.max(1, scale)) {
                return false;
            }
        }
        return true;
    }

    /** The node and every node under it. */
    static Set<Integer> subtree(GltfJson json, JsonNode root, int node) {
        Set<Integer> out = new HashSet<>();
        JsonNode nodes = root.get("nodes");
        java.util.ArrayDeque<Integer> todo = new java.util.ArrayDeque<>();
        todo.add(node);
        while (!todo.isEmpty() && out.size() <= nodes.size()) {
            int n = todo.poll();
            if (!out.add(n)) {
                continue;
            }
            JsonNode c = nodes.get(n).get("children");
            for (int i = 0; c != null && c.isArray() && i < c.size(); i++) {
                int k = c.get(i).asInt(-1);
                if (k >= 0 && k < nodes.size()) {
                    todo.add(k);
                }
            }
        }
        return out;
    }

    /** The first node with a head name among the skins' joints, or -1. */
    static int headByName(JsonNode root) {
        JsonNode skins = root.get("skins");
        JsonNode nodes = root.get("nodes");
        if (skins == null || !skins.isArray() || nodes == null) {
            return -1;
        }
        for (JsonNode skin : skins) {
            JsonNode joints = skin.get("joints");
            for (int i = 0; joints != null && joints.isArray() && i < joints.size(); i++) {
                int n = joints.get(i).asInt(-1);
                if (n >= 0 && n < nodes.size()) {
                    JsonNode name = nodes.get(n).get("name");
                    if (name != null && isHeadName(name.asText())) {
                        return n;
                    }
                }
            }
        }
        return -1;
    }

    /**
     * Which of {@code count} vertices are the head: JOINTS_0/WEIGHTS_0 give more than half their
     * weight to joints of {@code head} (node indices), through skin {@code s}'s joint list.
     */
    static boolean[] headVertices(
            GltfJson json,
            JsonNode root,
            GltfAccessors acc,
            JsonNode attrs,
            String aptr,
            int s,
            Set<Integer> head,
            int count)
            throws IOException {
        if (attrs.get("JOINTS_0") == null || attrs.get("WEIGHTS_0") == null) {
            return null;
        }
        JsonNode joints = root.get("skins").get(s).get("joints");
        boolean[] jointIsHead = new boolean[joints.size()];
        boolean any = false;
        for (int j = 0; j < joints.size(); j++) {
            jointIsHead[j] = head.contains(joints.get(j).asInt(-1));
            any |= jointIsHead[j];
        }
        if (!any) {
            return null;
        }
        int ja = json.index(attrs, "JOINTS_0", aptr);
        int wa = json.index(attrs, "WEIGHTS_0", aptr);
        if (acc.count(ja, aptr + "/JOINTS_0", count) != count
                || acc.count(wa, aptr + "/WEIGHTS_0", count) != count) {
            throw json.error(aptr + "/JOINTS_0", "JOINTS_0 and WEIGHTS_0 need POSITION's count");
        }
        float[] jv = acc.floats(ja, aptr + "/JOINTS_0", 4, count);
        float[] wv = acc.floats(wa, aptr + "/WEIGHTS_0", 4, count);
        boolean[] out = new boolean[count];
        for (int i = 0; i < count; i++) {
            float inHead = 0, total = 0;
            for (int k = 0; k < 4; k++) {
                float w = wv[4 * i + k];
                int j = (int) jv[4 * i + k];
                total += w;
                if (w > 0 && j >= 0 && j < jointIsHead.length && jointIsHead[j]) {
                    inHead += w;
                }
            }
            out[i] = total > 0 && inHead > 0.5f * total;
        }
        return out;
    }
}
