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
 * <p>The read is a pipeline of stages, each a method or a small class that takes what it reads and
 * returns what it makes (as meshoptimizer's {@code simplifier.cpp} passes its arrays):
 *
 * <ol>
 *   <li>{@link #container}: the GLB chunks (or the whole file) → where the JSON is, the BIN chunk;
 *   <li>{@link #parse}: strict UTF-8 and JSON → the root object;
 *   <li>{@link #checkAsset}: the version and the required extensions;
 *   <li>{@link Materials#read}: {@code materials}, {@code textures}, {@code images} → materials,
 *       decoded textures, texture transforms per material;
 *   <li>{@link VrmExpressions#read}: VRM 0/1 expressions and the humanoid head;
 *   <li>{@link GltfScene#instances}: {@code scenes}, {@code nodes}, {@code skins} → the meshes the
 *       scene shows, each with its world transform (a skin's bind pose);
 *   <li>{@link #headJoints}: the head joint and those under it;
 *   <li>{@link GltfGeometry#read}: the instances' primitives through their accessors → one vertex
 *       array, the parts, the vertex blocks, the head bounds;
 *   <li>{@link #completeNormals}: normals for the vertices that had none;
 *   <li>{@link GltfTargets#read}: the blocks' morph targets merged by name, the VRM expressions;
 *   <li>{@link #featurePoints}: {@code mesh.extras.mobifaceFeaturePoints} on the blocks.
 * </ol>
 *
 * Buffers, buffer views and accessors are resolved on demand through one {@link GltfAccessors}. The
 * order is part of the behaviour: it decides which problem of a bad file is reported first, and the
 * order of the warnings.
 *
 * <p>Limits, stated plainly: a skinned mesh is shown in its bind pose (joint animation and
 * animations ignored); only TEXCOORD_0 and the base colour of pbrMetallicRoughness are used; points
 * and lines are skipped with a warning; Draco compression is refused (meshopt is decoded).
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
        Container file = container(data, source);
        JsonNode root = parse(data, file, source);
        GltfJson json = new GltfJson(source);
        GltfAccessors acc =
                new GltfAccessors(source, new GltfJson(source), root, file.bin, resolver);
        // The stages (see the class comment), in the order their checks and warnings happen. acc
        // caches decoded buffers and meshopt views; no stage depends on what another cached.
        checkAsset(json, root);
        Materials materials = Materials.read(json, root, acc, codec, warnings);
        VrmExpressions vrm = VrmExpressions.read(json, root);
        List<GltfScene.Instance> instances = GltfScene.instances(json, root, acc, warnings);
        Set<Integer> headJoints = headJoints(json, root, vrm);
        GltfGeometry geometry =
                GltfGeometry.read(json, root, acc, instances, materials, headJoints, warnings);
        Mesh base =
                new Mesh(
                        geometry.positions,
                        completeNormals(geometry),
                        geometry.uvs,
                        geometry.parts,
                        materials.list(geometry.usesDefaultMaterial),
                        new ArrayList<>(materials.textures.values()));
        float eps = MorphTarget.positionEpsilon(base.boundsDiagonal());
        List<MorphTarget> targets =
                GltfTargets.read(
                        json, acc, geometry.blocks, geometry.vertexCount, eps, vrm, warnings);
        MorphMesh model = new MorphMesh(base, targets, featurePoints(json, root, geometry));
        return geometry.hasHead() ? model.withHeadBounds(geometry.head) : model;
    }

    /** Where the JSON is in the file, and the GLB's binary chunk. */
    private static final class Container {
        boolean glb;
        int jsonStart;
        int jsonLength;
        byte[] bin; // the first BIN chunk of a GLB, or null
    }

    /** A GLB's chunks (checked against the bytes that exist), or the whole file as JSON. */
    private static Container container(byte[] data, String source) {
        Container c = new Container();
        c.jsonLength = data.length;
        c.glb = data.length >= 4 && le(data, 0) == GLB_MAGIC;
        if (!c.glb) {
            return c;
        }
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
                c.jsonStart = pos + 8;
                c.jsonLength = (int) len;
            } else if (type == CHUNK_BIN && c.bin == null) {
                c.bin = Arrays.copyOfRange(data, pos + 8, (int) (pos + 8 + len));
            }
            chunk++;
            pos += 8 + (int) len;
        }
        return c;
    }

    /** The JSON document: an object, or one line with the place of the first problem. */
    private static JsonNode parse(byte[] data, Container file, String source) {
        boolean glb = file.glb;
        int jsonStart = file.jsonStart;
        // glTF's JSON is UTF-8 (the specification requires it; a GLB's JSON chunk too). Decoding
        // it here, strictly, keeps Jackson from guessing UTF-16/32 from the first bytes, whose
        // failures are CharConversionExceptions (I/O errors), not JSON errors with a place.
        String json = utf8(data, jsonStart, file.jsonLength, source, glb);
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
        return root;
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

    /** The asset version is 2.x and every required extension is one this reader supports. */
    private static void checkAsset(GltfJson json, JsonNode root) {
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

    /**
     * The head joint (VRM's humanoid head, else a joint with a head name: {@link GltfSkins}) and
     * the joints under it; empty if there is none.
     */
    private static Set<Integer> headJoints(GltfJson json, JsonNode root, VrmExpressions vrm) {
        int headNode = vrm.headNode >= 0 ? vrm.headNode : GltfSkins.headByName(root);
        return headNode >= 0 ? GltfSkins.subtree(json, root, headNode) : new HashSet<>();
    }

    /** The geometry's normals, computed from the triangles for the vertices that had none. */
    private static float[] completeNormals(GltfGeometry g) {
        float[] nor = g.normals;
        boolean any = false;
        for (int i = 0; i < g.vertexCount; i++) {
            any |= g.needsNormals[i];
        }
        if (any) {
            float[] computed = VertexNormals.compute(g.positions, g.parts);
            for (int i = 0; i < g.vertexCount; i++) {
                if (g.needsNormals[i]) {
                    System.arraycopy(computed, 3 * i, nor, 3 * i, 3);
                }
            }
        }
        return nor;
    }

    /**
     * Feature points of {@code mesh.extras.mobifaceFeaturePoints}, on the vertices of the mesh's
     * first block.
     */
    private static List<FeaturePoint> featurePoints(GltfJson json, JsonNode root, GltfGeometry g) {
        List<FeaturePoint> out = new ArrayList<>();
        Set<String> ids = new HashSet<>();
        for (Map.Entry<Integer, GltfGeometry.Block> e : g.firstBlock.entrySet()) {
            String mptr = "/meshes/" + e.getKey();
            JsonNode extras = json.object(root.get("meshes").get(e.getKey()), "extras", mptr);
            JsonNode fps =
                    extras == null
                            ? null
                            : json.array(extras, "mobifaceFeaturePoints", mptr + "/extras");
            if (fps == null) {
                continue;
            }
            GltfGeometry.Block b = e.getValue();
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
                            ptr, "more than " + ModelLimits.MAX_FEATURE_POINTS + " feature points");
                }
                out.add(new FeaturePoint(id, b.base + v));
            }
        }
        return out;
    }

    /**
     * The stage that reads {@code materials}, {@code textures} and {@code images}: every material
     * in file order, each texture's image decoded once. Its maps are its result; after {@link
     * #read} only {@link #material(JsonNode, String)} (a look-up) and the getters are used. Reads
     * images through {@code acc} (buffer views, URIs); writes the warnings.
     */
    static final class Materials {
        final String source;
        final JsonNode root;
        final GltfAccessors acc;
        final GltfJson json;
        final TextureCodec codec;
        final List<String> warnings;

        final Map<Integer, String> materialNames = new LinkedHashMap<>(); // index -> unique name
        final Map<String, Material> materials = new LinkedHashMap<>();
        final Map<Integer, String> imageNames = new LinkedHashMap<>(); // null: image not usable
        final Map<String, TextureImage> textures = new LinkedHashMap<>();
        final Map<String, GltfTextureTransform> uvTransforms =
                new LinkedHashMap<>(); // per material

        private Materials(
                GltfJson json,
                JsonNode root,
                GltfAccessors acc,
                TextureCodec codec,
                List<String> warnings) {
            this.source = json.source;
            this.root = root;
            this.acc = acc;
            this.json = json;
            this.codec = codec;
            this.warnings = warnings;
        }

        static Materials read(
                GltfJson json,
                JsonNode root,
                GltfAccessors acc,
                TextureCodec codec,
                List<String> warnings)
                throws IOException {
            Materials out = new Materials(json, root, acc, codec, warnings);
            JsonNode mats = json.array(root, "materials", "");
            for (int i = 0; mats != null && i < mats.size(); i++) {
                if (i >= ModelLimits.MAX_PARTS) {
                    throw json.error(
                            "/materials", "more than " + ModelLimits.MAX_PARTS + " materials");
                }
                out.material(i, "/materials");
            }
            return out;
        }

        /** The materials in file order, and {@code default} last if a primitive had none. */
        List<Material> list(boolean withDefault) {
            List<Material> out = new ArrayList<>(materials.values());
            if (withDefault) {
                out.add(plain("default"));
            }
            return out;
        }

        static Material plain(String name) {
            return new Material(name, new float[] {1, 1, 1, 1}, new float[] {0, 0, 0}, 0f, null);
        }

        /**
         * The material of a primitive, {@code default} if it names none. Every material was read up
         * front, so this only looks up (or fails on an index past the end).
         */
        String material(JsonNode prim, String pptr) throws IOException {
            if (prim.get("material") == null) {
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
            materials.put(unique, new Material(unique, diffuse, specular, shininess, texture));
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
    }
}
