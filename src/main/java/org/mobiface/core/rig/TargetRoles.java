package org.mobiface.core.rig;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.mobiface.core.format.ModelFolder;

/**
 * Which morph targets of a model play which animation role, so avatars named by other tools
 * animate: our names (DESIGN.md), Oculus/Ready Player Me visemes, VRM 0.x/1.0 presets and recipes
 * over ARKit's 52 blend shapes, plus a user mapping for anything else. The rules are data: the
 * commented tables under {@code org/mobiface/core/rig/roles/}.
 *
 * <p>For each role the tables are tried in order (user mapping, then {@link RoleMapping#BUILT_IN});
 * within a table its rules for the role in file order; the first rule whose targets all exist wins.
 * A role resolves to a list of (target index, weight) whose weighted sum is the role's shape.
 *
 * <p>The viseme set follows from what resolved: {@code table1} (viseme1..viseme16) when the model
 * has those, else {@code oculus15} when it has Oculus, VRM vowel or ARKit mouth shapes. The roles a
 * model should have are that set's visemes, the six emotions and {@code blink}; {@link
 * #missingRoles()} lists those it lacks and {@link #message()} says what the animation does without
 * them. Each resolved emotion also gets its lips-together role ({@code surpriseClosed}): the
 * model's own target by the tables, else derived by {@link LipParting}.
 *
 * <p>Immutable and thread-safe.
 */
public final class TargetRoles {
    /** One ingredient of a role: a target of the model and its weight. */
    public static final class WeightedTarget {
        private final int target;
        private final String name;
        private final float weight;

        WeightedTarget(int target, String name, float weight) {
            this.target = target;
            this.name = name;
            this.weight = weight;
        }

        /** Index in the model's target list. */
        public int target() {
            return target;
        }

        /** The target's name in the model. */
        public String name() {
            return name;
        }

        public float weight() {
            return weight;
        }

        @Override
        public String toString() {
            return name + "*" + weight;
        }
    }

    /** Viseme set of the paper's Table 1 (roles viseme1..viseme16). */
    public static final String TABLE1 = "table1";

    /** Viseme set of Oculus Lipsync (roles viseme_sil .. viseme_U). */
    public static final String OCULUS15 = "oculus15";

    /** Viseme set of VRM's five vowel presets (roles aa ih ou ee oh; viseme/vrm5.visemes). */
    public static final String VRM5 = "vrm5";

    private static final List<String> VRM5_ROLES = new ArrayList<>();
    private static final List<String> TABLE1_ROLES = new ArrayList<>();
    private static final List<String> OCULUS_ROLES = new ArrayList<>();
    private static final List<String> EMOTION_ROLES = new ArrayList<>();

    static {
        for (int i = 1; i <= 16; i++) {
            TABLE1_ROLES.add("viseme" + i);
        }
        for (String v :
                new String[] {
                    "sil", "PP", "FF", "TH", "DD", "kk", "CH", "SS", "nn", "RR", "aa", "E", "I",
                    "O", "U"
                }) {
            OCULUS_ROLES.add("viseme_" + v);
        }
        Collections.addAll(VRM5_ROLES, "aa", "ih", "ou", "ee", "oh");
        Collections.addAll(EMOTION_ROLES, "anger", "disgust", "joy", "fear", "surprise", "sadness");
    }

    private static volatile List<RoleMapping> builtIns;
    private static volatile Map<String, String> consequences;

    private final Map<String, List<WeightedTarget>> roles;
    private final Map<String, String> ruleOf;
    private final List<String> missing;
    private final String visemeSet;
    private final String visemeReason;
    private final String message;

    private TargetRoles(
            Map<String, List<WeightedTarget>> roles,
            Map<String, String> ruleOf,
            List<String> missing,
            String visemeSet,
            String visemeReason,
            String message) {
        this.visemeReason = visemeReason;
        this.roles = Collections.unmodifiableMap(roles);
        this.ruleOf = Collections.unmodifiableMap(ruleOf);
        this.missing = Collections.unmodifiableList(missing);
        this.visemeSet = visemeSet;
        this.message = message;
    }

