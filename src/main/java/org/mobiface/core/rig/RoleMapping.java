package org.mobiface.core.rig;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.format.ModelFolder;
import org.mobiface.core.format.TextTokens;

/**
 * A table of rules that say which morph targets (with weights) play a role such as {@code joy} or
 * {@code viseme_PP}: the built-in tables under {@code org/mobiface/core/rig/roles/} and the user's
 * own mapping file, both in the syntax documented at the top of {@code mobiface.roles}:
 *
 * <pre>
 * joy = Smile * 0.8 + CheekRaise    # comment
 * </pre>
 *
 * Immutable and thread-safe.
 */
public final class RoleMapping {
    /** One line of a table: a role and the weighted targets that make it. */
    public static final class Rule {
        private final String role;
        private final List<String> targets;
        private final float[] weights;
        private final String where;

        Rule(String role, List<String> targets, float[] weights, String where) {
            this.role = role;
            this.targets = Collections.unmodifiableList(new ArrayList<>(targets));
            this.weights = weights.clone();
            this.where = where;
        }

        public String role() {
            return role;
        }

        /** Target names as written; empty for "the neutral face". */
        public List<String> targets() {
            return targets;
        }

        public float weight(int i) {
            return weights[i];
        }

        /** {@code file:line} of the rule. */
        public String where() {
            return where;
        }
    }

    /** The built-in tables, in the order {@link TargetRoles} tries them. */
    public static final String[] BUILT_IN = {"mobiface", "oculus", "vrm", "arkit"};

    private static final int MAX_RULES = 100_000;
    private static final int MAX_TERMS = 256;

    private final String source;
    private final List<Rule> rules;

    private RoleMapping(String source, List<Rule> rules) {
        this.source = source;
        this.rules = Collections.unmodifiableList(rules);
    }

    public String source() {
        return source;
    }

    public List<Rule> rules() {
        return rules;
    }

    /** Parses a mapping file; a bad line throws with the file and line. */
    public static RoleMapping parse(String source, String text) {
        List<Rule> rules = new ArrayList<>();
        String[] lines = text.split("\n", -1);
        for (int i = 0; i < lines.length; i++) {
            Rule r = parseLine(source, i + 1, lines[i]);
            if (r != null) {
                if (rules.size() >= MAX_RULES) {
                    throw InvalidInputException.at(
                            source, i + 1, -1, "more than " + MAX_RULES + " rules");
                }
                rules.add(r);
            }
        }
        return new RoleMapping(source, rules);
    }

    /** Reads a mapping file from a stream (UTF-8). */
    public static RoleMapping read(String source, InputStream in) throws IOException {
        return parse(
                source, new String(ModelFolder.readBounded(in, source), StandardCharsets.UTF_8));
    }

    /** A built-in table by name ({@link #BUILT_IN}). */
    public static RoleMapping builtIn(String name) {
        String file = name + ".roles";
        try (InputStream in = RoleMapping.class.getResourceAsStream("roles/" + file)) {
            if (in == null) {
                throw new IllegalStateException(
                        "built-in role table " + file + " missing from the build");
            }
            return read(file, in);
        } catch (IOException e) {
            throw new IllegalStateException("cannot read built-in role table " + file, e);
        }
    }

    private static Rule parseLine(String source, int line, String raw) {
        String s = stripComment(raw).trim();
        if (s.isEmpty()) {
            return null;
        }
        int eq = s.indexOf('=');
        if (eq <= 0) {
            throw InvalidInputException.at(
                    source, line, -1, "expected 'role = target [* weight] + ...'");
        }
        String role = s.substring(0, eq).trim();
        if (!role.matches("[A-Za-z0-9_.-]{1,64}")) {
            throw InvalidInputException.at(
                    source, line, 1, "bad role name '" + TextTokens.clip(role) + "'");
        }
        String rhs = s.substring(eq + 1).trim();
        List<String> targets = new ArrayList<>();
        List<Float> weights = new ArrayList<>();
        if (!rhs.isEmpty()) {
            for (String term : splitTerms(rhs, source, line)) {
                if (targets.size() >= MAX_TERMS) {
                    throw InvalidInputException.at(
                            source, line, -1, "more than " + MAX_TERMS + " terms");
                }
                parseTerm(term.trim(), targets, weights, source, line);
            }
        }
        float[] w = new float[weights.size()];
        for (int i = 0; i < w.length; i++) {
            w[i] = weights.get(i);
        }
        return new Rule(role, targets, w, source + ":" + line);
    }

    /** Drops a '#' comment that is outside quotes. */
    private static String stripComment(String s) {
        boolean quoted = false;
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c == '"') {
                quoted = !quoted;
            } else if (c == '#' && !quoted) {
                return s.substring(0, i);
            }
        }
        return s;
    }

    private static List<String> splitTerms(String rhs, String source, int line) {
        List<String> terms = new ArrayList<>();
        boolean quoted = false;
        int start = 0;
        for (int i = 0; i < rhs.length(); i++) {
            char c = rhs.charAt(i);
            if (c == '"') {
                quoted = !quoted;
            } else if (c == '+' && !quoted) {
                terms.add(rhs.substring(start, i));
                start = i + 1;
            }
        }
        if (quoted) {
            throw InvalidInputException.at(source, line, -1, "unclosed quote");
        }
        terms.add(rhs.substring(start));
        return terms;
    }

    private static void parseTerm(
            String term, List<String> targets, List<Float> weights, String source, int line) {
        String name = term;
        float weight = 1f;
        int star = term.lastIndexOf('*');
        if (star >= 0 && term.indexOf('"', star) < 0) {
            name = term.substring(0, star).trim();
            String w = term.substring(star + 1).trim();
            weight = TextTokens.number(w, source, line);
            if (weight < -10f || weight > 10f) {
                throw InvalidInputException.at(
                        source, line, -1, "weight " + w + " outside -10..10");
            }
        }
        if (name.length() >= 2 && name.startsWith("\"") && name.endsWith("\"")) {
            name = name.substring(1, name.length() - 1);
        } else if (!name.matches("[^\\s\"*=+]+")) {
            throw InvalidInputException.at(
                    source,
                    line,
                    -1,
                    "bad target name '" + TextTokens.clip(name) + "' (quote names with spaces)");
        }
        if (name.isEmpty()) {
            throw InvalidInputException.at(source, line, -1, "empty target name");
        }
        targets.add(name);
        weights.add(weight);
    }
}
