package org.mobiface.core.rig;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import org.mobiface.core.format.ModelFolder;

/**
 * The lips-together roles of the six emotions ({@code joyClosed}, ..., {@code surpriseClosed}):
 * what an emotion keeps while speech holds a lip contact. A model's own {@code <emotion>Closed}
 * target wins through the role tables; otherwise the role is derived here from the emotion's own
 * recipe without the targets of {@code roles/lip-parting.txt} (jawOpen, mouthOpen, mouthFunnel,
 * mouthLowerDown, ...): an ARKit surprise keeps its brows and wide eyes and loses its jaw drop. A
 * whole-face emotion target that parts the lips (VRM's {@code surprised}) leaves an empty recipe,
 * so on such a model the emotion gives way to the contact entirely.
 *
 * <p>Immutable and thread-safe (the table is read once).
 */
final class LipParting {
    static final String RESOURCE = "roles/lip-parting.txt";

    static final String SUFFIX = "Closed";

    private static volatile Set<String> parting;

    private LipParting() {}

    /**
     * Adds the derived lips-together role of every resolved emotion that has none yet.
     *
     * @param emotions the emotion roles
     */
    static void derive(
            List<String> emotions,
            Map<String, List<TargetRoles.WeightedTarget>> roles,
            Map<String, String> ruleOf) {
        Set<String> out = table();
        for (String e : emotions) {
            String closed = e + SUFFIX;
            List<TargetRoles.WeightedTarget> recipe = roles.get(e);
            if (recipe == null || roles.containsKey(closed)) {
                continue;
            }
            List<TargetRoles.WeightedTarget> kept = new ArrayList<>();
            for (TargetRoles.WeightedTarget w : recipe) {
                if (!out.contains(key(w.name()))) {
                    kept.add(w);
                }
            }
            roles.put(closed, Collections.unmodifiableList(kept));
            ruleOf.put(closed, ruleOf.get(e) + " without " + RESOURCE);
        }
    }

    /** Whether a target name is one of the table's (same loose match as the role tables). */
    static boolean partsTheLips(String targetName) {
        return table().contains(key(targetName));
    }

    private static String key(String name) {
        return name.substring(name.lastIndexOf('.') + 1).toLowerCase(Locale.ROOT);
    }

    private static Set<String> table() {
        Set<String> t = parting;
        if (t == null) {
            t = new HashSet<>();
            try (InputStream in = LipParting.class.getResourceAsStream(RESOURCE)) {
                if (in == null) {
                    throw new IllegalStateException(RESOURCE + " missing from the build");
                }
                String text =
                        new String(ModelFolder.readBounded(in, RESOURCE), StandardCharsets.UTF_8);
                for (String line : text.split("\n")) {
                    int hash = line.indexOf('#');
                    String s = (hash >= 0 ? line.substring(0, hash) : line).trim();
                    if (!s.isEmpty()) {
                        t.add(key(s));
                    }
                }
            } catch (IOException e) {
                throw new IllegalStateException("cannot read " + RESOURCE, e);
            }
            parting = t = Collections.unmodifiableSet(t);
        }
        return t;
    }
}
