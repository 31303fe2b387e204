package org.mobiface.core.format;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.TextureImage;
import org.mobiface.core.mesh.VertexNormals;

/**
 * Reads an OBJ set the way FaceGen exports a head: a folder with {@code neutral.obj} and one OBJ
 * per morph target of the same topology ({@code <target>.obj}), their MTL library and textures, and
 * optionally {@code targets.txt} (target order) and {@code landmarks.txt} (feature points).
 * docs/model-formats.md describes the layout.
 *
 * <p>Stages: {@link ObjText#parse parse} each file; {@link #weld} the neutral's separate v/vt/vn
 * indices into one vertex per distinct (v, vt, vn) triple, sorted by that triple so a set this
 * project wrote (one v/vt/vn per vertex) reads back in the same order; {@link #checkSameTopology}
 * for each target; build sparse targets with {@link SparseTargets}; {@link #readMaterials}; read
 * the sidecars. A missing texture is a warning and a plain material, never a failure.
 *
 * <p>Stateless and thread-safe.
 */
public final class ObjSetReader {
    /** The neutral mesh's file name in an OBJ set. */
    public static final String NEUTRAL = "neutral.obj";

    /** The optional list of target names, one a line, fixing their order. */
    public static final String TARGET_ORDER = "targets.txt";

    /** A target of this name listed in targets.txt is the neutral shape: an empty target. */
    static final String NEUTRAL_TARGET = "neutral";

    /** The optional feature point sidecar: {@code <MPEG-4 id> <1-based OBJ v index>} a line. */
    public static final String LANDMARKS = "landmarks.txt";

    /** The name of the material faces get before any {@code usemtl}. */
    public static final String DEFAULT_MATERIAL = "default";

    private ObjSetReader() {}

    /**
     * Reads the OBJ set in {@code folder}: {@code neutral.obj} and every other {@code *.obj} as a
     * target.
     *
     * @param codec decodes textures; null reads no textures (with a warning per map)
     * @param warnings receives one line per recoverable problem
     */
    public static MorphMesh read(ModelFolder folder, TextureCodec codec, List<String> warnings)
            throws IOException {
        List<String> files = folder.list();
        if (!files.contains(NEUTRAL)) {
            throw InvalidInputException.of(
                    folder.name(), "no " + NEUTRAL + " in the folder (an OBJ set needs it)");
        }
        List<String> targetNames = targetOrder(folder, files, warnings);
        return read(folder, NEUTRAL, targetNames, codec, warnings);
    }

    /** Reads one OBJ file of {@code folder} as a model without targets. */
    public static MorphMesh readSingle(
            ModelFolder folder, String objName, TextureCodec codec, List<String> warnings)
            throws IOException {
        return read(folder, objName, new ArrayList<>(), codec, warnings);
    }

