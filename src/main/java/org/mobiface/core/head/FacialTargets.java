package org.mobiface.core.head;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Collections;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.mobiface.core.InvalidInputException;

/**
 * The recipes of the default head's morph targets: for each target, MPEG-4 FAP amplitudes (in FAP
 * units, FAPU/1024). The table is a versioned resource, {@code facial-targets.txt} next to this
 * class, one commented row per target, so it can be read and swapped without touching code.
 * Immutable and thread-safe once loaded.
 */
public final class FacialTargets {
    /** Resource name of the built-in table. */
    public static final String RESOURCE = "facial-targets.txt";

    /** Upper bound on a table's size, so a bad file cannot exhaust memory. */
    private static final int MAX_LINES = 10_000;

    private final Map<String, Map<Fap, Integer>> recipes;

    private FacialTargets(Map<String, Map<Fap, Integer>> recipes) {
        this.recipes = recipes;
    }

    /** The built-in table. */
    public static FacialTargets builtIn() {
        InputStream in = FacialTargets.class.getResourceAsStream(RESOURCE);
        if (in == null) {
            throw new IllegalStateException("missing resource " + RESOURCE);
        }
        try {
            return parse(in, RESOURCE);
        } catch (IOException e) {
            throw new IllegalStateException("cannot read " + RESOURCE, e);
        }
    }

    /**
     * Reads a table: lines of {@code target fap=value ...}, '#' starts a comment.
     *
     * @throws InvalidInputException naming the line and column of the first error
     */
    public static FacialTargets parse(InputStream in, String source) throws IOException {
        Map<String, Map<Fap, Integer>> recipes = new LinkedHashMap<>();
        BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8));
        String line;
        int lineNo = 0;
        while ((line = r.readLine()) != null) {
            lineNo++;
            if (lineNo > MAX_LINES) {
                throw InvalidInputException.at(source, lineNo, 1, "more than 10000 lines");
            }
            int hash = line.indexOf('#');
            String body = hash >= 0 ? line.substring(0, hash) : line;
            List<int[]> spans = tokens(body);
            if (spans.isEmpty()) {
                continue;
            }
            String name = body.substring(spans.get(0)[0], spans.get(0)[1]);
            if (recipes.containsKey(name)) {
                throw InvalidInputException.at(
                        source, lineNo, spans.get(0)[0] + 1, "target " + name + " defined twice");
            }
            Map<Fap, Integer> faps = new EnumMap<>(Fap.class);
            for (int k = 1; k < spans.size(); k++) {
                int col = spans.get(k)[0] + 1;
                String tok = body.substring(spans.get(k)[0], spans.get(k)[1]);
                int eq = tok.indexOf('=');
                if (eq <= 0) {
                    throw InvalidInputException.at(
                            source, lineNo, col, "expected fap=value, found '" + tok + "'");
                }
                Fap fap = Fap.byName(tok.substring(0, eq));
                if (fap == null) {
                    throw InvalidInputException.at(
                            source, lineNo, col, "unknown FAP '" + tok.substring(0, eq) + "'");
                }
                int value;
                try {
                    value = Integer.parseInt(tok.substring(eq + 1));
                } catch (NumberFormatException e) {
                    throw InvalidInputException.at(
                            source, lineNo, col + eq + 1, "expected an integer FAP amplitude");
                }
                if (Math.abs(value) > 4096) {
                    throw InvalidInputException.at(
                            source, lineNo, col + eq + 1, "FAP amplitude beyond +-4096");
                }
                faps.put(fap, value);
            }
            recipes.put(name, Collections.unmodifiableMap(faps));
        }
        return new FacialTargets(Collections.unmodifiableMap(recipes));
    }

    private static List<int[]> tokens(String s) {
        List<int[]> out = new ArrayList<>();
        int i = 0;
        while (i < s.length()) {
            while (i < s.length() && Character.isWhitespace(s.charAt(i))) {
                i++;
            }
            int start = i;
            while (i < s.length() && !Character.isWhitespace(s.charAt(i))) {
                i++;
            }
            if (i > start) {
                out.add(new int[] {start, i});
            }
        }
        return out;
    }

    /** Target names in table order. */
    public List<String> names() {
        return new ArrayList<>(recipes.keySet());
    }

    /** The FAP amplitudes of a target (empty for neutral), or null if there is no such target. */
    public Map<Fap, Integer> recipe(String target) {
        return recipes.get(target);
    }
}
