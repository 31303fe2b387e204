package org.mobiface.export.gltf;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import java.util.concurrent.TimeUnit;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.TextureImage;
import org.mobiface.export.ImageTextures;

/**
 * The avatar fixtures of the bring-your-own-avatar tests, made from the default head: the head
 * exported under each naming web avatars use, then packed by gltfpack ({@code
 * src/test/fixtures/avatars/pack.sh}, npm, pinned) and given WebP textures (Debian's cwebp).
 *
 * <ul>
 *   <li>{@code ours}: mobiface's own names, one mesh (what {@link GltfWriter} writes);
 *   <li>{@code oculus}: a Ready Player Me-like avatar: Oculus {@code viseme_*} and a few ARKit
 *       shapes, split into Wolf3D_Head, Wolf3D_Teeth and Wolf3D_Eyes meshes whose targets move
 *       together, a body below the head, two skins over an Armature with a {@code Head} joint;
 *   <li>{@code arkit}: ARKit blend shapes only (jawOpen, mouthFunnel, ...), composed from the
 *       head's visemes and split left/right; no skin: framing follows the face targets;
 *   <li>{@code vrm0}: a VRoid-like VRM 0.x: {@code Fcl_*} targets, blend-shape groups A I U E O,
 *       humanoid head bone {@code J_Bip_C_Head}, a body, unlit eyes;
 *   <li>{@code vrm1}: the same as VRM 1.0 ({@code VRMC_vrm} expressions aa ih ou ee oh, ...).
 * </ul>
 *
 * Each is written as {@code NAME.glb}; {@link #pack} adds {@code NAME-q.glb} (gltfpack default
 * quantisation), {@code NAME-c.glb} (plus meshopt compression) and {@code vrm1-webp-*.glb}.
 * Deterministic; run {@code main(dir)} to make them by hand.
 */
public final class AvatarFixtures {
    public static final String[] NAMINGS = {"ours", "oculus", "arkit", "vrm0", "vrm1"};

    private static final ObjectMapper MAPPER = new ObjectMapper();
    private static final String PACK_SCRIPT = "src/test/fixtures/avatars/pack.sh";

    private AvatarFixtures() {}

    public static void main(String[] args) throws Exception {
        Path dir = Paths.get(args.length > 0 ? args[0] : "target/avatar-fixtures");
        ensure(dir);
        System.out.println("fixtures in " + dir.toAbsolutePath());
    }

    /**
     * Writes the fixtures into {@code dir} unless a complete set made from the same head and the
     * same packing script is there already: {@code .complete} holds a SHA-256 of the exports and
     * the script, so a set left from an older default head is made again (it once failed a mouth
     * check after the head's f/v shape was retuned).
     */
    public static synchronized Path ensure(Path dir) throws IOException, InterruptedException {
        Path done = dir.resolve(".complete");
        MorphMesh head = DefaultHead.generate();
        Map<String, byte[]> exports = new LinkedHashMap<>();
        for (String naming : NAMINGS) {
            exports.put(naming, export(head, naming));
        }
        String key = fingerprint(exports);
        if (Files.isRegularFile(done)
                && new String(Files.readAllBytes(done), StandardCharsets.UTF_8).equals(key)) {
            return dir;
        }
        Files.deleteIfExists(done);
        Files.createDirectories(dir);
        for (Map.Entry<String, byte[]> e : exports.entrySet()) {
            Files.write(dir.resolve(e.getKey() + ".glb"), e.getValue());
        }
        // The WebP fixture: vrm1 with its textures made WebP by cwebp.
        Path tex = Files.createDirectories(dir.resolve("textures"));
        ImageTextures codec = ImageTextures.INSTANCE;
        for (TextureImage img : head.base().textures().values()) {
            Files.write(tex.resolve(img.name() + ".png"), codec.encode(img));
        }
        run(dir, "webp");
        Map<String, byte[]> webp = new LinkedHashMap<>();
        for (TextureImage img : head.base().textures().values()) {
            webp.put(img.name(), Files.readAllBytes(tex.resolve(img.name() + ".webp")));
        }
        Export w = new Export(head, "vrm1");
        w.webp = webp;
        Files.write(dir.resolve("vrm1-webp.glb"), w.glb());
        run(dir, "gltfpack");
        Files.write(done, key.getBytes(StandardCharsets.UTF_8));
        return dir;
    }

