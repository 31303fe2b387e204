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
 * The parts of the six emotions the animation drives as roles of their own (docs/animation.md):
 *
 * <ul>
 *   <li>{@link #CLOSED}, {@code surpriseClosed}: what an emotion keeps while speech holds a lip
 *       contact, its recipe without the targets of {@code roles/lip-parting.txt} (jawOpen,
 *       mouthOpen, mouthFunnel, mouthLowerDown, ...): an ARKit surprise keeps its brows and wide
 *       eyes and loses its jaw drop. A whole-face emotion target that parts the lips (VRM's {@code
 *       surprised}) leaves an empty recipe: the emotion gives way to the contact entirely.
 *   <li>{@link #UPPER}, {@code surpriseUpper}: the emotion's upper face, which keeps the whole
 *       emotion while speech owns the lower face; its recipe with only the targets of {@code
 *       roles/upper-face.txt} (brow*, eyeWide, eyeSquint, cheekSquint). A whole-face emotion target
 *       leaves it empty: on such a model the upper face gives way to speech as much as the rest.
 * </ul>
 *
 * A model's own {@code <emotion><suffix>} target (or a table's rule for the role) wins; the part is
 * derived only for a resolved emotion without one.
 *
 * <p>Thread-safe (each table is read once).
 */
enum EmotionPart {
    CLOSED("Closed", "roles/lip-parting.txt", false),
    UPPER("Upper", "roles/upper-face.txt", true);

    private final String suffix;
    private final String resource;
    private final boolean keepListed;
    private volatile Set<String> table;

    EmotionPart(String suffix, String resource, boolean keepListed) {
        this.suffix = suffix;
        this.resource = resource;
        this.keepListed = keepListed;
    }

    /** Adds this part's derived role for every resolved emotion that has none yet. */
    void derive(
            List<String> emotions,
            Map<String, List<TargetRoles.WeightedTarget>> roles,
            Map<String, String> ruleOf) {
        Set<String> listed = table();
        for (String e : emotions) {
            String part = e + suffix;
            List<TargetRoles.WeightedTarget> recipe = roles.get(e);
            if (recipe == null || roles.containsKey(part)) {
                continue;
            }
            List<TargetRoles.WeightedTarget> kept = new ArrayList<>();
            for (TargetRoles.WeightedTarget w : recipe) {
                if (listed.contains(key(w.name())) == keepListed) {
                    kept.add(w);
                }
            }
            roles.put(part, Collections.unmodifiableList(kept));
            ruleOf.put(part, ruleOf.get(e) + (keepListed ? " within " : " without ") + resource);
        }
    }

    private static String key(String name) {
        return name.substring(name.lastIndexOf('.') + 1).toLowerCase(Locale.ROOT);
    }

    private Set<String> table() {
        Set<String> t = table;
        if (t == null) {
            t = new HashSet<>();
            try (InputStream in = EmotionPart.class.getResourceAsStream(resource)) {
                if (in == null) {
                    throw new IllegalStateException(resource + " missing from the build");
                }
                String text =
                        new String(ModelFolder.readBounded(in, resource), StandardCharsets.UTF_8);
                for (String line : text.split("\n")) {
                    int hash = line.indexOf('#');
                    String s = (hash >= 0 ? line.substring(0, hash) : line).trim();
                    if (!s.isEmpty()) {
                        t.add(key(s));
                    }
                }
            } catch (IOException e) {
                throw new IllegalStateException("cannot read " + resource, e);
            }
            table = t = Collections.unmodifiableSet(t);
        }
        return t;
    }
}