    private static MorphMesh read(
            ModelFolder folder,
            String neutralName,
            List<String> targetNames,
            TextureCodec codec,
            List<String> warnings)
            throws IOException {
        ObjText neutral = ObjText.parse(neutralName, required(folder, neutralName), warnings);
        if (neutral.triangleCount == 0) {
            throw InvalidInputException.of(neutralName, "no faces");
        }
        Welding w = weld(neutral);
        int n = w.count;
        float[] positions = new float[3 * n];
        float[] texCoords = new float[2 * n];
        for (int i = 0; i < n; i++) {
            int vi = w.v[i], ti = w.vt[i];
            System.arraycopy(neutral.v, 3 * vi, positions, 3 * i, 3);
            if (ti >= 0) {
                texCoords[2 * i] = neutral.vt[2 * ti];
                texCoords[2 * i + 1] = neutral.vt[2 * ti + 1];
            }
        }
        List<MeshPart> parts = parts(neutral, w);
        float[] normals = normals(neutral, w, positions, parts);

        List<Material> materials = new ArrayList<>();
        List<TextureImage> textures = new ArrayList<>();
        readMaterials(folder, neutral, parts, codec, materials, textures, warnings);
        Mesh base = new Mesh(positions, normals, texCoords, parts, materials, textures);

        if (targetNames.size() > ModelLimits.MAX_TARGETS) {
            throw InvalidInputException.of(
                    folder.name(),
                    targetNames.size() + " targets exceed the limit of " + ModelLimits.MAX_TARGETS);
        }
        float eps = MorphTarget.positionEpsilon(base.boundsDiagonal());
        List<MorphTarget> targets = new ArrayList<>();
        for (String t : targetNames) {
            if (t.equals(NEUTRAL_TARGET)) {
                // Listed in targets.txt: the empty target that is the base itself.
                targets.add(new MorphTarget(t, new int[0], new float[0], new float[0]));
                continue;
            }
            String file = t + ".obj";
            ObjText shape = ObjText.parse(file, required(folder, file), warnings);
            checkSameTopology(neutral, neutralName, shape);
            float[] tp = new float[3 * n];
            for (int i = 0; i < n; i++) {
                System.arraycopy(shape.v, 3 * w.v[i], tp, 3 * i, 3);
            }
            float[] tn = normals(shape, w, tp, parts);
            targets.add(MorphTarget.fromShape(t, positions, normals, tp, tn, eps));
        }
        List<FeaturePoint> points = landmarks(folder, neutral, w, warnings);
        return new MorphMesh(base, targets, points);
    }

    private static byte[] required(ModelFolder folder, String name) throws IOException {
        byte[] data = folder.read(name);
        if (data == null) {
            throw InvalidInputException.of(name, "file not found in " + folder.name());
        }
        return data;
    }

    /**
     * Targets in the order of targets.txt, then the other OBJ files by name (digits numerically).
     */
    private static List<String> targetOrder(
            ModelFolder folder, List<String> files, List<String> warnings) throws IOException {
        List<String> all = new ArrayList<>();
        for (String f : files) {
            if (f.toLowerCase(Locale.ROOT).endsWith(".obj") && !f.equals(NEUTRAL)) {
                all.add(f.substring(0, f.length() - 4));
            }
        }
        all.sort(ObjSetReader::naturalOrder);
        byte[] order = folder.read(TARGET_ORDER);
        if (order == null) {
            return all;
        }
        List<String> listed = new ArrayList<>();
        String[] lines = new String(order, StandardCharsets.UTF_8).split("\n", -1);
        for (int i = 0; i < lines.length; i++) {
            String s = lines[i].trim();
            if (s.isEmpty() || s.startsWith("#")) {
                continue;
            }
            if (!all.contains(s) && !s.equals(NEUTRAL_TARGET)) {
                throw InvalidInputException.at(
                        TARGET_ORDER,
                        i + 1,
                        -1,
                        "target " + TextTokens.clip(s) + " has no " + s + ".obj");
            }
            if (listed.contains(s)) {
                throw InvalidInputException.at(
                        TARGET_ORDER, i + 1, -1, "target " + TextTokens.clip(s) + " listed twice");
            }
            listed.add(s);
        }
        for (String t : all) {
            if (!listed.contains(t)) {
                warnings.add(
                        TARGET_ORDER
                                + ": "
                                + t
                                + ".obj is not listed; read after the listed targets");
                listed.add(t);
            }
        }
        return listed;
    }

    /** Compares names with runs of digits as numbers: viseme2 before viseme10. */
    static int naturalOrder(String a, String b) {
        int i = 0, j = 0;
        while (i < a.length() && j < b.length()) {
            char ca = a.charAt(i), cb = b.charAt(j);
            if (Character.isDigit(ca) && Character.isDigit(cb)) {
                int si = i, sj = j;
                while (i < a.length() && Character.isDigit(a.charAt(i))) {
                    i++;
                }
                while (j < b.length() && Character.isDigit(b.charAt(j))) {
                    j++;
                }
                String na = a.substring(si, i).replaceFirst("^0+(?=.)", "");
                String nb = b.substring(sj, j).replaceFirst("^0+(?=.)", "");
                int c = na.length() != nb.length() ? na.length() - nb.length() : na.compareTo(nb);
                if (c != 0) {
                    return c;
                }
            } else {
                if (ca != cb) {
                    return ca - cb;
                }
                i++;
                j++;
            }
        }
        int c = (a.length() - i) - (b.length() - j);
        return c != 0 ? c : a.compareTo(b);
    }

