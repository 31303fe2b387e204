package org.mobiface.export.gltf;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.util.Base64;
import java.util.LinkedHashMap;
import java.util.Map;
import org.mobiface.core.format.TextureCodec;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.TextureImage;

/**
 * Writes a {@link MorphMesh} as glTF 2.0: one mesh on one node, one primitive per {@link MeshPart},
 * all primitives sharing the POSITION/NORMAL/TEXCOORD_0 accessors (so the vertex array stays one,
 * as the model has it) and the morph targets. Targets are <b>sparse</b> accessors (only the
 * vertices a target moves are stored; three.js, Blender and Babylon read them), named in {@code
 * mesh.extras.targetNames}; feature points go to {@code mesh.extras.mobifaceFeaturePoints} as
 * {@code {"id","vertex"}}; part names to {@code primitive.extras.name}; the exact Phong specular
 * colour and shininess to {@code material.extras} beside an approximate roughness.
 *
 * <p>With a {@link MorphAnimation}, the file also holds one animation of the morph weights (glTF's
 * {@code weights} path, LINEAR keys), which three.js plays as a {@code morphTargetInfluences} track
 * and Blender imports as a shape-key action.
 *
 * <p>{@code .gltf} embeds the buffer and images as base64 data: URIs (one self-contained file);
 * {@code .glb} puts them in the binary chunk. Output is deterministic. Stateless, thread-safe.
 */
public final class GltfWriter {
    private static final int ARRAY_BUFFER = 34962;
    private static final int ELEMENT_ARRAY_BUFFER = 34963;

    private static final ObjectMapper MAPPER = new ObjectMapper();

    private GltfWriter() {}

    /** A self-contained {@code .gltf} (JSON with data: URIs). */
    public static byte[] gltf(MorphMesh model, TextureCodec codec) {
        return gltf(model, codec, null);
    }

    /** A binary {@code .glb}. */
    public static byte[] glb(MorphMesh model, TextureCodec codec) {
        return glb(model, codec, null);
    }

    /**
     * A self-contained {@code .gltf} with the model and, if not null, one animation of its morph
     * weights (its weights in the model's target order).
     */
    public static byte[] gltf(MorphMesh model, TextureCodec codec, MorphAnimation animation) {
        Writer w = new Writer(model, codec, false, animation);
        w.build();
        ObjectNode buffer = w.root.putArray("buffers").addObject();
        byte[] bin = w.bin.toByteArray();
        buffer.put("byteLength", bin.length);
        buffer.put(
                "uri",
                "data:application/octet-stream;base64," + Base64.getEncoder().encodeToString(bin));
        return w.json();
    }

    /** A binary {@code .glb} with the model and, if not null, one animation of its weights. */
    public static byte[] glb(MorphMesh model, TextureCodec codec, MorphAnimation animation) {
        Writer w = new Writer(model, codec, true, animation);
        w.build();
        byte[] bin = w.bin.toByteArray();
        w.root.putArray("buffers").addObject().put("byteLength", bin.length);
        return container(w.json(), bin);
    }

    /** The GLB container of a JSON chunk and a binary chunk, each padded to 4 bytes. */
    static byte[] container(byte[] json, byte[] bin) {
        int jsonPad = (4 - json.length % 4) % 4;
        int binPad = (4 - bin.length % 4) % 4;
        int total = 12 + 8 + json.length + jsonPad + 8 + bin.length + binPad;
        ByteBuffer out = ByteBuffer.allocate(total).order(ByteOrder.LITTLE_ENDIAN);
        out.putInt(0x46546C67).putInt(2).putInt(total);
        out.putInt(json.length + jsonPad).putInt(0x4E4F534A).put(json);
        for (int i = 0; i < jsonPad; i++) {
            out.put((byte) ' ');
        }
        out.putInt(bin.length + binPad).putInt(0x004E4942).put(bin);
        for (int i = 0; i < binPad; i++) {
            out.put((byte) 0);
        }
        return out.array();
    }

    private static final class Writer {
        final MorphMesh model;
        final Mesh mesh;
        final TextureCodec codec;
        final boolean glb;
        final ObjectNode root = JsonNodeFactory.instance.objectNode();
        final ByteArrayOutputStream bin = new ByteArrayOutputStream();
        final ArrayNode views;
        final ArrayNode accessors;
        final MorphAnimation animation;

