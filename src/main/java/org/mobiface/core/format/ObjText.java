package org.mobiface.core.format;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import org.mobiface.core.InvalidInputException;

/**
 * One Wavefront OBJ file as written, before welding: the position, texture coordinate and normal
 * lists and the triangles (polygons fan-triangulated) as triples of 0-based indices into them, with
 * -1 for an index the corner does not give. Package-private; built by {@link #parse} and consumed
 * by {@link ObjSetReader}. Not thread-safe while parsing, immutable after.
 */
final class ObjText {
    /** A run of triangles under one {@code g} group and {@code usemtl} material. */
    static final class Run {
        final String group;
        final String material;
        final int firstTriangle;

        Run(String group, String material, int firstTriangle) {
            this.group = group;
            this.material = material;
            this.firstTriangle = firstTriangle;
        }
    }

    final String source;
    float[] v = new float[3 * 64];
    int vCount;
    float[] vt = new float[2 * 64];
    int vtCount;
    float[] vn = new float[3 * 64];
    int vnCount;

    /** Per triangle corner: position, texcoord, normal index (0-based, -1 if absent). */
    int[] corners = new int[9 * 64];

    int triangleCount;

    /** The source line of each triangle, for messages. */
    int[] triangleLine = new int[64];

    final List<Run> runs = new ArrayList<>();
    final List<String> mtllibs = new ArrayList<>();

    /** Comment lines as written (without the '#'), for sidecar data some exporters put there. */
    final List<String> comments = new ArrayList<>();

    private ObjText(String source) {
        this.source = source;
    }

    /** Parses OBJ text; a bad line throws with the file and line number. */
    static ObjText parse(String source, byte[] data, List<String> warnings) {
        ObjText o = new ObjText(source);
        String text = new String(data, StandardCharsets.UTF_8);
        String group = null;
        String material = null;
        boolean runOpen = false;
        List<String> unknown = new ArrayList<>();
        String[] tok = new String[ModelLimits.MAX_FACE_CORNERS + 2];
        int[] face = new int[3 * ModelLimits.MAX_FACE_CORNERS];
        int pos = 0;
        int line = 0;
        int len = text.length();
        while (pos < len) {
            int end = text.indexOf('\n', pos);
            if (end < 0) {
                end = len;
            }
            line++;
            String raw = text.substring(pos, end);
            pos = end + 1;
            String s = raw.trim();
            if (s.isEmpty()) {
                continue;
            }
            if (s.charAt(0) == '#') {
                if (o.comments.size() < 100_000) {
                    o.comments.add(s.substring(1).trim());
                }
                continue;
            }
            int n = tokenize(s, tok, source, line);
            String key = tok[0];
            switch (key) {
                case "v" -> {
                    need(n >= 4, source, line, "'v' needs x y z");
                    o.addV(
                            TextTokens.number(tok[1], source, line),
                            TextTokens.number(tok[2], source, line),
                            TextTokens.number(tok[3], source, line),
                            line);
                }
                case "vt" -> {
                    need(n >= 2, source, line, "'vt' needs u [v]");
                    float tv = n >= 3 ? TextTokens.number(tok[2], source, line) : 0f;
                    o.addVt(TextTokens.number(tok[1], source, line), tv, line);
                }
                case "vn" -> {
                    need(n >= 4, source, line, "'vn' needs x y z");
                    o.addVn(
                            TextTokens.number(tok[1], source, line),
                            TextTokens.number(tok[2], source, line),
                            TextTokens.number(tok[3], source, line),
                            line);
                }
                case "f" -> {
                    need(n >= 4, source, line, "a face needs at least 3 corners");
                    int corners = n - 1;
                    for (int c = 0; c < corners; c++) {
                        o.corner(tok[c + 1], face, 3 * c, line);
                    }
                    if (!runOpen) {
                        o.runs.add(new Run(group, material, o.triangleCount));
                        runOpen = true;
                    }
                    for (int c = 1; c + 1 < corners; c++) {
                        o.addTriangle(face, 0, 3 * c, 3 * (c + 1), line);
                    }
                }
                case "usemtl" -> {
                    need(n >= 2, source, line, "'usemtl' needs a material name");
                    material = rest(s, key);
                    runOpen = false;
                }
                case "g", "o" -> {
                    String g = n >= 2 ? rest(s, key) : null;
                    if (!(g == null ? group == null : g.equals(group))) {
                        group = g;
                        runOpen = false;
                    }
                }
                case "mtllib" -> {
                    need(n >= 2, source, line, "'mtllib' needs a file name");
                    o.mtllibs.add(rest(s, key));
                }
                case "s", "l", "p", "vp" -> {
                    // Smoothing groups, lines, points, parameter vertices: nothing a face mesh
                    // needs.
                }
                default -> {
                    if (!unknown.contains(key) && unknown.size() < 20) {
                        unknown.add(key);
                        warnings.add(source + ":" + line + ": ignored OBJ statement '" + key + "'");
                    }
                }
            }
        }
        o.checkIndices();
        return o;
    }

    /** The line after the keyword, trimmed: names may contain spaces. */
    private static String rest(String s, String key) {
        return s.substring(key.length()).trim();
    }

    private static int tokenize(String s, String[] tok, String source, int line) {
        int n = 0;
        int i = 0;
        int len = s.length();
        while (i < len) {
            while (i < len && s.charAt(i) <= ' ') {
                i++;
            }
            if (i >= len) {
                break;
            }
            int start = i;
            while (i < len && s.charAt(i) > ' ') {
                i++;
            }
            if (n == tok.length) {
                throw InvalidInputException.at(
                        source,
                        line,
                        -1,
                        "more than "
                                + (tok.length - 2)
                                + " values on one line (polygon too large)");
            }
            tok[n++] = s.substring(start, i);
        }
        return n;
    }