    /** The welded vertices: the (v, vt, vn) triple of each, and each triangle corner's vertex. */
    static final class Welding {
        int count;
        int[] v;
        int[] vt;
        int[] vn;

        /** Per triangle corner, the welded vertex. */
        int[] cornerVertex;

        /** Per OBJ position, the first welded vertex using it, or -1. */
        int[] firstOfPosition;
    }

    /**
     * One vertex per distinct (v, vt, vn) triple. The triple packs into a long (21 bits each,
     * {@link ModelLimits#MAX_VERTICES} keeps it below 2^21), so sorting the packed keys both
     * de-duplicates and orders the vertices.
     */
    static Welding weld(ObjText o) {
        int corners = 3 * o.triangleCount;
        long[] keys = new long[corners];
        for (int c = 0; c < corners; c++) {
            keys[c] = pack(o.corners[3 * c], o.corners[3 * c + 1], o.corners[3 * c + 2]);
        }
        long[] sorted = keys.clone();
        Arrays.sort(sorted);
        int u = 0;
        for (int i = 0; i < sorted.length; i++) {
            if (i == 0 || sorted[i] != sorted[i - 1]) {
                sorted[u++] = sorted[i];
            }
        }
        Welding w = new Welding();
        w.count = u;
        w.v = new int[u];
        w.vt = new int[u];
        w.vn = new int[u];
        w.firstOfPosition = new int[o.vCount];
        Arrays.fill(w.firstOfPosition, -1);
        for (int i = 0; i < u; i++) {
            long k = sorted[i];
            w.v[i] = (int) (k >>> 42) - 1;
            w.vt[i] = (int) ((k >>> 21) & 0x1FFFFF) - 1;
            w.vn[i] = (int) (k & 0x1FFFFF) - 1;
            if (w.firstOfPosition[w.v[i]] < 0) {
                w.firstOfPosition[w.v[i]] = i;
            }
        }
        w.cornerVertex = new int[corners];
        for (int c = 0; c < corners; c++) {
            w.cornerVertex[c] = Arrays.binarySearch(sorted, 0, u, keys[c]);
        }
        return w;
    }

    private static long pack(int v, int vt, int vn) {
        return ((long) (v + 1) << 42) | ((long) (vt + 1) << 21) | (long) (vn + 1);
    }

    /**
     * One part per (group, material) pair, in order of first use; named by group, else material.
     */
    private static List<MeshPart> parts(ObjText o, Welding w) {
        Map<String, int[]> keyed = new LinkedHashMap<>();
        Map<String, Integer> sizes = new LinkedHashMap<>();
        Map<String, ObjText.Run> first = new LinkedHashMap<>();
        for (int r = 0; r < o.runs.size(); r++) {
            ObjText.Run run = o.runs.get(r);
            int end = r + 1 < o.runs.size() ? o.runs.get(r + 1).firstTriangle : o.triangleCount;
            String key = run.group + "\u0000" + run.material;
            if (!keyed.containsKey(key)) {
                if (keyed.size() >= ModelLimits.MAX_PARTS) {
                    throw InvalidInputException.of(
                            o.source, "more than " + ModelLimits.MAX_PARTS + " groups");
                }
                keyed.put(key, new int[3 * (end - run.firstTriangle)]);
                sizes.put(key, 0);
                first.put(key, run);
            }
            int[] idx = keyed.get(key);
            int size = sizes.get(key);
            int need = size + 3 * (end - run.firstTriangle);
            if (need > idx.length) {
                idx = Arrays.copyOf(idx, Math.max(need, idx.length * 2));
                keyed.put(key, idx);
            }
            System.arraycopy(w.cornerVertex, 3 * run.firstTriangle, idx, size, need - size);
            sizes.put(key, need);
        }
        List<MeshPart> parts = new ArrayList<>();
        for (Map.Entry<String, int[]> e : keyed.entrySet()) {
            ObjText.Run run = first.get(e.getKey());
            String material = run.material == null ? DEFAULT_MATERIAL : run.material;
            String name = run.group != null ? run.group : material;
            parts.add(
                    new MeshPart(
                            name, material, Arrays.copyOf(e.getValue(), sizes.get(e.getKey()))));
        }
        return parts;
    }