    /** SHA-256 of the exports and of the packing script, in hex. */
    private static String fingerprint(Map<String, byte[]> exports) throws IOException {
        try {
            java.security.MessageDigest sha = java.security.MessageDigest.getInstance("SHA-256");
            for (byte[] glb : exports.values()) {
                sha.update(glb);
            }
            sha.update(Files.readAllBytes(Paths.get(PACK_SCRIPT)));
            return java.util.HexFormat.of().formatHex(sha.digest());
        } catch (java.security.NoSuchAlgorithmException e) {
            throw new IllegalStateException(e);
        }
    }

    /** Runs a stage of the committed packing script: cwebp, or gltfpack (npm, pinned). */
    static void run(Path dir, String stage) throws IOException, InterruptedException {
        Path script = Paths.get(PACK_SCRIPT).toAbsolutePath();
        Process p =
                new ProcessBuilder(
                                "bash", script.toString(), stage, dir.toAbsolutePath().toString())
                        .redirectErrorStream(true)
                        .start();
        byte[] out = p.getInputStream().readAllBytes();
        if (!p.waitFor(600, TimeUnit.SECONDS) || p.exitValue() != 0) {
            throw new IOException(
                    "pack.sh failed: " + new String(out, StandardCharsets.UTF_8).trim());
        }
    }

    // --- namings -------------------------------------------------------------------------------

    /** One output target: a weighted sum of the head's targets, optionally on one side or half. */
    static final class Recipe {
        final String name;
        final String[] sources;
        final float[] weights;
        final char region; // 'A' all, 'L' model's left (+x), 'R' right (-x), 'U' upper, 'D' lower

        Recipe(String name, char region, Object... sourceWeights) {
            this.name = name;
            this.region = region;
            int n = sourceWeights.length / 2;
            sources = new String[n];
            weights = new float[n];
            for (int i = 0; i < n; i++) {
                sources[i] = (String) sourceWeights[2 * i];
                weights[i] = ((Number) sourceWeights[2 * i + 1]).floatValue();
            }
        }
    }

