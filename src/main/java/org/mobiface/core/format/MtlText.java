package org.mobiface.core.format;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import org.mobiface.core.InvalidInputException;

/**
 * A Wavefront MTL material library as far as a face needs it: {@code Kd}, {@code Ks}, {@code Ns},
 * {@code d}/{@code Tr} and {@code map_Kd}. Everything else (ambient, illumination models, bump
 * maps) is ignored. Package-private; immutable after {@link #parse}.
 */
final class MtlText {
    /** One {@code newmtl} block. */
    static final class Entry {
        final String name;
        final int line;
        float[] diffuse = {0.8f, 0.8f, 0.8f, 1f};
        float[] specular = {0f, 0f, 0f};

        /** MTL's Ns, 0..1000. */
        float ns = 0f;

        /** The map_Kd file name (last token of the statement), or null. */
        String mapKd;

        int mapKdLine;

        Entry(String name, int line) {
            this.name = name;
            this.line = line;
        }
    }

    final List<Entry> entries = new ArrayList<>();

    static MtlText parse(String source, byte[] data) {
        MtlText m = new MtlText();
        String text = new String(data, StandardCharsets.UTF_8);
        Entry cur = null;
        int pos = 0;
        int line = 0;
        while (pos < text.length()) {
            int end = text.indexOf('\n', pos);
            if (end < 0) {
                end = text.length();
            }
            line++;
            String s = text.substring(pos, end).trim();
            pos = end + 1;
            if (s.isEmpty() || s.charAt(0) == '#') {
                continue;
            }
            String[] tok = s.split("\\s+", 64);
            String key = tok[0];
            if (key.equals("newmtl")) {
                ObjText.need(tok.length >= 2, source, line, "'newmtl' needs a name");
                if (m.entries.size() >= ModelLimits.MAX_PARTS) {
                    throw InvalidInputException.at(
                            source, line, -1, "more than " + ModelLimits.MAX_PARTS + " materials");
                }
                cur = new Entry(s.substring(6).trim(), line);
                m.entries.add(cur);
                continue;
            }
            if (cur == null) {
                if (key.equals("Kd")
                        || key.equals("Ks")
                        || key.equals("Ns")
                        || key.equals("map_Kd")) {
                    throw InvalidInputException.at(
                            source, line, -1, "'" + key + "' before any 'newmtl'");
                }
                continue;
            }
            switch (key) {
                case "Kd" -> readColour(tok, cur.diffuse, source, line);
                case "Ks" -> readColour(tok, cur.specular, source, line);
                case "Ns" -> {
                    ObjText.need(tok.length >= 2, source, line, "'Ns' needs a value");
                    cur.ns = Math.max(0f, Math.min(1000f, TextTokens.number(tok[1], source, line)));
                }
                case "d" -> {
                    ObjText.need(tok.length >= 2, source, line, "'d' needs a value");
                    cur.diffuse[3] = unit(TextTokens.number(tok[tok.length - 1], source, line));
                }
                case "Tr" -> {
                    ObjText.need(tok.length >= 2, source, line, "'Tr' needs a value");
                    cur.diffuse[3] =
                            1f - unit(TextTokens.number(tok[tok.length - 1], source, line));
                }
                case "map_Kd" -> {
                    ObjText.need(tok.length >= 2, source, line, "'map_Kd' needs a file name");
                    // Options (-s, -o, -clamp ...) come first; the file name is the last token.
                    String f = tok[tok.length - 1];
                    int slash = Math.max(f.lastIndexOf('/'), f.lastIndexOf('\\'));
                    cur.mapKd = f.substring(slash + 1);
                    cur.mapKdLine = line;
                }
                default -> {
                    // Ka, Ke, illum, Ni, map_Bump, ...: not used by the renderers.
                }
            }
        }
        return m;
    }

    private static float unit(float f) {
        return Math.max(0f, Math.min(1f, f));
    }

    /** {@code Kd r g b} (a single value means grey); {@code spectral}/{@code xyz} forms refused. */
    private static void readColour(String[] tok, float[] into, String source, int line) {
        ObjText.need(tok.length >= 2, source, line, "'" + tok[0] + "' needs r g b");
        float r = TextTokens.number(tok[1], source, line);
        float g = tok.length >= 4 ? TextTokens.number(tok[2], source, line) : r;
        float b = tok.length >= 4 ? TextTokens.number(tok[3], source, line) : r;
        into[0] = unit(r);
        into[1] = unit(g);
        into[2] = unit(b);
    }
}