        Writer(MorphMesh model, TextureCodec codec, boolean glb, MorphAnimation animation) {
            this.model = model;
            this.animation = animation;
            this.mesh = model.base();
            this.codec = codec;
            this.glb = glb;
            root.putObject("asset").put("version", "2.0").put("generator", "mobiface");
            root.put("scene", 0);
            root.putArray("scenes").addObject().putArray("nodes").add(0);
            root.putArray("nodes").addObject().put("name", "face").put("mesh", 0);
            views = JsonNodeFactory.instance.arrayNode();
            accessors = JsonNodeFactory.instance.arrayNode();
        }

        byte[] json() {
            try {
                return MAPPER.writeValueAsString(root).getBytes(StandardCharsets.UTF_8);
            } catch (JsonProcessingException e) {
                throw new IllegalStateException("cannot serialise glTF JSON", e);
            }
        }

        void build() {
            int n = mesh.vertexCount();
            int pos = vec3(mesh.positionsView(), n, true);
            int nor = vec3(mesh.normalsView(), n, false);
            float[] uv = mesh.texCoordsView().clone();
            for (int i = 1; i < uv.length; i += 2) {
                uv[i] = 1f - uv[i]; // glTF's v runs down the image, ours up
            }
            int tex = floatAccessor(uv, n, "VEC2", ARRAY_BUFFER, false);
            Map<String, Integer> materialIndex = materials();
            ObjectNode m = JsonNodeFactory.instance.objectNode();
            m.put("name", "face");
            ArrayNode prims = m.putArray("primitives");
            int[][] targetAccessors = new int[model.targets().size()][];
            for (int t = 0; t < targetAccessors.length; t++) {
                MorphTarget target = model.targets().get(t);
                targetAccessors[t] =
                        new int[] {
                            sparse(target.verticesView(), target.positionDeltasView(), n, true),
                            sparse(target.verticesView(), target.normalDeltasView(), n, false)
                        };
            }
            for (MeshPart part : mesh.parts()) {
                if (part.indexCount() == 0) {
                    continue; // glTF accessors cannot be empty; a part without triangles draws
                    // nothing
                }
                ObjectNode p = prims.addObject();
                ObjectNode a = p.putObject("attributes");
                a.put("POSITION", pos).put("NORMAL", nor).put("TEXCOORD_0", tex);
                p.put("indices", indices(part, n));
                p.put("material", materialIndex.get(part.material()));
                p.put("mode", 4);
                if (targetAccessors.length > 0) {
                    ArrayNode ts = p.putArray("targets");
                    for (int[] ta : targetAccessors) {
                        ts.addObject().put("POSITION", ta[0]).put("NORMAL", ta[1]);
                    }
                }
                p.putObject("extras").put("name", part.name());
            }
            if (targetAccessors.length > 0) {
                ArrayNode weights = m.putArray("weights");
                for (int t = 0; t < targetAccessors.length; t++) {
                    weights.add(0.0f);
                }
            }
            ObjectNode extras = m.putObject("extras");
            ArrayNode names = extras.putArray("targetNames");
            for (MorphTarget t : model.targets()) {
                names.add(t.name());
            }
            if (!model.featurePoints().isEmpty()) {
                ArrayNode fps = extras.putArray("mobifaceFeaturePoints");
                for (FeaturePoint fp : model.featurePoints().values()) {
                    fps.addObject().put("id", fp.id()).put("vertex", fp.vertex());
                }
            }
            root.putArray("meshes").add(m);
            if (animation != null) {
                animation();
            }
            root.set("accessors", accessors);
            root.set("bufferViews", views);
        }

        /**
         * One animation: a LINEAR {@code weights} channel for every node whose mesh has morph
         * targets, all on one sampler (one key-time accessor, one weights accessor) since every
         * such node here shows the model's one target list.
         */
        void animation() {
            if (animation.targetCount() != model.targets().size()) {
                throw new IllegalArgumentException(
                        "the animation has "
                                + animation.targetCount()
                                + " weights per key, the model "
                                + model.targets().size()
                                + " targets");
            }
            float[] times = animation.times();
            int input = floatAccessor(times, times.length, "SCALAR", 0, true);
            float[] w = animation.weights();
            int output = floatAccessor(w, w.length, "SCALAR", 0, false);

            ObjectNode a = root.putArray("animations").addObject();
            a.put("name", animation.name());
            ArrayNode channels = a.putArray("channels");
            ArrayNode nodes = (ArrayNode) root.get("nodes");
            ArrayNode meshes = (ArrayNode) root.get("meshes");
            for (int n = 0; n < nodes.size(); n++) {
                if (!nodes.get(n).has("mesh")) {
                    continue;
                }
                ArrayNode prims =
                        (ArrayNode) meshes.get(nodes.get(n).get("mesh").asInt()).get("primitives");
                if (prims.size() == 0 || !prims.get(0).has("targets")) {
                    continue;
                }
                ObjectNode c = channels.addObject();
                c.put("sampler", 0);
                c.putObject("target").put("node", n).put("path", "weights");
            }
            a.putArray("samplers")
                    .addObject()
                    .put("input", input)
                    .put("interpolation", "LINEAR")
                    .put("output", output);
            ObjectNode extras = animation.extras();
            if (extras != null) {
                a.set("extras", extras);
            }
        }