    private static List<Recipe> recipes(String naming) {
        List<Recipe> r = new ArrayList<>();
        switch (naming) {
            case "oculus" -> {
                String[][] map = {
                    {"viseme_PP", "viseme3"}, {"viseme_FF", "viseme8"}, {"viseme_TH", "viseme15"},
                    {"viseme_DD", "viseme5"}, {"viseme_kk", "viseme10"}, {"viseme_CH", "viseme4"},
                    {"viseme_SS", "viseme5"}, {"viseme_nn", "viseme11"}, {"viseme_RR", "viseme14"},
                    {"viseme_aa", "viseme2"}, {"viseme_E", "viseme7"}, {"viseme_I", "viseme9"},
                    {"viseme_O", "viseme12"}, {"viseme_U", "viseme13"}
                };
                for (String[] m : map) {
                    r.add(new Recipe(m[0], 'A', m[1], 1));
                }
                r.add(new Recipe("eyeBlinkLeft", 'A', "blinkLeft", 1));
                r.add(new Recipe("eyeBlinkRight", 'A', "blinkRight", 1));
                r.add(new Recipe("mouthSmileLeft", 'L', "joy", 1));
                r.add(new Recipe("mouthSmileRight", 'R', "joy", 1));
                r.add(new Recipe("cheekSquintLeft", 'L', "joy", 0));
                r.add(new Recipe("cheekSquintRight", 'R', "joy", 0));
            }
            case "arkit" -> {
                // The mouth shapes arkit.roles composes visemes from, made of the head's visemes.
                r.add(new Recipe("jawOpen", 'A', "viseme2", 1));
                r.add(new Recipe("mouthClose", 'A', "viseme3", 1));
                r.add(new Recipe("mouthFunnel", 'A', "viseme12", 1));
                r.add(new Recipe("mouthPucker", 'A', "viseme16", 1));
                r.add(new Recipe("mouthRollLower", 'A', "viseme8", 1));
                r.add(new Recipe("mouthRollUpper", 'A', "viseme3", 1));
                for (String side : new String[] {"Left", "Right"}) {
                    char c = side.charAt(0);
                    r.add(new Recipe("mouthStretch" + side, c, "viseme7", 1));
                    r.add(new Recipe("mouthPress" + side, c, "viseme3", 1));
                    r.add(new Recipe("mouthLowerDown" + side, c, "viseme1", 1));
                    r.add(new Recipe("mouthUpperUp" + side, c, "viseme15", 1));
                    r.add(new Recipe("mouthSmile" + side, c, "joy", 1));
                    r.add(new Recipe("cheekSquint" + side, c, "joy", 0));
                    r.add(new Recipe("eyeBlink" + side, 'A', "blink" + side, 1));
                }
            }
            case "vrm0", "vrm1" -> {
                String[][] map = {
                    {"Fcl_MTH_A", "viseme2"},
                    {"Fcl_MTH_I", "viseme9"},
                    {"Fcl_MTH_U", "viseme13"},
                    {"Fcl_MTH_E", "viseme7"},
                    {"Fcl_MTH_O", "viseme12"},
                    {"Fcl_EYE_Close", "blink"},
                    {"Fcl_EYE_Close_L", "blinkLeft"},
                    {"Fcl_EYE_Close_R", "blinkRight"},
                    {"Fcl_ALL_Joy", "joy"},
                    {"Fcl_ALL_Angry", "anger"},
                    {"Fcl_ALL_Sorrow", "sadness"},
                    {"Fcl_ALL_Surprised", "surprise"}
                };
                for (String[] m : map) {
                    r.add(new Recipe(m[0], 'A', m[1], 1));
                }
                r.add(new Recipe("Fcl_ALL_Fun", 'A', "joy", 0.7f));
            }
            default -> throw new IllegalArgumentException(naming);
        }
        return r;
    }

    /** VRM expression -> the target it binds (VRM 0.x group name, VRM 1.0 preset name). */
    private static final String[][] VRM_EXPRESSIONS = {
        {"A", "aa", "Fcl_MTH_A"},
        {"I", "ih", "Fcl_MTH_I"},
        {"U", "ou", "Fcl_MTH_U"},
        {"E", "ee", "Fcl_MTH_E"},
        {"O", "oh", "Fcl_MTH_O"},
        {"Blink", "blink", "Fcl_EYE_Close"},
        {"Blink_L", "blinkLeft", "Fcl_EYE_Close_L"},
        {"Blink_R", "blinkRight", "Fcl_EYE_Close_R"},
        {"Joy", "happy", "Fcl_ALL_Joy"},
        {"Angry", "angry", "Fcl_ALL_Angry"},
        {"Sorrow", "sad", "Fcl_ALL_Sorrow"},
        {"Fun", "relaxed", "Fcl_ALL_Fun"},
        {"Surprised", "surprised", "Fcl_ALL_Surprised"}
    };

    /** Mesh name -> the head's parts in it. */
    private static Map<String, List<String>> meshes(String naming) {
        Map<String, List<String>> m = new LinkedHashMap<>();
        if (naming.equals("oculus")) {
            m.put("Wolf3D_Head", Arrays.asList("skin", "mouth", "eyeSockets"));
            m.put("Wolf3D_Teeth", Arrays.asList("teeth", "tongue"));
            m.put("Wolf3D_Eyes", Arrays.asList("eyes"));
        } else {
            m.put(naming.startsWith("vrm") ? "Face" : "Head", null); // all parts
        }
        return m;
    }

    // --- export --------------------------------------------------------------------------------

    static byte[] export(MorphMesh head, String naming) {
        if (naming.equals("ours")) {
            return GltfWriter.glb(head, ImageTextures.INSTANCE);
        }
        return new Export(head, naming).glb();
    }