    /**
     * Resolves the roles of a model's targets.
     *
     * @param targetNames the model's target names in order (indices in the result refer to it)
     * @param mapping the user's mapping, tried before the built-in tables, or null
     */
    public static TargetRoles resolve(List<String> targetNames, RoleMapping mapping) {
        Map<String, Integer> exact = new LinkedHashMap<>();
        Map<String, Integer> loose = new LinkedHashMap<>();
        for (int i = 0; i < targetNames.size(); i++) {
            String n = targetNames.get(i);
            if (!exact.containsKey(n)) {
                exact.put(n, i);
            }
            String k = looseKey(n);
            if (!loose.containsKey(k)) {
                loose.put(k, i);
            }
        }
        List<RoleMapping> tables = new ArrayList<>();
        if (mapping != null) {
            tables.add(mapping);
        }
        tables.addAll(builtIns());
        Map<String, List<WeightedTarget>> roles = new LinkedHashMap<>();
        Map<String, String> ruleOf = new LinkedHashMap<>();
        for (RoleMapping table : tables) {
            for (RoleMapping.Rule r : table.rules()) {
                if (roles.containsKey(r.role())) {
                    continue; // an earlier table, or an earlier rule of this one, decided it
                }
                List<WeightedTarget> w = apply(r, targetNames, exact, loose);
                if (w != null) {
                    roles.put(r.role(), Collections.unmodifiableList(w));
                    ruleOf.put(r.role(), r.where());
                }
            }
        }
        LipParting.derive(EMOTION_ROLES, roles, ruleOf);
        String[] choice = visemeSet(roles, ruleOf);
        String set = choice[0];
        List<String> expected = new ArrayList<>();
        expected.addAll(
                OCULUS15.equals(set) ? OCULUS_ROLES : VRM5.equals(set) ? VRM5_ROLES : TABLE1_ROLES);
        expected.addAll(EMOTION_ROLES);
        expected.add("blink");
        List<String> missing = new ArrayList<>();
        for (String role : expected) {
            if (!roles.containsKey(role)) {
                missing.add(role);
            }
        }
        return new TargetRoles(roles, ruleOf, missing, set, choice[1], message(missing, set));
    }

    /** The lower-cased name after its last '.', so "blendShape1.jawOpen" matches "jawopen". */
    private static String looseKey(String name) {
        return name.substring(name.lastIndexOf('.') + 1).toLowerCase(Locale.ROOT);
    }

    private static List<WeightedTarget> apply(
            RoleMapping.Rule r,
            List<String> names,
            Map<String, Integer> exact,
            Map<String, Integer> loose) {
        List<WeightedTarget> out = new ArrayList<>();
        for (int i = 0; i < r.targets().size(); i++) {
            String t = r.targets().get(i);
            Integer idx = exact.get(t);
            if (idx == null) {
                idx = loose.get(looseKey(t));
            }
            if (idx == null) {
                return null;
            }
            out.add(new WeightedTarget(idx, names.get(idx), r.weight(i)));
        }
        return out;
    }

    /**
     * {set, why}: the viseme set the model can show best. Our Table 1 targets first, then
     * Oculus/Ready Player Me visemes the model has as targets, then VRM's five vowels, then Oculus
     * visemes composed from ARKit shapes (arkit.roles).
     */
    private static String[] visemeSet(
            Map<String, List<WeightedTarget>> roles, Map<String, String> ruleOf) {
        int table1 = count(roles, TABLE1_ROLES);
        int oculus = 0;
        int composed = 0;
        for (String r : OCULUS_ROLES) {
            List<WeightedTarget> w = roles.get(r);
            if (w == null || w.isEmpty()) {
                continue;
            }
            String where = ruleOf.get(r);
            if (where.startsWith("vrm.roles:") || where.startsWith("arkit.roles:")) {
                composed++;
            } else {
                oculus++; // oculus.roles, or the user's mapping
            }
        }
        int vrm = count(roles, VRM5_ROLES);
        if (table1 > 0 && table1 >= oculus) {
            return new String[] {
                TABLE1, "the model has " + table1 + " of Table 1's visemes (viseme1..viseme16)"
            };
        }
        if (oculus > 0) {
            return new String[] {
                OCULUS15,
                "the model has " + oculus + " of the 14 Oculus/Ready Player Me visemes (viseme_*)"
            };
        }
        if (vrm > 0) {
            return new String[] {
                VRM5,
                "the model has "
                        + vrm
                        + " of VRM's 5 vowel presets (aa ih ou ee oh); consonants take the"
                        + " nearest vowel or the closed mouth (viseme/vrm5.visemes)"
            };
        }
        if (composed > 0) {
            return new String[] {
                OCULUS15,
                composed
                        + " of the 14 Oculus visemes are composed from the model's ARKit blend"
                        + " shapes (roles/arkit.roles)"
            };
        }
        return new String[] {null, "the model has no viseme targets; the mouth does not move"};
    }