        Map<String, Integer> materials() {
            Map<String, Integer> index = new LinkedHashMap<>();
            Map<String, Integer> imageIndex = new LinkedHashMap<>();
            ArrayNode mats = root.putArray("materials");
            for (Material mat : mesh.materials().values()) {
                ObjectNode o = mats.addObject();
                o.put("name", mat.name());
                ObjectNode pbr = o.putObject("pbrMetallicRoughness");
                ArrayNode f = pbr.putArray("baseColorFactor");
                float[] d = mat.diffuse();
                for (float c : d) {
                    f.add(c);
                }
                pbr.put("metallicFactor", 0.0f);
                // The inverse of the reader's shininess = 128 (1 - roughness)^2.
                float shin = Math.max(0f, Math.min(128f, mat.shininess()));
                pbr.put("roughnessFactor", (float) (1 - Math.sqrt(shin / 128.0)));
                TextureImage img =
                        mat.texture() == null ? null : mesh.textures().get(mat.texture());
                if (img != null) {
                    Integer ti = imageIndex.get(img.name());
                    if (ti == null) {
                        ti = image(img);
                        imageIndex.put(img.name(), ti);
                    }
                    pbr.putObject("baseColorTexture").put("index", ti);
                }
                if (d[3] < 1f) {
                    o.put("alphaMode", "BLEND");
                }
                if (mat.doubleSided()) {
                    o.put("doubleSided", true); // glTF's default is false: single-sided
                }
                ObjectNode ex = o.putObject("extras");
                ArrayNode s = ex.putArray("mobifaceSpecular");
                for (float c : mat.specular()) {
                    s.add(c);
                }
                ex.put("mobifaceShininess", mat.shininess());
                index.put(mat.name(), index.size());
            }
            return index;
        }

        /** Adds image, sampler (first time) and texture; returns the texture index. */
        int image(TextureImage img) {
            if (codec == null) {
                throw new IllegalStateException(
                        "a texture codec is needed to write texture " + img.name());
            }
            byte[] png = codec.encode(img);
            ArrayNode images =
                    root.has("images") ? (ArrayNode) root.get("images") : root.putArray("images");
            ObjectNode i = images.addObject();
            i.put("name", img.name());
            if (glb) {
                i.put("bufferView", view(png, 0));
                i.put("mimeType", "image/png");
            } else {
                i.put("uri", "data:image/png;base64," + Base64.getEncoder().encodeToString(png));
            }
            if (!root.has("samplers")) {
                // LINEAR_MIPMAP_LINEAR / LINEAR, REPEAT
                root.putArray("samplers")
                        .addObject()
                        .put("magFilter", 9729)
                        .put("minFilter", 9987)
                        .put("wrapS", 10497)
                        .put("wrapT", 10497);
            }
            ArrayNode textures =
                    root.has("textures")
                            ? (ArrayNode) root.get("textures")
                            : root.putArray("textures");
            textures.addObject().put("sampler", 0).put("source", images.size() - 1);
            return textures.size() - 1;
        }

        /** Appends bytes 4-aligned as a buffer view; returns its index. */
        int view(byte[] data, int target) {
            while (bin.size() % 4 != 0) {
                bin.write(0);
            }
            ObjectNode v = views.addObject();
            v.put("buffer", 0);
            v.put("byteOffset", bin.size());
            v.put("byteLength", data.length);
            if (target != 0) {
                v.put("target", target);
            }
            bin.write(data, 0, data.length);
            return views.size() - 1;
        }

        static byte[] bytes(float[] f, int count) {
            ByteBuffer b = ByteBuffer.allocate(4 * count).order(ByteOrder.LITTLE_ENDIAN);
            for (int i = 0; i < count; i++) {
                b.putFloat(f[i]);
            }
            return b.array();
        }