    /** Writes one naming's GLB: JSON tree plus one binary buffer. */
    private static final class Export {
        final MorphMesh head;
        final Mesh base;
        final String naming;
        final boolean skinned;
        final ObjectNode root = MAPPER.createObjectNode();
        final ByteArrayOutputStream bin = new ByteArrayOutputStream();
        final ArrayNode views = MAPPER.createArrayNode();
        final ArrayNode accessors = MAPPER.createArrayNode();
        final ArrayNode nodes = MAPPER.createArrayNode();
        final ArrayNode meshes = MAPPER.createArrayNode();
        final float[] bounds;
        final double upperLowerY;

        /** (mesh index, target index) of each output target name, for VRM binds. */
        final Map<String, int[]> targetAt = new LinkedHashMap<>();

        final Map<String, Integer> meshNode = new LinkedHashMap<>();
        int headJoint = -1;
        Map<String, byte[]> webp; // texture name -> WebP bytes, or null for PNG

        Export(MorphMesh head, String naming) {
            this.head = head;
            this.base = head.base();
            this.naming = naming;
            this.skinned = !naming.equals("arkit");
            this.bounds = base.bounds();
            FeaturePoint nose = head.featurePoints().get("9.15");
            float[] p = base.positionsView();
            upperLowerY = nose != null ? p[3 * nose.vertex() + 1] : 0.5 * (bounds[1] + bounds[4]);
        }

        byte[] glb() {
            root.putObject("asset").put("version", "2.0").put("generator", "mobiface fixtures");
            materials();
            ArrayNode sceneNodes = MAPPER.createArrayNode();
            int[] joints = skinned ? skeleton(sceneNodes) : null;
            Map<String, List<String>> groups = meshes(naming);
            List<Integer> headMeshNodes = new ArrayList<>();
            for (Map.Entry<String, List<String>> g : groups.entrySet()) {
                int n = meshNode(g.getKey(), g.getValue(), joints == null ? -1 : 0);
                headMeshNodes.add(n);
                sceneNodes.add(n);
            }
            if (skinned) {
                sceneNodes.add(body(joints));
                skins(joints);
            }
            root.put("scene", 0);
            root.putArray("scenes").addObject().set("nodes", sceneNodes);
            root.set("nodes", nodes);
            root.set("meshes", meshes);
            root.set("accessors", accessors);
            root.set("bufferViews", views);
            if (naming.equals("vrm0")) {
                vrm0();
            } else if (naming.equals("vrm1")) {
                vrm1();
            }
            byte[] b = bin.toByteArray();
            root.putArray("buffers").addObject().put("byteLength", b.length);
            try {
                return GltfWriter.container(MAPPER.writeValueAsBytes(root), b);
            } catch (IOException e) {
                throw new IllegalStateException(e);
            }
        }

        int view(byte[] data, Integer target) {
            while (bin.size() % 4 != 0) {
                bin.write(0);
            }
            ObjectNode v = views.addObject();
            v.put("buffer", 0).put("byteOffset", bin.size()).put("byteLength", data.length);
            if (target != null) {
                v.put("target", target);
            }
            bin.write(data, 0, data.length);
            return views.size() - 1;
        }

        int floats(float[] f, int comps, boolean minMax) {
            ByteBuffer bb = ByteBuffer.allocate(4 * f.length).order(ByteOrder.LITTLE_ENDIAN);
            for (float x : f) {
                bb.putFloat(x);
            }
            ObjectNode a = accessors.addObject();
            a.put("bufferView", view(bb.array(), 34962)).put("componentType", 5126);
            a.put("count", f.length / comps).put("type", comps == 1 ? "SCALAR" : "VEC" + comps);
            if (minMax) {
                ArrayNode mn = a.putArray("min"), mx = a.putArray("max");
                for (int c = 0; c < comps; c++) {
                    float lo = Float.MAX_VALUE, hi = -Float.MAX_VALUE;
                    for (int i = c; i < f.length; i += comps) {
                        lo = Math.min(lo, f[i]);
                        hi = Math.max(hi, f[i]);
                    }
                    mn.add(lo);
                    mx.add(hi);
                }
            }
            return accessors.size() - 1;
        }