    /** The file's normals where each corner has one, else smooth normals of the geometry. */
    private static float[] normals(ObjText o, Welding w, float[] positions, List<MeshPart> parts) {
        float[] computed = null;
        float[] n = new float[positions.length];
        for (int i = 0; i < w.count; i++) {
            int ni = w.vn[i];
            if (ni >= 0 && ni < o.vnCount) {
                System.arraycopy(o.vn, 3 * ni, n, 3 * i, 3);
            } else {
                if (computed == null) {
                    computed = VertexNormals.compute(positions, parts);
                }
                System.arraycopy(computed, 3 * i, n, 3 * i, 3);
            }
        }
        VertexNormals.normalise(n);
        return n;
    }

    /** A target must have the neutral's positions count and exactly its faces, corner by corner. */
    private static void checkSameTopology(ObjText neutral, String neutralName, ObjText shape) {
        if (shape.vCount != neutral.vCount) {
            throw InvalidInputException.of(
                    shape.source,
                    shape.vCount
                            + " vertices but "
                            + neutralName
                            + " has "
                            + neutral.vCount
                            + " (a target needs the neutral's topology)");
        }
        int common = Math.min(shape.triangleCount, neutral.triangleCount);
        for (int t = 0; t < common; t++) {
            for (int k = 0; k < 9; k++) {
                if (shape.corners[9 * t + k] != neutral.corners[9 * t + k]) {
                    throw InvalidInputException.at(
                            shape.source,
                            shape.triangleLine[t],
                            -1,
                            "face differs from "
                                    + neutralName
                                    + " line "
                                    + neutral.triangleLine[t]
                                    + " (a target needs the neutral's topology)");
                }
            }
        }
        if (shape.triangleCount != neutral.triangleCount) {
            throw InvalidInputException.of(
                    shape.source,
                    shape.triangleCount
                            + " triangles but "
                            + neutralName
                            + " has "
                            + neutral.triangleCount
                            + " (a target needs the neutral's topology)");
        }
    }

    /** Materials of the MTL libraries, plain ones for names no library defines. */
    private static void readMaterials(
            ModelFolder folder,
            ObjText neutral,
            List<MeshPart> parts,
            TextureCodec codec,
            List<Material> materials,
            List<TextureImage> textures,
            List<String> warnings)
            throws IOException {
        Map<String, Material> byName = new LinkedHashMap<>();
        Map<String, TextureImage> decoded = new LinkedHashMap<>();
        for (String lib : neutral.mtllibs) {
            String file = lib.substring(Math.max(lib.lastIndexOf('/'), lib.lastIndexOf('\\')) + 1);
            byte[] data = folder.read(file);
            if (data == null) {
                warnings.add(
                        neutral.source
                                + ": material library "
                                + file
                                + " not found; plain materials used");
                continue;
            }
            for (MtlText.Entry e : MtlText.parse(file, data).entries) {
                String tex = null;
                if (e.mapKd != null) {
                    tex = texture(folder, file, e, codec, decoded, warnings);
                }
                // MTL's Ns runs 0..1000, OpenGL's shininess 0..128.
                byName.put(e.name, new Material(e.name, e.diffuse, e.specular, e.ns * 0.128f, tex));
            }
        }
        for (MeshPart p : parts) {
            if (!byName.containsKey(p.material())) {
                if (!p.material().equals(DEFAULT_MATERIAL)) {
                    warnings.add(
                            neutral.source
                                    + ": material "
                                    + p.material()
                                    + " is not defined; drawn plain grey");
                }
                byName.put(
                        p.material(),
                        new Material(
                                p.material(),
                                new float[] {0.8f, 0.8f, 0.8f, 1f},
                                new float[] {0f, 0f, 0f},
                                0f,
                                null));
            }
        }
        materials.addAll(byName.values());
        textures.addAll(decoded.values());
    }

