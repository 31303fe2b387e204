package org.mobiface.export.gltf;

import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.mobiface.core.mesh.MorphTarget;

/**
 * Turns VRM expressions into morph targets of the model: each is the weighted sum of the targets it
 * binds, over every block (node instance) of each bound mesh. An expression whose name a target of
 * the file already has, or that binds nothing that exists, is left out with a warning.
 * Package-private; stateless.
 */
final class VrmTargets {
    private VrmTargets() {}

    /**
     * @param pieces per {@code "mesh|target"}: each block's piece and the block's first vertex
     * @param out the model's targets so far; expressions are appended
     */
    static void addExpressions(
            VrmExpressions vrm,
            Map<String, List<Object[]>> pieces,
            List<MorphTarget> out,
            int vertexCount,
            float eps,
            String source,
            List<String> warnings) {
        if (vrm.version == null || vrm.expressions.isEmpty()) {
            return;
        }
        Set<String> names = new HashSet<>();
        for (MorphTarget t : out) {
            names.add(t.name());
        }
        for (VrmExpressions.Expression x : vrm.expressions) {
            if (names.contains(x.name)) {
                if (!(x.binds.size() == 1 && x.binds.get(0).weight == 1f)) {
                    warn(warnings, source, x, "has the name of a morph target; the target is used");
                }
                continue;
            }
            float[] dp = new float[3 * vertexCount];
            float[] dn = new float[3 * vertexCount];
            boolean any = false;
            for (VrmExpressions.Bind b : x.binds) {
                List<Object[]> ps = pieces.get(b.mesh + "|" + b.target);
                if (ps == null || b.weight == 0f) {
                    continue;
                }
                for (Object[] p : ps) {
                    MorphTarget t = (MorphTarget) p[0];
                    int base = (Integer) p[1];
                    int[] v = t.verticesView();
                    float[] tp = t.positionDeltasView();
                    float[] tn = t.normalDeltasView();
                    for (int i = 0; i < v.length; i++) {
                        int o = 3 * (base + v[i]);
                        for (int c = 0; c < 3; c++) {
                            dp[o + c] += b.weight * tp[3 * i + c];
                            dn[o + c] += b.weight * tn[3 * i + c];
                        }
                    }
                    any = true;
                }
            }
            if (!any) {
                if (!x.binds.isEmpty()) {
                    warn(warnings, source, x, "binds no morph target of the scene; left out");
                }
                continue;
            }
            out.add(MorphTarget.fromDeltas(x.name, vertexCount, dp, dn, eps));
            names.add(x.name);
        }
    }

    private static void warn(
            List<String> warnings, String source, VrmExpressions.Expression x, String what) {
        warnings.add(
                source + ": " + x.ptr + ": VRM expression " + GltfReader.clip(x.name) + " " + what);
    }
}