        int mat4s(float[] f) {
            int a = floats(f, 16, false);
            ((ObjectNode) accessors.get(a)).put("type", "MAT4");
            ((ObjectNode) views.get(((ObjectNode) accessors.get(a)).get("bufferView").asInt()))
                    .remove("target");
            return a;
        }

        int ints(int[] v, int type, int comps, Integer target) {
            int size = type == 5121 ? 1 : type == 5123 ? 2 : 4;
            ByteBuffer bb = ByteBuffer.allocate(size * v.length).order(ByteOrder.LITTLE_ENDIAN);
            for (int x : v) {
                if (size == 1) {
                    bb.put((byte) x);
                } else if (size == 2) {
                    bb.putShort((short) x);
                } else {
                    bb.putInt(x);
                }
            }
            ObjectNode a = accessors.addObject();
            a.put("bufferView", view(bb.array(), target)).put("componentType", type);
            a.put("count", v.length / comps).put("type", comps == 1 ? "SCALAR" : "VEC" + comps);
            return accessors.size() - 1;
        }

        final Map<String, Integer> materialIndex = new LinkedHashMap<>();

        void materials() {
            ArrayNode mats = root.putArray("materials");
            ArrayNode textures = root.putArray("textures");
            ArrayNode images = root.putArray("images");
            root.putArray("samplers").addObject().put("magFilter", 9729).put("minFilter", 9987);
            Map<String, Integer> imageIndex = new LinkedHashMap<>();
            ImageTextures codec = ImageTextures.INSTANCE;
            for (Material m : base.materials().values()) {
                ObjectNode o = mats.addObject().put("name", m.name());
                ObjectNode pbr = o.putObject("pbrMetallicRoughness");
                ArrayNode f = pbr.putArray("baseColorFactor");
                for (float x : m.diffuse()) {
                    f.add(x);
                }
                pbr.put("metallicFactor", 0).put("roughnessFactor", 0.6);
                if (m.texture() != null && base.textures().containsKey(m.texture())) {
                    Integer ii = imageIndex.get(m.texture());
                    if (ii == null) {
                        TextureImage img = base.textures().get(m.texture());
                        ObjectNode image = images.addObject().put("name", m.texture());
                        ObjectNode texture = textures.addObject().put("sampler", 0);
                        if (webp == null) {
                            image.put("mimeType", "image/png");
                            image.put("bufferView", view(codec.encode(img), null));
                            texture.put("source", images.size() - 1);
                        } else {
                            image.put("mimeType", "image/webp");
                            image.put("bufferView", view(webp.get(m.texture()), null));
                            texture.putObject("extensions")
                                    .putObject("EXT_texture_webp")
                                    .put("source", images.size() - 1);
                            if (imageIndex.isEmpty()) {
                                root.withArray("extensionsUsed").add("EXT_texture_webp");
                                root.withArray("extensionsRequired").add("EXT_texture_webp");
                            }
                        }
                        ii = textures.size() - 1;
                        imageIndex.put(m.texture(), ii);
                    }
                    pbr.putObject("baseColorTexture").put("index", ii);
                }
                // VRoid's eyes are unlit. Not the skin: gltfpack drops the normals of unlit
                // materials and then welds vertices that differed only by normal, which would
                // weld the closed lips together (seen with gltfpack 1.3.0).
                if (naming.startsWith("vrm") && m.name().equals("eye")) {
                    o.putObject("extensions").putObject("KHR_materials_unlit");
                    root.withArray("extensionsUsed").add("KHR_materials_unlit");
                }
                materialIndex.put(m.name(), mats.size() - 1);
            }
        }