    static void need(boolean ok, String source, int line, String reason) {
        if (!ok) {
            throw InvalidInputException.at(source, line, -1, reason);
        }
    }

    private void addV(float x, float y, float z, int line) {
        if (vCount >= ModelLimits.MAX_VERTICES) {
            throw InvalidInputException.at(
                    source, line, -1, "more than " + ModelLimits.MAX_VERTICES + " vertices");
        }
        if (3 * vCount + 3 > v.length) {
            v = java.util.Arrays.copyOf(v, v.length * 2);
        }
        v[3 * vCount] = x;
        v[3 * vCount + 1] = y;
        v[3 * vCount + 2] = z;
        vCount++;
    }

    private void addVt(float s, float t, int line) {
        if (vtCount >= ModelLimits.MAX_VERTICES) {
            throw InvalidInputException.at(
                    source,
                    line,
                    -1,
                    "more than " + ModelLimits.MAX_VERTICES + " texture coordinates");
        }
        if (2 * vtCount + 2 > vt.length) {
            vt = java.util.Arrays.copyOf(vt, vt.length * 2);
        }
        vt[2 * vtCount] = s;
        vt[2 * vtCount + 1] = t;
        vtCount++;
    }

    private void addVn(float x, float y, float z, int line) {
        if (vnCount >= ModelLimits.MAX_VERTICES) {
            throw InvalidInputException.at(
                    source, line, -1, "more than " + ModelLimits.MAX_VERTICES + " normals");
        }
        if (3 * vnCount + 3 > vn.length) {
            vn = java.util.Arrays.copyOf(vn, vn.length * 2);
        }
        vn[3 * vnCount] = x;
        vn[3 * vnCount + 1] = y;
        vn[3 * vnCount + 2] = z;
        vnCount++;
    }

    /** Parses {@code v}, {@code v/vt}, {@code v//vn} or {@code v/vt/vn} into face[at..at+2]. */
    private void corner(String t, int[] face, int at, int line) {
        int s1 = t.indexOf('/');
        int s2 = s1 < 0 ? -1 : t.indexOf('/', s1 + 1);
        if (s2 >= 0 && t.indexOf('/', s2 + 1) >= 0) {
            throw InvalidInputException.at(
                    source, line, -1, "bad face corner '" + TextTokens.clip(t) + "'");
        }
        String a = s1 < 0 ? t : t.substring(0, s1);
        String b = s1 < 0 ? "" : (s2 < 0 ? t.substring(s1 + 1) : t.substring(s1 + 1, s2));
        String c = s2 < 0 ? "" : t.substring(s2 + 1);
        face[at] = index(a, vCount, "position", line);
        face[at + 1] = b.isEmpty() ? -1 : index(b, vtCount, "texture coordinate", line);
        face[at + 2] = c.isEmpty() ? -1 : index(c, vnCount, "normal", line);
    }

    /**
     * A 1-based index, or a negative one relative to the current end of the list. Positive indices
     * may point forward (some exporters write faces first); {@link #checkIndices} checks them
     * against the final counts.
     */
    private int index(String t, int countSoFar, String what, int line) {
        int len = t.length();
        boolean ok = len > 0 && len < 11;
        for (int i = 0; i < len && ok; i++) {
            char ch = t.charAt(i);
            ok = (ch >= '0' && ch <= '9') || (i == 0 && ch == '-' && len > 1);
        }
        if (!ok) {
            throw InvalidInputException.at(
                    source, line, -1, "bad " + what + " index '" + TextTokens.clip(t) + "'");
        }
        long i = Long.parseLong(t);
        if (i == 0) {
            throw InvalidInputException.at(
                    source, line, -1, what + " index 0 (OBJ indices start at 1)");
        }
        if (i < 0) {
            long r = countSoFar + i;
            if (r < 0) {
                throw InvalidInputException.at(
                        source,
                        line,
                        -1,
                        what + " index " + i + " reaches before the first of " + countSoFar);
            }
            return (int) r;
        }
        if (i > ModelLimits.MAX_VERTICES) {
            throw InvalidInputException.at(
                    source, line, -1, what + " index " + i + " beyond any limit");
        }
        return (int) (i - 1);
    }

    private void addTriangle(int[] face, int a, int b, int c, int line) {
        if (triangleCount >= ModelLimits.MAX_TRIANGLES) {
            throw InvalidInputException.at(
                    source, line, -1, "more than " + ModelLimits.MAX_TRIANGLES + " triangles");
        }
        if (9 * triangleCount + 9 > corners.length) {
            corners = java.util.Arrays.copyOf(corners, corners.length * 2);
        }
        if (triangleCount + 1 > triangleLine.length) {
            triangleLine = java.util.Arrays.copyOf(triangleLine, triangleLine.length * 2);
        }
        int o = 9 * triangleCount;
        System.arraycopy(face, a, corners, o, 3);
        System.arraycopy(face, b, corners, o + 3, 3);
        System.arraycopy(face, c, corners, o + 6, 3);
        triangleLine[triangleCount] = line;
        triangleCount++;
    }

    private void checkIndices() {
        for (int t = 0; t < triangleCount; t++) {
            for (int k = 0; k < 3; k++) {
                int o = 9 * t + 3 * k;
                check(corners[o], vCount, "position", t);
                check(corners[o + 1], vtCount, "texture coordinate", t);
                check(corners[o + 2], vnCount, "normal", t);
            }
        }
    }

    private void check(int i, int count, String what, int t) {
        if (i >= count) {
            throw InvalidInputException.at(
                    source,
                    triangleLine[t],
                    -1,
                    what + " index " + (i + 1) + " but the file has " + count);
        }
    }
}
