package org.mobiface.core.format;

import java.math.BigDecimal;
import java.nio.charset.StandardCharsets;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.TextureImage;

/**
 * Writes a {@link MorphMesh} as an OBJ set that {@link ObjSetReader} (and FaceGen-style tools)
 * read: {@code neutral.obj}, one full OBJ per target with the same faces, {@code model.mtl}, the
 * textures as PNG, {@code targets.txt} (target order) and {@code landmarks.txt} (feature points).
 *
 * <p>Each mesh vertex becomes one v, vt and vn line, so faces read {@code i/i/i} and the set reads
 * back with the same vertex order. Numbers are written as the shortest decimal that reads back to
 * the same float, without exponents: output is deterministic and lossless. Stateless and
 * thread-safe.
 */
public final class ObjSetWriter {
    /** The material library every OBJ of the set names. */
    public static final String MTL = "model.mtl";

    private ObjSetWriter() {}

    /**
     * The files of the set, by file name, in a fixed order.
     *
     * @throws InvalidInputException if a target name cannot be a file name
     */
    public static Map<String, byte[]> write(MorphMesh model, TextureCodec codec) {
        Mesh m = model.base();
        Map<String, byte[]> files = new LinkedHashMap<>();
        for (MorphTarget t : model.targets()) {
            if (!isEmptyNeutral(t)) {
                checkTargetName(t.name());
            }
        }
        Map<String, String> textureFiles = textureFileNames(m);
        String faces = faces(m);
        int n = m.vertexCount();
        float[] pos = m.positionsView();
        float[] nor = m.normalsView();
        files.put(ObjSetReader.NEUTRAL, obj("neutral", m, pos, nor, faces));
        for (MorphTarget t : model.targets()) {
            if (isEmptyNeutral(t)) {
                continue; // neutral.obj is its shape; targets.txt keeps its place in the order
            }
            float[] p = pos.clone();
            float[] q = nor.clone();
            int[] v = t.verticesView();
            float[] dp = t.positionDeltasView();
            float[] dn = t.normalDeltasView();
            for (int i = 0; i < v.length; i++) {
                for (int k = 0; k < 3; k++) {
                    p[3 * v[i] + k] += dp[3 * i + k];
                    q[3 * v[i] + k] += dn[3 * i + k];
                }
            }
            files.put(t.name() + ".obj", obj(t.name(), m, p, q, faces));
        }
        files.put(MTL, mtl(m, textureFiles));
        for (Map.Entry<String, String> e : textureFiles.entrySet()) {
            if (codec == null) {
                throw new IllegalStateException(
                        "a texture codec is needed to write " + e.getValue());
            }
            files.put(e.getValue(), codec.encode(m.textures().get(e.getKey())));
        }
        StringBuilder order =
                new StringBuilder("# mobiface OBJ set: morph targets in order, one a line\n");
        for (MorphTarget t : model.targets()) {
            order.append(t.name()).append('\n');
        }
        files.put(ObjSetReader.TARGET_ORDER, order.toString().getBytes(StandardCharsets.UTF_8));
        if (!model.featurePoints().isEmpty()) {
            StringBuilder lm = new StringBuilder();
            lm.append(
                    "# mobiface feature points: <MPEG-4 id> <1-based vertex number in neutral.obj>\n");
            for (FeaturePoint fp : model.featurePoints().values()) {
                lm.append(fp.id()).append(' ').append(fp.vertex() + 1).append('\n');
            }
            files.put(ObjSetReader.LANDMARKS, lm.toString().getBytes(StandardCharsets.UTF_8));
        }
        if (n == 0) {
            throw InvalidInputException.of("model", "no vertices to write");
        }
        return files;
    }

    /** An empty target named neutral (DESIGN.md's target list) is the base itself. */
    static boolean isEmptyNeutral(MorphTarget t) {
        return t.name().equals("neutral") && t.size() == 0;
    }

    private static void checkTargetName(String name) {
        if (!name.matches("[A-Za-z0-9_][A-Za-z0-9_.+-]{0,127}")
                || name.equals("neutral")
                || name.toLowerCase(Locale.ROOT).equals("model")) {
            throw InvalidInputException.inField(
                    "target " + name,
                    "name",
                    "cannot be an OBJ file name (letters, digits, _ . + - only)");
        }
    }

