package org.mobiface.export.gltf;

import com.fasterxml.jackson.core.JacksonException;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.StreamReadConstraints;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.format.ModelFolder;
import org.mobiface.core.format.ModelLimits;
import org.mobiface.core.format.TextureCodec;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.TextureImage;
import org.mobiface.core.mesh.VertexNormals;

/**
 * Reads glTF 2.0 ({@code .gltf} JSON or {@code .glb} binary) into one {@link MorphMesh}: every
 * triangle primitive of every mesh the default scene instantiates, with the node transforms applied
 * to positions and normals, becomes a {@link MeshPart} over one shared vertex array. Primitives
 * that share their vertex accessors (as {@link GltfWriter} writes them) share vertices. Morph
 * targets are named by {@code mesh.extras.targetNames} and merged by name across meshes; feature
 * points come from {@code mesh.extras.mobifaceFeaturePoints}.
 *
 * <p>Limits, stated plainly: a skinned mesh is shown in its bind pose (its vertices as stored,
 * skins and animations ignored); only TEXCOORD_0 and the base colour of pbrMetallicRoughness are
 * used; points and lines are skipped with a warning; Draco/meshopt compression is refused.
 *
 * <p>Every offset, count and index is checked against the bytes that exist; a problem throws {@link
 * InvalidInputException} naming the byte offset (GLB structure) or JSON pointer. Stateless and
 * thread-safe.
 */
public final class GltfReader {
    /** Resolves a URI relative to the glTF file to its bytes; null if there is no such file. */
    public interface Resolver {
        byte[] read(String uri) throws IOException;
    }

    private static final int GLB_MAGIC = 0x46546C67; // "glTF"
    private static final int CHUNK_JSON = 0x4E4F534A;
    private static final int CHUNK_BIN = 0x004E4942;

    private static final Set<String> SUPPORTED_REQUIRED =
            new HashSet<>(
                    Arrays.asList(
                            "KHR_mesh_quantization",
                            "KHR_materials_unlit",
                            "KHR_texture_transform",
                            GltfMeshopt.NAME,
                            "EXT_texture_webp"));