        int vec3(float[] data, int n, boolean minMax) {
            return floatAccessor(data, n, "VEC3", ARRAY_BUFFER, minMax);
        }

        int floatAccessor(float[] data, int n, String type, int target, boolean minMax) {
            int comps = type.equals("SCALAR") ? 1 : type.equals("VEC2") ? 2 : 3;
            ObjectNode a = accessors.addObject();
            a.put("bufferView", view(bytes(data, n * comps), target));
            a.put("componentType", GltfAccessors.FLOAT);
            a.put("count", n);
            a.put("type", type);
            if (minMax) {
                bounds(a, data, comps, n);
            }
            return accessors.size() - 1;
        }

        /** min/max over {@code n} elements (glTF requires them on POSITION accessors). */
        static void bounds(ObjectNode a, float[] data, int comps, int n) {
            float[] lo = new float[comps];
            float[] hi = new float[comps];
            for (int c = 0; c < comps; c++) {
                lo[c] = Float.POSITIVE_INFINITY;
                hi[c] = Float.NEGATIVE_INFINITY;
            }
            for (int i = 0; i < n; i++) {
                for (int c = 0; c < comps; c++) {
                    lo[c] = Math.min(lo[c], data[i * comps + c]);
                    hi[c] = Math.max(hi[c], data[i * comps + c]);
                }
            }
            ArrayNode min = a.putArray("min");
            ArrayNode max = a.putArray("max");
            for (int c = 0; c < comps; c++) {
                min.add(n == 0 ? 0f : lo[c]);
                max.add(n == 0 ? 0f : hi[c]);
            }
        }

        /** A sparse VEC3 accessor of {@code n} elements, zero except at {@code vertices}. */
        int sparse(int[] vertices, float[] values, int n, boolean minMax) {
            ObjectNode a = accessors.addObject();
            int idx = accessors.size() - 1;
            a.put("componentType", GltfAccessors.FLOAT);
            a.put("count", n);
            a.put("type", "VEC3");
            if (minMax) {
                // Bounds over the dense result: the listed deltas and, if any vertex is left out,
                // 0.
                bounds(a, values, 3, vertices.length);
                if (vertices.length < n) {
                    ArrayNode min = (ArrayNode) a.get("min");
                    ArrayNode max = (ArrayNode) a.get("max");
                    for (int c = 0; c < 3; c++) {
                        min.set(
                                c,
                                Math.min(vertices.length == 0 ? 0f : min.get(c).floatValue(), 0f));
                        max.set(
                                c,
                                Math.max(vertices.length == 0 ? 0f : max.get(c).floatValue(), 0f));
                    }
                }
            }
            if (vertices.length > 0) {
                // No bufferView: the base is all zeros, the sparse part lists the moved vertices.
                ObjectNode s = a.putObject("sparse");
                s.put("count", vertices.length);
                boolean small = n <= 65535;
                ByteBuffer ib =
                        ByteBuffer.allocate((small ? 2 : 4) * vertices.length)
                                .order(ByteOrder.LITTLE_ENDIAN);
                for (int v : vertices) {
                    if (small) {
                        ib.putShort((short) v);
                    } else {
                        ib.putInt(v);
                    }
                }
                s.putObject("indices")
                        .put("bufferView", view(ib.array(), 0))
                        .put(
                                "componentType",
                                small ? GltfAccessors.UNSIGNED_SHORT : GltfAccessors.UNSIGNED_INT);
                s.putObject("values").put("bufferView", view(bytes(values, values.length), 0));
            }
            return idx;
        }

        int indices(MeshPart part, int n) {
            int count = part.indexCount();
            boolean small = n <= 65535;
            ByteBuffer b =
                    ByteBuffer.allocate((small ? 2 : 4) * count).order(ByteOrder.LITTLE_ENDIAN);
            for (int i = 0; i < count; i++) {
                if (small) {
                    b.putShort((short) part.index(i));
                } else {
                    b.putInt(part.index(i));
                }
            }
            ObjectNode a = accessors.addObject();
            a.put("bufferView", view(b.array(), ELEMENT_ARRAY_BUFFER));
            a.put(
                    "componentType",
                    small ? GltfAccessors.UNSIGNED_SHORT : GltfAccessors.UNSIGNED_INT);
            a.put("count", count);
            a.put("type", "SCALAR");
            return accessors.size() - 1;
        }
    }
}