    /** A safe, unique PNG file name per texture. */
    private static Map<String, String> textureFileNames(Mesh m) {
        Map<String, String> names = new LinkedHashMap<>();
        Set<String> used = new LinkedHashSet<>();
        for (TextureImage t : m.textures().values()) {
            String base =
                    t.name()
                            .substring(
                                    Math.max(t.name().lastIndexOf('/'), t.name().lastIndexOf('\\'))
                                            + 1);
            base = base.replaceFirst("(?i)\\.(png|jpe?g)$", "").replaceAll("[^A-Za-z0-9_.+-]", "_");
            if (base.isEmpty() || base.startsWith(".")) {
                base = "texture" + base;
            }
            String file = base + ".png";
            for (int i = 2; used.contains(file.toLowerCase(Locale.ROOT)); i++) {
                file = base + "_" + i + ".png";
            }
            used.add(file.toLowerCase(Locale.ROOT));
            names.put(t.name(), file);
        }
        return names;
    }

    private static String faces(Mesh m) {
        StringBuilder sb = new StringBuilder();
        for (MeshPart p : m.parts()) {
            sb.append("g ").append(oneLine(p.name())).append('\n');
            sb.append("usemtl ").append(oneLine(p.material())).append('\n');
            for (int i = 0; i < p.indexCount(); i += 3) {
                sb.append('f');
                for (int k = 0; k < 3; k++) {
                    int v = p.index(i + k) + 1;
                    sb.append(' ').append(v).append('/').append(v).append('/').append(v);
                }
                sb.append('\n');
            }
        }
        return sb.toString();
    }

    private static byte[] obj(String name, Mesh m, float[] pos, float[] nor, String faces) {
        StringBuilder sb = new StringBuilder(faces.length() * 2 + 64 * m.vertexCount());
        sb.append("# mobiface OBJ set: ").append(name).append('\n');
        sb.append("mtllib ").append(MTL).append('\n');
        int n = m.vertexCount();
        for (int i = 0; i < n; i++) {
            sb.append('v');
            for (int k = 0; k < 3; k++) {
                sb.append(' ').append(decimal(pos[3 * i + k]));
            }
            sb.append('\n');
        }
        float[] uv = m.texCoordsView();
        for (int i = 0; i < n; i++) {
            sb.append("vt ")
                    .append(decimal(uv[2 * i]))
                    .append(' ')
                    .append(decimal(uv[2 * i + 1]))
                    .append('\n');
        }
        for (int i = 0; i < n; i++) {
            sb.append("vn");
            for (int k = 0; k < 3; k++) {
                sb.append(' ').append(decimal(nor[3 * i + k]));
            }
            sb.append('\n');
        }
        sb.append(faces);
        return sb.toString().getBytes(StandardCharsets.UTF_8);
    }

    private static byte[] mtl(Mesh m, Map<String, String> textureFiles) {
        StringBuilder sb = new StringBuilder("# mobiface materials\n");
        for (Material mat : m.materials().values()) {
            float[] d = mat.diffuse();
            float[] s = mat.specular();
            sb.append("newmtl ").append(oneLine(mat.name())).append('\n');
            sb.append("Kd ")
                    .append(decimal(d[0]))
                    .append(' ')
                    .append(decimal(d[1]))
                    .append(' ')
                    .append(decimal(d[2]))
                    .append('\n');
            sb.append("Ks ")
                    .append(decimal(s[0]))
                    .append(' ')
                    .append(decimal(s[1]))
                    .append(' ')
                    .append(decimal(s[2]))
                    .append('\n');
            // OpenGL's shininess 0..128 is MTL's Ns 0..1000.
            sb.append("Ns ").append(decimal(mat.shininess() / 0.128f)).append('\n');
            sb.append("d ").append(decimal(d[3])).append('\n');
            if (mat.texture() != null && textureFiles.containsKey(mat.texture())) {
                sb.append("map_Kd ").append(textureFiles.get(mat.texture())).append('\n');
            }
            sb.append('\n');
        }
        return sb.toString().getBytes(StandardCharsets.UTF_8);
    }

    private static String oneLine(String s) {
        String t = s.replace('\n', ' ').replace('\r', ' ').trim();
        return t.isEmpty() ? "_" : t;
    }

    /** The shortest decimal that reads back as {@code f}, never in exponent form; -0 as 0. */
    static String decimal(float f) {
        if (f == 0f) {
            return "0";
        }
        String s = Float.toString(f);
        if (s.indexOf('E') >= 0) {
            s = new BigDecimal(s).toPlainString();
        }
        if (s.endsWith(".0")) {
            s = s.substring(0, s.length() - 2);
        }
        return s;
    }
}