    /** Roles of the list resolved to at least one target (the neutral silence does not count). */
    private static int count(Map<String, List<WeightedTarget>> roles, List<String> of) {
        int n = 0;
        for (String r : of) {
            List<WeightedTarget> w = roles.get(r);
            if (w != null && !w.isEmpty()) {
                n++;
            }
        }
        return n;
    }

    private static String message(List<String> missing, String set) {
        if (missing.isEmpty()) {
            return "all roles present (viseme set " + set + ")";
        }
        Map<String, String> why = consequences();
        StringBuilder sb = new StringBuilder("missing roles: ");
        List<String> visemes = new ArrayList<>();
        boolean first = true;
        for (String role : missing) {
            if (TABLE1_ROLES.contains(role)
                    || OCULUS_ROLES.contains(role)
                    || VRM5_ROLES.contains(role)) {
                visemes.add(role);
                continue;
            }
            sb.append(first ? "" : "; ").append("no ").append(role).append(" target: ");
            String w = why.get(role);
            sb.append(w != null ? w : "the role is not animated");
            first = false;
        }
        if (set == null) {
            sb.append(first ? "" : "; ").append(why.get("visemes"));
        } else if (!visemes.isEmpty()) {
            sb.append(first ? "" : "; ")
                    .append("viseme set ")
                    .append(set)
                    .append(" lacks ")
                    .append(String.join(", ", visemes))
                    .append(": ")
                    .append(why.get("viseme"));
        }
        return sb.toString();
    }

    private static List<RoleMapping> builtIns() {
        List<RoleMapping> b = builtIns;
        if (b == null) {
            b = new ArrayList<>();
            for (String name : RoleMapping.BUILT_IN) {
                b.add(RoleMapping.builtIn(name));
            }
            builtIns = b = Collections.unmodifiableList(b);
        }
        return b;
    }

    private static Map<String, String> consequences() {
        Map<String, String> c = consequences;
        if (c == null) {
            c = new LinkedHashMap<>();
            try (InputStream in = TargetRoles.class.getResourceAsStream("roles/missing.txt")) {
                if (in == null) {
                    throw new IllegalStateException("roles/missing.txt missing from the build");
                }
                String text =
                        new String(
                                ModelFolder.readBounded(in, "missing.txt"), StandardCharsets.UTF_8);
                for (String line : text.split("\n")) {
                    String s = line.trim();
                    if (s.isEmpty() || s.startsWith("#")) {
                        continue;
                    }
                    String[] kv = s.split("\\s+", 2);
                    c.put(kv[0], kv.length > 1 ? kv[1] : "");
                }
            } catch (IOException e) {
                throw new IllegalStateException("cannot read roles/missing.txt", e);
            }
            consequences = c = Collections.unmodifiableMap(c);
        }
        return c;
    }

    /** Every resolved role, by role name, in table order. */
    public Map<String, List<WeightedTarget>> roles() {
        return roles;
    }

    public boolean has(String role) {
        return roles.containsKey(role);
    }

    /** The role's weighted targets (empty for "the neutral face"), or null if unresolved. */
    public List<WeightedTarget> ingredients(String role) {
        return roles.get(role);
    }

    /** {@code table:line} of the rule that resolved the role, or null. */
    public String ruleOf(String role) {
        return ruleOf.get(role);
    }

    /**
     * {@link #TABLE1}, {@link #OCULUS15}, {@link #VRM5}, or null if the model has no viseme
     * targets.
     */
    public String visemeSet() {
        return visemeSet;
    }

    /**
     * The builtin viseme set {@code --visemes auto} speaks with on this model: {@code facegen16}
     * for Table 1 (and for a model without visemes), {@code oculus15}, or {@code vrm5}.
     */
    public String autoVisemes() {
        if (OCULUS15.equals(visemeSet)) {
            return "oculus15";
        }
        return VRM5.equals(visemeSet) ? "vrm5" : "facegen16";
    }

    /** One line saying why {@link #autoVisemes()} chose its set. */
    public String autoVisemesReason() {
        return visemeReason;
    }

    /** The expected roles the model lacks, in a fixed order (visemes, emotions, blink). */
    public List<String> missingRoles() {
        return missing;
    }

    /** One line for a user: which roles are missing and what the animation does without them. */
    public String message() {
        return message;
    }
}
