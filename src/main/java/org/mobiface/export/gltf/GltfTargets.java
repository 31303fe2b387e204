package org.mobiface.export.gltf;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.format.ModelLimits;
import org.mobiface.core.mesh.MorphTarget;

/**
 * A stage of {@link GltfReader}: the morph targets of every block ({@link GltfGeometry.Block}),
 * named by {@code mesh.extras.targetNames} (else {@code targetN}) and merged by name across blocks
 * and meshes, in order of first appearance; then the VRM expressions ({@link VrmTargets}) as more
 * targets. Reads the target accessors; writes only the warnings. Package-private; stateless.
 */
final class GltfTargets {
    private GltfTargets() {}

    /**
     * @param vertexCount the model's vertices (for the VRM expressions, which span all blocks)
     * @param eps position deltas at most this long are dropped ({@link MorphTarget#fromDeltas})
     */
    static List<MorphTarget> read(
            GltfJson json,
            GltfAccessors acc,
            List<GltfGeometry.Block> blocks,
            int vertexCount,
            float eps,
            VrmExpressions vrm,
            List<String> warnings)
            throws IOException {
        Map<String, List<Object[]>> byMeshTarget = new LinkedHashMap<>();
        Map<String, List<MorphTarget>> pieces = new LinkedHashMap<>();
        Map<String, List<Integer>> offsets = new LinkedHashMap<>();
        for (GltfGeometry.Block b : blocks) {
            if (b.targets == null) {
                continue;
            }
            Set<String> inBlock = new HashSet<>();
            for (int t = 0; t < b.targets.size(); t++) {
                String tptr = b.targetsPtr + "/" + t;
                JsonNode target = b.targets.get(t);
                if (!target.isObject()) {
                    throw json.error(tptr, "expected an object");
                }
                String name = uniqueName(json, b, t, inBlock, warnings);
                float[] dp = deltas(json, acc, target, "POSITION", tptr, b.count);
                float[] dn = deltas(json, acc, target, "NORMAL", tptr, b.count);
                if (!b.transform.isIdentity()) {
                    b.transform.vectors(dp);
                    b.transform.normalDeltas(dn);
                    GltfGeometry.requireFinite(json, dp, tptr + "/POSITION");
                    GltfGeometry.requireFinite(json, dn, tptr + "/NORMAL");
                }
                MorphTarget piece = MorphTarget.fromDeltas(name, b.count, dp, dn, eps);
                pieces.computeIfAbsent(name, k -> new ArrayList<>()).add(piece);
                offsets.computeIfAbsent(name, k -> new ArrayList<>()).add(b.base);
                byMeshTarget
                        .computeIfAbsent(b.mesh + "|" + t, k -> new ArrayList<>())
                        .add(new Object[] {piece, b.base});
            }
        }
        if (pieces.size() > ModelLimits.MAX_TARGETS) {
            throw InvalidInputException.of(
                    json.source,
                    pieces.size()
                            + " morph targets exceed the limit of "
                            + ModelLimits.MAX_TARGETS);
        }
        List<MorphTarget> out = merged(pieces, offsets);
        VrmTargets.addExpressions(vrm, byMeshTarget, out, vertexCount, eps, json.source, warnings);
        if (out.size() > ModelLimits.MAX_TARGETS) {
            throw InvalidInputException.of(
                    json.source,
                    out.size()
                            + " morph targets and VRM expressions exceed the limit of "
                            + ModelLimits.MAX_TARGETS);
        }
        return out;
    }

    /** A target's {@code POSITION} or {@code NORMAL} deltas; zeros if it has none. */
    private static float[] deltas(
            GltfJson json, GltfAccessors acc, JsonNode target, String key, String tptr, int count)
            throws IOException {
        if (target.get(key) == null) {
            return new float[3 * count];
        }
        return GltfGeometry.sameCount(
                json, acc, json.index(target, key, tptr), tptr + "/" + key, count, 3);
    }

    /**
     * Target {@code t}'s name in its block; a name given twice in one block gets a suffix (and a
     * warning), so that both targets survive the merge by name. Adds the name to {@code inBlock}.
     */
    private static String uniqueName(
            GltfJson json,
            GltfGeometry.Block b,
            int t,
            Set<String> inBlock,
            List<String> warnings) {
        String name =
                b.targetNames != null && t < b.targetNames.size()
                        ? b.targetNames.get(t)
                        : "target" + t;
        if (!inBlock.add(name)) {
            String renamed = name;
            for (int i = 2; inBlock.contains(renamed); i++) {
                renamed = name + "_" + i;
            }
            warnings.add(
                    json.source
                            + ": "
                            + b.meshPtr
                            + "/extras/targetNames/"
                            + t
                            + ": "
                            + GltfReader.clip(name)
                            + " given twice; the second is called "
                            + renamed);
            name = renamed;
            inBlock.add(name);
        }
        return name;
    }

    /** One target per name: its pieces, each shifted to its block's first vertex, concatenated. */
    private static List<MorphTarget> merged(
            Map<String, List<MorphTarget>> pieces, Map<String, List<Integer>> offsets) {
        List<MorphTarget> out = new ArrayList<>();
        for (Map.Entry<String, List<MorphTarget>> e : pieces.entrySet()) {
            List<Integer> offs = offsets.get(e.getKey());
            int total = 0;
            for (MorphTarget p : e.getValue()) {
                total += p.size();
            }
            int[] v = new int[total];
            float[] dp = new float[3 * total];
            float[] dn = new float[3 * total];
            int j = 0;
            for (int k = 0; k < e.getValue().size(); k++) {
                MorphTarget p = e.getValue().get(k);
                int off = offs.get(k);
                for (int i = 0; i < p.size(); i++) {
                    v[j] = p.verticesView()[i] + off;
                    System.arraycopy(p.positionDeltasView(), 3 * i, dp, 3 * j, 3);
                    System.arraycopy(p.normalDeltasView(), 3 * i, dn, 3 * j, 3);
                    j++;
                }
            }
            out.add(new MorphTarget(e.getKey(), v, dp, dn));
        }
        return out;
    }
}