    private static String texture(
            ModelFolder folder,
            String mtl,
            MtlText.Entry e,
            TextureCodec codec,
            Map<String, TextureImage> decoded,
            List<String> warnings)
            throws IOException {
        if (decoded.containsKey(e.mapKd)) {
            return e.mapKd;
        }
        String where = mtl + ":" + e.mapKdLine + ": ";
        if (codec == null) {
            warnings.add(
                    where
                            + "no image decoder on this platform; material "
                            + e.name
                            + " drawn without "
                            + e.mapKd);
            return null;
        }
        byte[] data = folder.read(e.mapKd);
        if (data == null) {
            warnings.add(
                    where
                            + "texture "
                            + e.mapKd
                            + " not found; material "
                            + e.name
                            + " drawn without it");
            return null;
        }
        decoded.put(e.mapKd, codec.decode(e.mapKd, data));
        return e.mapKd;
    }

    /** Feature points from landmarks.txt: {@code <id> <1-based OBJ position index>} a line. */
    private static List<FeaturePoint> landmarks(
            ModelFolder folder, ObjText neutral, Welding w, List<String> warnings)
            throws IOException {
        List<FeaturePoint> points = new ArrayList<>();
        byte[] data = folder.read(LANDMARKS);
        if (data == null) {
            return points;
        }
        String[] lines = new String(data, StandardCharsets.UTF_8).split("\n", -1);
        List<String> seen = new ArrayList<>();
        for (int i = 0; i < lines.length; i++) {
            String s = lines[i].trim();
            if (s.isEmpty() || s.startsWith("#")) {
                continue;
            }
            String[] tok = s.split("\\s+");
            if (tok.length != 2 || !tok[1].matches("[0-9]{1,9}")) {
                throw InvalidInputException.at(
                        LANDMARKS, i + 1, -1, "expected '<feature point id> <OBJ vertex number>'");
            }
            int v = Integer.parseInt(tok[1]);
            if (v < 1 || v > neutral.vCount) {
                throw InvalidInputException.at(
                        LANDMARKS,
                        i + 1,
                        -1,
                        "vertex " + v + " outside 1.." + neutral.vCount + " of " + neutral.source);
            }
            int welded = w.firstOfPosition[v - 1];
            if (welded < 0) {
                warnings.add(
                        LANDMARKS
                                + ":"
                                + (i + 1)
                                + ": vertex "
                                + v
                                + " is on no face; feature point "
                                + tok[0]
                                + " dropped");
                continue;
            }
            if (seen.contains(tok[0])) {
                throw InvalidInputException.at(
                        LANDMARKS,
                        i + 1,
                        -1,
                        "feature point " + TextTokens.clip(tok[0]) + " given twice");
            }
            if (points.size() >= ModelLimits.MAX_FEATURE_POINTS) {
                throw InvalidInputException.at(
                        LANDMARKS,
                        i + 1,
                        -1,
                        "more than " + ModelLimits.MAX_FEATURE_POINTS + " feature points");
            }
            seen.add(tok[0]);
            points.add(new FeaturePoint(tok[0], welded));
        }
        return points;
    }
}