        /** Armature > Hips > Spine > Neck > Head (joint names by convention); returns joints. */
        int[] skeleton(ArrayNode sceneNodes) {
            boolean vrm = naming.startsWith("vrm");
            String[] names =
                    vrm
                            ? new String[] {
                                "J_Bip_C_Hips", "J_Bip_C_Spine", "J_Bip_C_Neck", "J_Bip_C_Head"
                            }
                            : new String[] {"Hips", "Spine", "Neck", "Head"};
            double h = bounds[4] - bounds[1];
            double[] y = {
                bounds[1] - 3.0 * h, bounds[1] - 1.8 * h, bounds[1] - 0.3 * h, bounds[1] + 0.25 * h
            };
            int armature = nodes.size();
            nodes.addObject().put("name", "Armature").putArray("children").add(armature + 1);
            sceneNodes.add(armature);
            int[] joints = new int[4];
            double prev = 0;
            for (int i = 0; i < 4; i++) {
                joints[i] = nodes.size();
                ObjectNode n = nodes.addObject().put("name", names[i]);
                ArrayNode t = n.putArray("translation");
                t.add(0).add(y[i] - prev).add(0);
                prev = y[i];
                if (i < 3) {
                    n.putArray("children").add(joints[i] + 1);
                }
            }
            headJoint = joints[3];
            jointY = y;
            return joints;
        }

        double[] jointY;

        void skins(int[] joints) {
            ArrayNode skins = root.putArray("skins");
            // skin 0: the head meshes on the Head joint; skin 1: the body on the spine and hips.
            int[][] sets = {joints, {joints[0], joints[1]}};
            for (int[] set : sets) {
                float[] ibm = new float[16 * set.length];
                for (int j = 0; j < set.length; j++) {
                    int k = Arrays.binarySearch(joints, set[j]);
                    ibm[16 * j] = ibm[16 * j + 5] = ibm[16 * j + 10] = ibm[16 * j + 15] = 1;
                    ibm[16 * j + 13] = (float) -jointY[k];
                }
                ObjectNode s = skins.addObject();
                s.put("inverseBindMatrices", mat4s(ibm)).put("skeleton", joints[0]);
                ArrayNode js = s.putArray("joints");
                for (int j : set) {
                    js.add(j);
                }
            }
        }

        /** A node with a mesh of the given parts (null: all), skinned to joint 3 of skin 0. */
        int meshNode(String name, List<String> partNames, int skin) {
            List<MeshPart> parts = new ArrayList<>();
            TreeSet<Integer> used = new TreeSet<>();
            for (MeshPart p : base.parts()) {
                if (partNames == null || partNames.contains(p.name())) {
                    parts.add(p);
                    for (int i : p.indices()) {
                        used.add(i);
                    }
                }
            }
            int n = used.size();
            int[] remap = new int[base.vertexCount()];
            Arrays.fill(remap, -1);
            int[] old = new int[n];
            int k = 0;
            for (int v : used) {
                remap[v] = k;
                old[k++] = v;
            }
            float[] p = base.positionsView(), nn = base.normalsView(), t = base.texCoordsView();
            float[] pos = new float[3 * n], nor = new float[3 * n], uv = new float[2 * n];
            for (int i = 0; i < n; i++) {
                System.arraycopy(p, 3 * old[i], pos, 3 * i, 3);
                System.arraycopy(nn, 3 * old[i], nor, 3 * i, 3);
                uv[2 * i] = t[2 * old[i]];
                uv[2 * i + 1] = 1 - t[2 * old[i] + 1]; // glTF v runs down
            }
            ObjectNode attrs = MAPPER.createObjectNode();
            attrs.put("POSITION", floats(pos, 3, true));
            attrs.put("NORMAL", floats(nor, 3, false));
            attrs.put("TEXCOORD_0", floats(uv, 2, false));
            if (skin >= 0) {
                int[] j = new int[4 * n];
                float[] w = new float[4 * n];
                for (int i = 0; i < n; i++) {
                    j[4 * i] = 3; // the Head joint of skin 0
                    w[4 * i] = 1;
                }
                attrs.put("JOINTS_0", ints(j, 5121, 4, 34962));
                attrs.put("WEIGHTS_0", floats(w, 4, false));
            }
            ArrayNode targetNames = MAPPER.createArrayNode();
            ArrayNode targets = MAPPER.createArrayNode();
            for (Recipe r : recipes(naming)) {
                float[] dp = new float[3 * n], dn = new float[3 * n];
                boolean moves = composite(r, remap, dp, dn);
                if (!moves && r.weights[0] != 0) {
                    continue; // this mesh's vertices do not take part
                }
                if (!moves && partNames != null && !partNames.contains("skin")) {
                    continue;
                }
                ObjectNode tg = targets.addObject();
                tg.put("POSITION", floats(dp, 3, true));
                tg.put("NORMAL", floats(dn, 3, false));
                targetAt.put(r.name, new int[] {meshes.size(), targetNames.size()});
                targetNames.add(r.name);
            }
            ObjectNode mesh = meshes.addObject().put("name", name);
            ArrayNode prims = mesh.putArray("primitives");
            for (MeshPart part : parts) {
                int[] idx = part.indices().clone();
                for (int i = 0; i < idx.length; i++) {
                    idx[i] = remap[idx[i]];
                }
                ObjectNode prim = prims.addObject();
                prim.set("attributes", attrs);
                prim.put("indices", ints(idx, n <= 65535 ? 5123 : 5125, 1, 34963));
                prim.put("material", materialIndex.get(part.material()));
                if (targets.size() > 0) {
                    prim.set("targets", targets);
                }
            }
            if (targets.size() > 0) {
                mesh.putObject("extras").set("targetNames", targetNames);
                ArrayNode w = mesh.putArray("weights");
                for (int i = 0; i < targets.size(); i++) {
                    w.add(0);
                }
            }
            ObjectNode node = nodes.addObject().put("name", name).put("mesh", meshes.size() - 1);
            if (skin >= 0) {
                node.put("skin", skin);
            }
            meshNode.put(name, nodes.size() - 1);
            return nodes.size() - 1;
        }