    private static final ObjectMapper MAPPER =
            new ObjectMapper(
                            JsonFactory.builder()
                                    .streamReadConstraints(
                                            StreamReadConstraints.builder()
                                                    .maxNestingDepth(128)
                                                    .maxStringLength(Integer.MAX_VALUE / 2)
                                                    .build())
                                    .build())
                    .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS);

    private GltfReader() {}

    /** Reads a {@code .gltf} or {@code .glb} file; external buffers and images beside it. */
    public static MorphMesh read(Path file, TextureCodec codec, List<String> warnings)
            throws IOException {
        byte[] data;
        try (InputStream in = Files.newInputStream(file)) {
            data = ModelFolder.readBounded(in, file.toString());
        }
        Path dir = file.toAbsolutePath().normalize().getParent();
        return read(
                data, file.getFileName().toString(), uri -> external(dir, uri), codec, warnings);
    }

    /**
     * Reads glTF from bytes (JSON or GLB, told apart by the GLB magic).
     *
     * @param resolver finds external files, or null to allow only embedded data
     * @param codec decodes images; null reads no textures (with a warning)
     */
    public static MorphMesh read(
            byte[] data,
            String source,
            Resolver resolver,
            TextureCodec codec,
            List<String> warnings)
            throws IOException {
        byte[] jsonBytes = data;
        int jsonStart = 0;
        int jsonLength = data.length;
        byte[] bin = null;
        boolean glb = data.length >= 4 && le(data, 0) == GLB_MAGIC;
        if (glb) {
            if (data.length < 20) {
                throw InvalidInputException.inField(
                        source, "byte " + data.length, "truncated GLB header");
            }
            if (le(data, 4) != 2) {
                throw InvalidInputException.inField(
                        source, "byte 4", "GLB version " + le(data, 4) + ", expected 2");
            }
            long total = le(data, 8) & 0xFFFFFFFFL;
            if (total > data.length || total < 20) {
                throw InvalidInputException.inField(
                        source,
                        "byte 8",
                        "GLB header says " + total + " bytes but the file has " + data.length);
            }
            int pos = 12;
            int chunk = 0;
            while (pos < total) {
                if (pos + 8 > total) {
                    throw InvalidInputException.inField(
                            source, "byte " + pos, "truncated GLB chunk header");
                }
                long len = le(data, pos) & 0xFFFFFFFFL;
                int type = le(data, pos + 4);
                if (pos + 8 + len > total) {
                    throw InvalidInputException.inField(
                            source,
                            "byte " + pos,
                            "GLB chunk of " + len + " bytes runs past the end at " + total);
                }
                if (chunk == 0) {
                    if (type != CHUNK_JSON) {
                        throw InvalidInputException.inField(
                                source, "byte " + (pos + 4), "first GLB chunk must be JSON");
                    }
                    jsonStart = pos + 8;
                    jsonLength = (int) len;
                } else if (type == CHUNK_BIN && bin == null) {
                    bin = Arrays.copyOfRange(data, pos + 8, (int) (pos + 8 + len));
                }
                chunk++;
                pos += 8 + (int) len;
            }
        }
        // glTF's JSON is UTF-8 (the specification requires it; a GLB's JSON chunk too). Decoding
        // it here, strictly, keeps Jackson from guessing UTF-16/32 from the first bytes, whose
        // failures are CharConversionExceptions (I/O errors), not JSON errors with a place.
        String json = utf8(jsonBytes, jsonStart, jsonLength, source, glb);
        JsonNode root;
        try {
            root = MAPPER.readTree(json);
        } catch (JacksonException e) {
            JsonLocation loc = e.getLocation();
            String reason = "bad JSON: " + firstLine(e.getOriginalMessage());
            if (glb) {
                // A character offset in the chunk: the byte offset for ASCII JSON, as glTF's is.
                long off = loc == null ? -1 : loc.getCharOffset();
                throw InvalidInputException.inField(
                                source, "byte " + (off < 0 ? jsonStart : jsonStart + off), reason)
                        .withCause(e);
            }
            throw InvalidInputException.at(
                            source,
                            loc == null ? 1 : Math.max(1, loc.getLineNr()),
                            loc == null ? -1 : loc.getColumnNr(),
                            reason)
                    .withCause(e);
        }
        if (root == null || !root.isObject()) {
            throw InvalidInputException.of(source, "not a glTF file (the JSON is no object)");
        }
        return new Build(
                        source,
                        root,
                        new GltfAccessors(source, new GltfJson(source), root, bin, resolver),
                        codec,
                        warnings)
                .run();
    }

    private static int le(byte[] b, int at) {
        return ByteBuffer.wrap(b, at, 4).order(ByteOrder.LITTLE_ENDIAN).getInt();
    }

    /** Strict UTF-8 (a leading byte-order mark dropped), or one line naming the first bad byte. */
    private static String utf8(byte[] data, int start, int length, String source, boolean glb) {
        CharsetDecoder decoder =
                StandardCharsets.UTF_8
                        .newDecoder()
                        .onMalformedInput(CodingErrorAction.REPORT)
                        .onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer in = ByteBuffer.wrap(data, start, length);
        try {
            String text = decoder.decode(in).toString();
            return text.startsWith("\uFEFF") ? text.substring(1) : text;
        } catch (CharacterCodingException e) {
            throw InvalidInputException.inField(
                            source,
                            "byte " + (glb ? in.position() : in.position() - start),
                            "the JSON is not UTF-8 text")
                    .withCause(e);
        }
    }

    static String firstLine(String s) {
        if (s == null) {
            return "";
        }
        int nl = s.indexOf('\n');
        return clip(nl < 0 ? s : s.substring(0, nl));
    }

    static String clip(String s) {
        return s.length() > 80 ? s.substring(0, 80) + "..." : s;
    }

    /** A relative file URI resolved inside {@code dir}; null if absent or reaching outside it. */
    private static byte[] external(Path dir, String uri) throws IOException {
        if (dir == null || uri.indexOf(':') >= 0 || uri.startsWith("/") || uri.startsWith("\\")) {
            return null;
        }
        Path p;
        try {
            p = dir.resolve(percentDecode(uri)).normalize();
        } catch (RuntimeException e) {
            return null; // InvalidPathException: no file can have that name
        }
        if (!p.startsWith(dir) || !Files.isRegularFile(p)) {
            return null;
        }
        try (InputStream in = Files.newInputStream(p)) {
            return ModelFolder.readBounded(in, p.toString());
        }
    }

    private static String percentDecode(String s) {
        if (s.indexOf('%') < 0) {
            return s;
        }
        java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream();
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c == '%' && i + 2 < s.length()) {
                int h = Character.digit(s.charAt(i + 1), 16),
                        l = Character.digit(s.charAt(i + 2), 16);
                if (h >= 0 && l >= 0) {
                    out.write(h * 16 + l);
                    i += 2;
                    continue;
                }
            }
            byte[] b = String.valueOf(c).getBytes(java.nio.charset.StandardCharsets.UTF_8);
            out.write(b, 0, b.length);
        }
        return new String(out.toByteArray(), java.nio.charset.StandardCharsets.UTF_8);
    }

    /** The state of one read. */
    private static final class Build {
        final String source;
        final JsonNode root;
        final GltfAccessors acc;
        final GltfJson json;
        final TextureCodec codec;
        final List<String> warnings;

        float[] positions = new float[3 * 256];
        float[] normals = new float[3 * 256];
        float[] uvs = new float[2 * 256];
        boolean[] needsNormals = new boolean[256];
        int vertexCount;
        long triangleCount;

        final List<MeshPart> parts = new ArrayList<>();
        final Map<String, Integer> blocks = new LinkedHashMap<>();
        final List<Block> blockList = new ArrayList<>();
        final Map<Integer, Integer> meshFirstBlock = new LinkedHashMap<>();
        final Map<Integer, String> materialNames = new LinkedHashMap<>();
        final Map<String, Material> materials = new LinkedHashMap<>();
        final Map<Integer, String> imageNames = new LinkedHashMap<>();
        final Map<String, TextureImage> textures = new LinkedHashMap<>();
        final Map<String, GltfTextureTransform> uvTransforms = new LinkedHashMap<>();
        Transform[] world = new Transform[0]; // per node the scene reached
        VrmExpressions vrm;
        Set<Integer> headNodes = new HashSet<>(); // the head joint and the joints under it
        final float[] head = { // bounds of the vertices skinned to the head
            Float.MAX_VALUE, Float.MAX_VALUE, Float.MAX_VALUE,
            -Float.MAX_VALUE, -Float.MAX_VALUE, -Float.MAX_VALUE
        };

        Build(
                String source,
                JsonNode root,
                GltfAccessors acc,
                TextureCodec codec,
                List<String> warnings) {
            this.source = source;
            this.root = root;
            this.acc = acc;
            this.json = new GltfJson(source);
            this.codec = codec;
            this.warnings = warnings;
        }

        /** A run of vertices from one set of attribute accessors under one transform. */
        static final class Block {
            int base;
            int count;
            int mesh;
            Transform transform;
            JsonNode targets;
            String targetsPtr;
            List<String> targetNames;
            String meshPtr;
        }

        MorphMesh run() throws IOException {
            checkAsset();
            JsonNode mats = json.array(root, "materials", "");
            for (int i = 0; mats != null && i < mats.size(); i++) {
                if (i >= ModelLimits.MAX_PARTS) {
                    throw json.error(
                            "/materials", "more than " + ModelLimits.MAX_PARTS + " materials");
                }
                material(i, "/materials");
            }
            vrm = VrmExpressions.read(json, root);
            List<Object[]> instances = instances();
            int headNode = vrm.headNode >= 0 ? vrm.headNode : GltfSkins.headByName(root);
            if (headNode >= 0) {
                headNodes = GltfSkins.subtree(json, root, headNode);
            }
            for (Object[] inst : instances) {
                addMesh(
                        (Integer) inst[0],
                        (Transform) inst[1],
                        (String) inst[2],
                        (Integer) inst[3]);
            }
            if (parts.isEmpty()) {
                throw InvalidInputException.of(
                        source,
                        "no triangles to show (no mesh with a triangle primitive in the scene)");
            }
            float[] pos = Arrays.copyOf(positions, 3 * vertexCount);
            float[] nor = Arrays.copyOf(normals, 3 * vertexCount);
            float[] uv = Arrays.copyOf(uvs, 2 * vertexCount);
            boolean any = false;
            for (int i = 0; i < vertexCount; i++) {
                any |= needsNormals[i];
            }
            if (any) {
                float[] computed = VertexNormals.compute(pos, parts);
                for (int i = 0; i < vertexCount; i++) {
                    if (needsNormals[i]) {
                        System.arraycopy(computed, 3 * i, nor, 3 * i, 3);
                    }
                }
            }
            if (!materials.containsKey("default") && materialNames.containsValue("default")) {
                materials.put("default", plain("default"));
            }
            Mesh base =
                    new Mesh(
                            pos,
                            nor,
                            uv,
                            parts,
                            new ArrayList<>(materials.values()),
                            new ArrayList<>(textures.values()));
            List<MorphTarget> targets =
                    targets(pos, nor, MorphTarget.positionEpsilon(base.boundsDiagonal()));
            MorphMesh model = new MorphMesh(base, targets, featurePoints());
            return head[0] <= head[3] ? model.withHeadBounds(head) : model;
        }

        void checkAsset() {
            JsonNode asset = json.object(root, "asset", "");
            if (asset == null) {
                throw json.error("/asset", "required (is this a glTF file?)");
            }
            String v = json.string(asset, "version", "/asset");
            if (v == null || !v.startsWith("2.")) {
                throw json.error(
                        "/asset/version",
                        "glTF " + (v == null ? "without version" : clip(v)) + ", expected 2.x");
            }
            JsonNode req = json.array(root, "extensionsRequired", "");
            if (req != null) {
                for (int i = 0; i < req.size(); i++) {
                    String e = req.get(i).asText();
                    if (!SUPPORTED_REQUIRED.contains(e)) {
                        throw json.error(
                                "/extensionsRequired/" + i,
                                "extension " + clip(e) + " is not supported");
                    }
                }
            }
        }

        /** (mesh index, world transform, node pointer) for each mesh the scene shows. */
        List<Object[]> instances() throws IOException {
            List<Object[]> out = new ArrayList<>();
            JsonNode nodes = json.array(root, "nodes", "");
            JsonNode scenes = json.array(root, "scenes", "");
            int nodeCount = nodes == null ? 0 : nodes.size();
            if (nodeCount > 1_000_000) {
                throw json.error("/nodes", "more than 1000000 nodes");
            }
            List<Integer> roots = new ArrayList<>();
            if (scenes != null && scenes.size() > 0) {
                int s = json.index(root, "scene", "", 0);
                JsonNode scene = json.element(root, "scenes", s, "/scene");
                JsonNode list = json.array(scene, "nodes", "/scenes/" + s);
                if (list != null) {
                    for (int i = 0; i < list.size(); i++) {
                        roots.add(
                                (int)
                                        json.integerValue(
                                                list.get(i),
                                                "/scenes/" + s + "/nodes/" + i,
                                                0,
                                                nodeCount - 1L));
                    }
                }
            } else if (nodeCount > 0) {
                boolean[] child = new boolean[nodeCount];
                for (int n = 0; n < nodeCount; n++) {
                    JsonNode c = json.array(nodes.get(n), "children", "/nodes/" + n);
                    for (int i = 0; c != null && i < c.size(); i++) {
                        child[
                                        (int)
                                                json.integerValue(
                                                        c.get(i),
                                                        "/nodes/" + n + "/children/" + i,
                                                        0,
                                                        nodeCount - 1L)] =
                                true;
                    }
                }
                for (int n = 0; n < nodeCount; n++) {
                    if (!child[n]) {
                        roots.add(n);
                    }
                }
            } else {
                JsonNode meshes = json.array(root, "meshes", "");
                for (int m = 0; meshes != null && m < meshes.size(); m++) {
                    out.add(new Object[] {m, Transform.IDENTITY, "/meshes/" + m, -1});
                }
                return out;
            }
            boolean[] seen = new boolean[nodeCount];
            world = new Transform[nodeCount];
            for (int r : roots) {
                visit(r, Transform.IDENTITY, 0, seen, out);
            }
            // Skinned meshes: the bind pose, once every joint's world transform is known.
            Map<Integer, Transform> bind = new LinkedHashMap<>();
            List<Object[]> kept = new ArrayList<>();
            for (Object[] inst : out) {
                int skin = (Integer) inst[3];
                if (skin >= 0) {
                    if (!bind.containsKey(skin)) {
                        Transform b = GltfSkins.bindTransform(json, root, acc, skin, world);
                        if (b == null) {
                            warnings.add(
                                    source
                                            + ": /skins/"
                                            + skin
                                            + ": the joints are not in one bind pose; the mesh is"
                                            + " drawn as stored");
                            b = Transform.IDENTITY;
                        }
                        bind.put(skin, b);
                    }
                    Transform use = bind.get(skin);
                    if (!use.isFinite() || Math.abs(use.determinant()) < 1e-30) {
                        warnings.add(
                                source
                                        + ": "
                                        + inst[2]
                                        + ": degenerate skin transform (zero scale); mesh skipped");
                        continue;
                    }
                    inst[1] = use;
                }
                kept.add(inst);
            }
            return kept;
        }

        void visit(int n, Transform parent, int depth, boolean[] seen, List<Object[]> out)
                throws IOException {
            String ptr = "/nodes/" + n;
            if (seen[n]) {
                throw json.error(
                        ptr,
                        "reached twice: the node graph has a cycle or a node with two parents");
            }
            if (depth > 256) {
                throw json.error(ptr, "nodes nested more than 256 deep");
            }
            seen[n] = true;
            JsonNode node = json.element(root, "nodes", n, ptr);
            Transform local;
            double[] matrix = json.numbers(node, "matrix", ptr, 16);
            if (matrix != null) {
                local = new Transform(matrix);
            } else {
                double[] t = json.numbers(node, "translation", ptr, 3);
                double[] q = json.numbers(node, "rotation", ptr, 4);
                double[] s = json.numbers(node, "scale", ptr, 3);
                if (q != null) {
                    double len = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
                    if (len < 1e-12) {
                        throw json.error(ptr + "/rotation", "a zero quaternion is no rotation");
                    }
                    for (int i = 0; i < 4; i++) {
                        q[i] /= len;
                    }
                }
                local =
                        t == null && q == null && s == null
                                ? Transform.IDENTITY
                                : Transform.trs(
                                        t == null ? new double[3] : t,
                                        q == null ? new double[] {0, 0, 0, 1} : q,
                                        s == null ? new double[] {1, 1, 1} : s);
            }
            Transform world =
                    local.isIdentity() ? parent : parent.isIdentity() ? local : parent.times(local);
            this.world[n] = world;
            if (node.get("mesh") != null) {
                int mesh = json.index(node, "mesh", ptr);
                // A skinned mesh: the node's transform does not apply to it (glTF 2.0, "Skins");
                // its bind pose comes from the joints once all are known (GltfSkins).
                int skin = node.get("skin") != null ? json.index(node, "skin", ptr) : -1;
                if (skin >= 0) {
                    json.element(root, "skins", skin, ptr + "/skin");
                    out.add(new Object[] {mesh, null, ptr, skin});
                } else if (!world.isFinite() || Math.abs(world.determinant()) < 1e-30) {
                    warnings.add(
                            source
                                    + ": "
                                    + ptr
                                    + ": degenerate transform (zero scale); mesh skipped");
                } else {
                    out.add(new Object[] {mesh, world, ptr, -1});
                }
            }
            JsonNode children = json.array(node, "children", ptr);
            for (int i = 0; children != null && i < children.size(); i++) {
                int c =
                        (int)
                                json.integerValue(
                                        children.get(i),
                                        ptr + "/children/" + i,
                                        0,
                                        seen.length - 1L);
                visit(c, world, depth + 1, seen, out);
            }
        }

        void addMesh(int meshIndex, Transform t, String instanceKey, int skin) throws IOException {
            String mptr = "/meshes/" + meshIndex;
            JsonNode mesh = json.element(root, "meshes", meshIndex, mptr);
            JsonNode prims = json.array(mesh, "primitives", mptr);
            if (prims == null || prims.size() == 0) {
                throw json.error(mptr + "/primitives", "a mesh needs at least one primitive");
            }
            String meshName = json.string(mesh, "name", mptr);
            if (meshName == null) {
                meshName = "mesh" + meshIndex;
            }
            List<String> names = targetNames(mesh, mptr);
            for (int p = 0; p < prims.size(); p++) {
                String pptr = mptr + "/primitives/" + p;
                JsonNode prim = prims.get(p);
                if (!prim.isObject()) {
                    throw json.error(pptr, "expected an object");
                }
                int mode = (int) json.integer(prim, "mode", pptr, 0, 6, 4);
                if (mode < 4) {
                    warnings.add(
                            source
                                    + ": "
                                    + pptr
                                    + ": points or lines skipped (only triangles are drawn)");
                    continue;
                }
                JsonNode attrs = json.object(prim, "attributes", pptr);
                if (attrs == null || attrs.get("POSITION") == null) {
                    throw json.error(pptr + "/attributes/POSITION", "required");
                }
                if (parts.size() >= ModelLimits.MAX_PARTS) {
                    throw json.error(pptr, "more than " + ModelLimits.MAX_PARTS + " primitives");
                }
                JsonNode targets = json.array(prim, "targets", pptr);
                String material = material(prim, pptr);
                GltfTextureTransform uvt = uvTransforms.get(material);
                String key =
                        instanceKey
                                + "|"
                                + attrs.get("POSITION")
                                + "|"
                                + attrs.get("NORMAL")
                                + "|"
                                + attrs.get("TEXCOORD_0")
                                + "|"
                                + (targets == null ? "" : targets.toString())
                                + "|"
                                + (uvt == null ? "" : uvt.key());
                Integer bi = blocks.get(key);
                if (bi == null) {
                    bi = addBlock(attrs, pptr, t, targets, names, mptr, uvt);
                    blockList.get(bi).mesh = meshIndex;
                    if (skin >= 0 && !headNodes.isEmpty()) {
                        addHead(blockList.get(bi), attrs, pptr + "/attributes", skin);
                    }
                    blocks.put(key, bi);
                }
                if (!meshFirstBlock.containsKey(meshIndex)) {
                    meshFirstBlock.put(meshIndex, bi);
                }
                Block b = blockList.get(bi);
                int[] idx;
                if (prim.get("indices") != null) {
                    idx =
                            acc.indices(
                                    json.index(prim, "indices", pptr), pptr + "/indices", b.count);
                } else {
                    idx = new int[b.count];
                    for (int i = 0; i < idx.length; i++) {
                        idx[i] = i;
                    }
                }
                int[] tri = triangles(idx, mode, pptr);
                boolean mirror = t.determinant() < 0;
                for (int i = 0; i < tri.length; i += 3) {
                    tri[i] += b.base;
                    tri[i + 1] += b.base;
                    tri[i + 2] += b.base;
                    if (mirror) {
                        int s = tri[i + 1];
                        tri[i + 1] = tri[i + 2];
                        tri[i + 2] = s;
                    }
                }
                triangleCount += tri.length / 3;
                if (triangleCount > ModelLimits.MAX_TRIANGLES) {
                    throw json.error(
                            pptr,
                            "more than " + ModelLimits.MAX_TRIANGLES + " triangles in the scene");
                }
                JsonNode extras = json.object(prim, "extras", pptr);
                String partName =
                        extras == null ? null : json.string(extras, "name", pptr + "/extras");
                if (partName == null) {
                    partName = prims.size() == 1 ? meshName : meshName + "_" + p;
                }
                parts.add(new MeshPart(partName, material, tri));
            }
        }

        List<String> targetNames(JsonNode mesh, String mptr) {
            JsonNode extras = json.object(mesh, "extras", mptr);
            JsonNode names =
                    extras == null ? null : json.array(extras, "targetNames", mptr + "/extras");
            if (names == null) {
                return null;
            }
            List<String> out = new ArrayList<>();
            for (int i = 0; i < names.size(); i++) {
                if (!names.get(i).isTextual() || names.get(i).textValue().isEmpty()) {
                    throw json.error(
                            mptr + "/extras/targetNames/" + i, "expected a non-empty string");
                }
                out.add(names.get(i).textValue());
            }
            return out;
        }

        int addBlock(
                JsonNode attrs,
                String pptr,
                Transform t,
                JsonNode targets,
                List<String> names,
                String mptr,
                GltfTextureTransform uvTransform)
                throws IOException {
            String aptr = pptr + "/attributes";
            long room = ModelLimits.MAX_VERTICES - (long) vertexCount;
            if (room < 1) {
                throw json.error(
                        aptr + "/POSITION",
                        "more than " + ModelLimits.MAX_VERTICES + " vertices in the scene");
            }
            int pa = json.index(attrs, "POSITION", aptr);
            int n = acc.count(pa, aptr + "/POSITION", room);
            float[] p = acc.floats(pa, aptr + "/POSITION", 3, n);
            float[] nn = null;
            if (attrs.get("NORMAL") != null) {
                int na = json.index(attrs, "NORMAL", aptr);
                nn = sameCount(na, aptr + "/NORMAL", n, 3);
            }
            float[] uv = null;
            if (attrs.get("TEXCOORD_0") != null) {
                int ta = json.index(attrs, "TEXCOORD_0", aptr);
                uv = sameCount(ta, aptr + "/TEXCOORD_0", n, 2);
                if (uvTransform != null) {
                    uvTransform.apply(uv);
                }
            }
            if (!t.isIdentity()) {
                t.points(p);
                if (nn != null) {
                    t.normals(nn);
                }
                requireFinite(p, aptr + "/POSITION");
            }
            if (nn != null) {
                VertexNormals.normalise(nn);
            }
            grow(n);
            int base = vertexCount;
            System.arraycopy(p, 0, positions, 3 * base, 3 * n);
            if (nn != null) {
                System.arraycopy(nn, 0, normals, 3 * base, 3 * n);
            } else {
                Arrays.fill(needsNormals, base, base + n, true);
            }
            if (uv != null) {
                for (int i = 0; i < n; i++) {
                    uvs[2 * (base + i)] = uv[2 * i];
                    // glTF puts v = 0 at the top of the image, OBJ and OpenGL at the bottom.
                    uvs[2 * (base + i) + 1] = 1f - uv[2 * i + 1];
                }
            }
            vertexCount += n;
            Block b = new Block();
            b.base = base;
            b.count = n;
            b.transform = t;
            b.targets = targets;
            b.targetsPtr = pptr + "/targets";
            b.targetNames = names;
            b.meshPtr = mptr;
            if (targets != null) {
                if (targets.size() > ModelLimits.MAX_TARGETS) {
                    throw json.error(
                            b.targetsPtr,
                            "more than " + ModelLimits.MAX_TARGETS + " morph targets");
                }
                if (names != null && names.size() != targets.size()) {
                    warnings.add(
                            source
                                    + ": "
                                    + mptr
                                    + "/extras/targetNames: "
                                    + names.size()
                                    + " names for "
                                    + targets.size()
                                    + " targets; unnamed ones are called targetN");
                }
            }
            blockList.add(b);
            return blockList.size() - 1;
        }

        /** Widens the head bounds by the block's vertices skinned to the head joints. */
        void addHead(Block b, JsonNode attrs, String aptr, int skin) throws IOException {
            boolean[] in =
                    GltfSkins.headVertices(json, root, acc, attrs, aptr, skin, headNodes, b.count);
            for (int i = 0; in != null && i < b.count; i++) {
                if (in[i]) {
                    for (int c = 0; c < 3; c++) {
                        float v = positions[3 * (b.base + i) + c];
                        head[c] = Math.min(head[c], v);
                        head[c + 3] = Math.max(head[c + 3], v);
                    }
                }
            }
        }

        /** A node transform can overflow floats that were fine in the file. */
        void requireFinite(float[] v, String ptr) {
            for (float f : v) {
                if (Float.isNaN(f) || Float.isInfinite(f)) {
                    throw json.error(ptr, "values are not finite after the node transform");
                }
            }
        }

        float[] sameCount(int a, String ptr, int n, int comps) throws IOException {
            int c = acc.count(a, ptr, ModelLimits.MAX_VERTICES);
            if (c != n) {
                throw json.error(
                        "/accessors/" + a + "/count",
                        c + " but POSITION has " + n + " (" + ptr + ")");
            }
            return acc.floats(a, ptr, comps, n);
        }

        void grow(int n) {
            int need = vertexCount + n;
            if (need > needsNormals.length) {
                int cap = Math.max(need, needsNormals.length * 2);
                positions = Arrays.copyOf(positions, 3 * cap);
                normals = Arrays.copyOf(normals, 3 * cap);
                uvs = Arrays.copyOf(uvs, 2 * cap);
                needsNormals = Arrays.copyOf(needsNormals, cap);
            }
        }

        int[] triangles(int[] idx, int mode, String pptr) {
            if (mode == 4) {
                if (idx.length % 3 != 0) {
                    throw json.error(pptr, idx.length + " indices is no whole number of triangles");
                }
                return idx;
            }
            if (idx.length < 3) {
                return new int[0];
            }
            int[] out = new int[3 * (idx.length - 2)];
            for (int i = 0; i + 2 < idx.length; i++) {
                int a, b, c;
                if (mode == 5) { // strip: every other triangle flips to keep the winding
                    a = idx[i];
                    b = (i & 1) == 0 ? idx[i + 1] : idx[i + 2];
                    c = (i & 1) == 0 ? idx[i + 2] : idx[i + 1];
                } else { // fan
                    a = idx[0];
                    b = idx[i + 1];
                    c = idx[i + 2];
                }
                out[3 * i] = a;
                out[3 * i + 1] = b;
                out[3 * i + 2] = c;
            }
            return out;
        }

        /** glTF's default material, for primitives without one: single-sided, as the spec says. */
        static Material plain(String name) {
            return new Material(
                    name, new float[] {1, 1, 1, 1}, new float[] {0, 0, 0}, 0f, null, false);
        }

        String material(JsonNode prim, String pptr) throws IOException {
            if (prim.get("material") == null) {
                materialNames.put(-1, "default");
                return "default";
            }
            return material(json.index(prim, "material", pptr), pptr + "/material");
        }

        /** Material {@code mi}, read on first use (all are read up front, in file order). */
        String material(int mi, String from) throws IOException {
            String known = materialNames.get(mi);
            if (known != null) {
                return known;
            }
            String ptr = "/materials/" + mi;
            JsonNode m = json.element(root, "materials", mi, from);
            String name = json.string(m, "name", ptr);
            if (name == null || name.isEmpty()) {
                name = "material" + mi;
            }
            String unique = name;
            for (int i = 2; materials.containsKey(unique) || unique.equals("default"); i++) {
                unique = name + "_" + i;
            }
            float[] diffuse = {1, 1, 1, 1};
            float roughness = 1f;
            String texture = null;
            JsonNode pbr = json.object(m, "pbrMetallicRoughness", ptr);
            String pbrPtr = ptr + "/pbrMetallicRoughness";
            if (pbr != null) {
                double[] f = json.numbers(pbr, "baseColorFactor", pbrPtr, 4);
                if (f != null) {
                    for (int i = 0; i < 4; i++) {
                        diffuse[i] = (float) Math.max(0, Math.min(1, f[i]));
                    }
                }
                roughness =
                        (float)
                                Math.max(
                                        0,
                                        Math.min(
                                                1, json.number(pbr, "roughnessFactor", pbrPtr, 1)));
                JsonNode tex = json.object(pbr, "baseColorTexture", pbrPtr);
                if (tex != null) {
                    String tptr = pbrPtr + "/baseColorTexture";
                    if (json.integer(tex, "texCoord", tptr, 0, 1000, 0) != 0) {
                        warnings.add(
                                source
                                        + ": "
                                        + tptr
                                        + ": texCoord other than 0 is drawn with TEXCOORD_0");
                    }
                    texture = texture(json.index(tex, "index", tptr), tptr + "/index", unique);
                    GltfTextureTransform uvt = GltfTextureTransform.of(json, tex, tptr);
                    if (uvt != null) {
                        uvTransforms.put(unique, uvt);
                    }
                }
            }
            double[] emitted = GltfMaterialLook.emitted(json, m, ptr);
            if (emitted != null) {
                GltfMaterialLook.lift(diffuse, emitted);
            }
            // glTF has no specular colour: approximate the Phong look from the roughness, unless
            // the file is ours and kept the exact values in extras.
            float level = 0.5f * (1 - roughness);
            float[] specular = {level, level, level};
            float shininess = 128f * (1 - roughness) * (1 - roughness);
            if (GltfMaterialLook.unlit(json, m, ptr)) {
                specular = new float[3]; // unlit: no highlight (lighting itself stays)
                shininess = 0;
            }
            JsonNode extras = json.object(m, "extras", ptr);
            if (extras != null) {
                double[] s = json.numbers(extras, "mobifaceSpecular", ptr + "/extras", 3);
                if (s != null) {
                    for (int i = 0; i < 3; i++) {
                        specular[i] = (float) Math.max(0, Math.min(1, s[i]));
                    }
                }
                shininess =
                        (float)
                                Math.max(
                                        0,
                                        Math.min(
                                                128,
                                                json.number(
                                                        extras,
                                                        "mobifaceShininess",
                                                        ptr + "/extras",
                                                        shininess)));
            }
            // glTF: back faces are culled unless the material says doubleSided (default false).
            boolean doubleSided = json.bool(m, "doubleSided", ptr);
            materials.put(
                    unique,
                    new Material(unique, diffuse, specular, shininess, texture, doubleSided));
            materialNames.put(mi, unique);
            return unique;
        }

        /** The name of the decoded image of texture {@code ti}, or null (with a warning). */
        String texture(int ti, String from, String material) throws IOException {
            JsonNode tex = json.element(root, "textures", ti, from);
            String ptr = "/textures/" + ti;
            JsonNode texExt = json.object(tex, "extensions", ptr);
            JsonNode webp =
                    texExt == null
                            ? null
                            : json.object(texExt, "EXT_texture_webp", ptr + "/extensions");
            if (tex.get("source") == null && webp != null && webp.get("source") != null) {
                // EXT_texture_webp without a fallback image: the WebP image is the texture.
                tex = webp;
                ptr = ptr + "/extensions/EXT_texture_webp";
            }
            if (tex.get("source") == null) {
                warnings.add(
                        source
                                + ": "
                                + ptr
                                + ": no source image (an extension format?); material "
                                + material
                                + " drawn without texture");
                return null;
            }
            int ii = json.index(tex, "source", ptr);
            if (imageNames.containsKey(ii)) {
                return imageNames.get(ii);
            }
            String iptr = "/images/" + ii;
            JsonNode img = json.element(root, "images", ii, ptr + "/source");
            String uri = json.string(img, "uri", iptr);
            String name = json.string(img, "name", iptr);
            byte[] data;
            if (uri != null) {
                if (name == null && !uri.startsWith("data:")) {
                    name = uri.substring(Math.max(uri.lastIndexOf('/'), uri.lastIndexOf('\\')) + 1);
                }
                data = acc.resolve(uri, iptr + "/uri");
                if (data == null) {
                    warnings.add(
                            source
                                    + ": "
                                    + iptr
                                    + "/uri: texture "
                                    + clip(uri)
                                    + " not found; material "
                                    + material
                                    + " drawn without it");
                    imageNames.put(ii, null);
                    return null;
                }
            } else if (img.get("bufferView") != null) {
                data = acc.viewBytes(json.index(img, "bufferView", iptr), iptr + "/bufferView");
            } else {
                throw json.error(iptr, "an image needs a uri or a bufferView");
            }
            if (codec == null) {
                warnings.add(
                        source
                                + ": "
                                + iptr
                                + ": no image decoder on this platform; material "
                                + material
                                + " drawn without texture");
                imageNames.put(ii, null);
                return null;
            }
            if (name == null || name.isEmpty()) {
                name = "image" + ii;
            }
            String unique = name;
            for (int i = 2; textures.containsKey(unique); i++) {
                unique = name + "_" + i;
            }
            TextureImage decoded;
            try {
                decoded = codec.decode(unique, data);
            } catch (InvalidInputException e) {
                throw json.error(iptr, e.reason()).withCause(e);
            }
            textures.put(unique, decoded);
            imageNames.put(ii, unique);
            return unique;
        }

        /** Targets merged by name over all blocks, in order of first appearance. */
        List<MorphTarget> targets(float[] basePos, float[] baseNor, float eps) throws IOException {
            Map<String, List<Object[]>> byMeshTarget = new LinkedHashMap<>();
            Map<String, List<MorphTarget>> pieces = new LinkedHashMap<>();
            Map<String, List<Integer>> offsets = new LinkedHashMap<>();
            for (Block b : blockList) {
                if (b.targets == null) {
                    continue;
                }
                Set<String> inBlock = new HashSet<>();
                for (int t = 0; t < b.targets.size(); t++) {
                    String tptr = b.targetsPtr + "/" + t;
                    JsonNode target = b.targets.get(t);
                    if (!target.isObject()) {
                        throw json.error(tptr, "expected an object");
                    }
                    String name =
                            b.targetNames != null && t < b.targetNames.size()
                                    ? b.targetNames.get(t)
                                    : "target" + t;
                    if (!inBlock.add(name)) {
                        String renamed = name;
                        for (int i = 2; inBlock.contains(renamed); i++) {
                            renamed = name + "_" + i;
                        }
                        warnings.add(
                                source
                                        + ": "
                                        + b.meshPtr
                                        + "/extras/targetNames/"
                                        + t
                                        + ": "
                                        + clip(name)
                                        + " given twice; the second is called "
                                        + renamed);
                        name = renamed;
                        inBlock.add(name);
                    }
                    float[] dp = new float[3 * b.count];
                    float[] dn = new float[3 * b.count];
                    if (target.get("POSITION") != null) {
                        dp =
                                sameCount(
                                        json.index(target, "POSITION", tptr),
                                        tptr + "/POSITION",
                                        b.count,
                                        3);
                    }
                    if (target.get("NORMAL") != null) {
                        dn =
                                sameCount(
                                        json.index(target, "NORMAL", tptr),
                                        tptr + "/NORMAL",
                                        b.count,
                                        3);
                    }
                    if (!b.transform.isIdentity()) {
                        b.transform.vectors(dp);
                        b.transform.normalDeltas(dn);
                        requireFinite(dp, tptr + "/POSITION");
                        requireFinite(dn, tptr + "/NORMAL");
                    }
                    MorphTarget piece = MorphTarget.fromDeltas(name, b.count, dp, dn, eps);
                    pieces.computeIfAbsent(name, k -> new ArrayList<>()).add(piece);
                    offsets.computeIfAbsent(name, k -> new ArrayList<>()).add(b.base);
                    byMeshTarget
                            .computeIfAbsent(b.mesh + "|" + t, k -> new ArrayList<>())
                            .add(new Object[] {piece, b.base});
                }
            }
            if (pieces.size() > ModelLimits.MAX_TARGETS) {
                throw InvalidInputException.of(
                        source,
                        pieces.size()
                                + " morph targets exceed the limit of "
                                + ModelLimits.MAX_TARGETS);
            }
            List<MorphTarget> out = new ArrayList<>();
            for (Map.Entry<String, List<MorphTarget>> e : pieces.entrySet()) {
                List<Integer> offs = offsets.get(e.getKey());
                int total = 0;
                for (MorphTarget p : e.getValue()) {
                    total += p.size();
                }
                int[] v = new int[total];
                float[] dp = new float[3 * total];
                float[] dn = new float[3 * total];
                int j = 0;
                for (int k = 0; k < e.getValue().size(); k++) {
                    MorphTarget p = e.getValue().get(k);
                    int off = offs.get(k);
                    for (int i = 0; i < p.size(); i++) {
                        v[j] = p.verticesView()[i] + off;
                        System.arraycopy(p.positionDeltasView(), 3 * i, dp, 3 * j, 3);
                        System.arraycopy(p.normalDeltasView(), 3 * i, dn, 3 * j, 3);
                        j++;
                    }
                }
                out.add(new MorphTarget(e.getKey(), v, dp, dn));
            }
            VrmTargets.addExpressions(vrm, byMeshTarget, out, vertexCount, eps, source, warnings);
            if (out.size() > ModelLimits.MAX_TARGETS) {
                throw InvalidInputException.of(
                        source,
                        out.size()
                                + " morph targets and VRM expressions exceed the limit of "
                                + ModelLimits.MAX_TARGETS);
            }
            return out;
        }

        /**
         * Feature points of {@code mesh.extras.mobifaceFeaturePoints}, on the mesh's first block.
         */
        List<FeaturePoint> featurePoints() {
            List<FeaturePoint> out = new ArrayList<>();
            Set<String> ids = new HashSet<>();
            for (Map.Entry<Integer, Integer> e : meshFirstBlock.entrySet()) {
                String mptr = "/meshes/" + e.getKey();
                JsonNode extras = json.object(root.get("meshes").get(e.getKey()), "extras", mptr);
                JsonNode fps =
                        extras == null
                                ? null
                                : json.array(extras, "mobifaceFeaturePoints", mptr + "/extras");
                if (fps == null) {
                    continue;
                }
                Block b = blockList.get(e.getValue());
                for (int i = 0; i < fps.size(); i++) {
                    String ptr = mptr + "/extras/mobifaceFeaturePoints/" + i;
                    JsonNode fp = fps.get(i);
                    if (!fp.isObject()) {
                        throw json.error(ptr, "expected {\"id\": ..., \"vertex\": ...}");
                    }
                    String id = json.string(fp, "id", ptr);
                    if (id == null || id.isEmpty()) {
                        throw json.error(ptr + "/id", "required");
                    }
                    int v = (int) json.integer(fp, "vertex", ptr, 0, b.count - 1L);
                    if (!ids.add(id)) {
                        throw json.error(ptr + "/id", "feature point " + clip(id) + " given twice");
                    }
                    if (out.size() >= ModelLimits.MAX_FEATURE_POINTS) {
                        throw json.error(
                                ptr,
                                "more than " + ModelLimits.MAX_FEATURE_POINTS + " feature points");
                    }
                    out.add(new FeaturePoint(id, b.base + v));
                }
            }
            return out;
        }
    }
}