        /** Fills the recipe's deltas for the mesh's vertices; true if any vertex moves. */
        boolean composite(Recipe r, int[] remap, float[] dp, float[] dn) {
            boolean moves = false;
            float[] p = base.positionsView();
            float half = 0.02f * (bounds[3] - bounds[0]); // a soft seam at the midline
            for (int s = 0; s < r.sources.length; s++) {
                MorphTarget t = head.target(r.sources[s]);
                if (t == null) {
                    throw new IllegalStateException("the default head has no " + r.sources[s]);
                }
                int[] v = t.verticesView();
                float[] tp = t.positionDeltasView(), tn = t.normalDeltasView();
                for (int i = 0; i < v.length; i++) {
                    int m = remap[v[i]];
                    if (m < 0) {
                        continue;
                    }
                    float x = p[3 * v[i]], y = p[3 * v[i] + 1];
                    float mask =
                            switch (r.region) {
                                case 'L' -> clamp(0.5f + x / (2 * half));
                                case 'R' -> clamp(0.5f - x / (2 * half));
                                case 'U' -> y >= upperLowerY ? 1 : 0;
                                case 'D' -> y < upperLowerY ? 1 : 0;
                                default -> 1;
                            };
                    float w = r.weights[s] * mask;
                    if (w == 0) {
                        continue;
                    }
                    for (int c = 0; c < 3; c++) {
                        dp[3 * m + c] += w * tp[3 * i + c];
                        dn[3 * m + c] += w * tn[3 * i + c];
                    }
                    moves = true;
                }
            }
            return moves;
        }

        static float clamp(float f) {
            return Math.max(0, Math.min(1, f));
        }

        /** A box from the hips to the neck, well below and wider than the head. */
        int body(int[] joints) {
            double h = bounds[4] - bounds[1];
            double cx = 0.5 * (bounds[0] + bounds[3]);
            double cz = 0.5 * (bounds[2] + bounds[5]);
            double w = 1.6 * (bounds[3] - bounds[0]);
            double y0 = bounds[1] - 3.2 * h, y1 = bounds[1] - 0.1 * h;
            float[] pos = new float[24 * 3];
            float[] nor = new float[24 * 3];
            int[] idx = new int[36];
            int[][] faces = {{0, 1, 0}, {0, -1, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 0, 1}, {0, 0, -1}};
            for (int f = 0; f < 6; f++) {
                int[] nrm = faces[f];
                int ax = nrm[0] != 0 ? 0 : nrm[1] != 0 ? 1 : 2;
                int u = (ax + 1) % 3, v = (ax + 2) % 3;
                for (int c = 0; c < 4; c++) {
                    double[] q = new double[3];
                    int s = nrm[ax];
                    q[ax] = s;
                    q[u] = (c == 1 || c == 2) ? 1 : -1;
                    q[v] = (c >= 2) ? 1 : -1;
                    int vi = 4 * f + c;
                    pos[3 * vi] = (float) (cx + 0.5 * w * q[0]);
                    pos[3 * vi + 1] = (float) (0.5 * (y0 + y1) + 0.5 * (y1 - y0) * q[1]);
                    pos[3 * vi + 2] = (float) (cz + 0.35 * w * q[2]);
                    nor[3 * vi + ax] = s;
                }
                int b = 4 * f;
                boolean flip = nrm[ax] < 0;
                int[] tri =
                        flip
                                ? new int[] {b, b + 2, b + 1, b, b + 3, b + 2}
                                : new int[] {b, b + 1, b + 2, b, b + 2, b + 3};
                System.arraycopy(tri, 0, idx, 6 * f, 6);
            }
            ObjectNode attrs = MAPPER.createObjectNode();
            attrs.put("POSITION", floats(pos, 3, true));
            attrs.put("NORMAL", floats(nor, 3, false));
            int[] j = new int[4 * 24];
            float[] wt = new float[4 * 24];
            for (int i = 0; i < 24; i++) {
                j[4 * i] = 1;
                wt[4 * i] = 1;
            }
            attrs.put("JOINTS_0", ints(j, 5121, 4, 34962));
            attrs.put("WEIGHTS_0", floats(wt, 4, false));
            ObjectNode mat = root.withArray("materials").addObject().put("name", "body");
            mat.putObject("pbrMetallicRoughness")
                    .putArray("baseColorFactor")
                    .add(0.2)
                    .add(0.3)
                    .add(0.6)
                    .add(1);
            ObjectNode mesh =
                    meshes.addObject()
                            .put("name", naming.startsWith("vrm") ? "Body" : "Wolf3D_Body");
            ObjectNode prim = mesh.putArray("primitives").addObject();
            prim.set("attributes", attrs);
            prim.put("indices", ints(idx, 5123, 1, 34963));
            prim.put("material", root.withArray("materials").size() - 1);
            nodes.addObject()
                    .put("name", mesh.get("name").asText())
                    .put("mesh", meshes.size() - 1)
                    .put("skin", 1);
            return nodes.size() - 1;
        }

        void vrm0() {
            root.withArray("extensionsUsed").add("VRM");
            ObjectNode vrm = root.putObject("extensions").putObject("VRM");
            vrm.put("specVersion", "0.0");
            ArrayNode bones = vrm.putObject("humanoid").putArray("humanBones");
            bones.addObject().put("bone", "head").put("node", headJoint);
            ArrayNode groups = vrm.putObject("blendShapeMaster").putArray("blendShapeGroups");
            for (String[] e : VRM_EXPRESSIONS) {
                int[] at = targetAt.get(e[2]);
                ObjectNode g =
                        groups.addObject().put("name", e[0]).put("presetName", e[0].toLowerCase());
                g.putArray("binds")
                        .addObject()
                        .put("mesh", at[0])
                        .put("index", at[1])
                        .put("weight", 100);
            }
        }

        void vrm1() {
            root.withArray("extensionsUsed").add("VRMC_vrm");
            ObjectNode vrm = root.putObject("extensions").putObject("VRMC_vrm");
            vrm.put("specVersion", "1.0");
            vrm.putObject("humanoid")
                    .putObject("humanBones")
                    .putObject("head")
                    .put("node", headJoint);
            ObjectNode preset = vrm.putObject("expressions").putObject("preset");
            int faceNode = meshNode.get("Face");
            for (String[] e : VRM_EXPRESSIONS) {
                int[] at = targetAt.get(e[2]);
                preset.putObject(e[1])
                        .putArray("morphTargetBinds")
                        .addObject()
                        .put("node", faceNode)
                        .put("index", at[1])
                        .put("weight", 1.0);
            }
        }
    }
}
