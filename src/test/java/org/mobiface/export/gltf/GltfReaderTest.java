package org.mobiface.export.gltf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Base64;
import java.util.List;
import java.util.Random;
import java.util.function.Consumer;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.format.TestHeads;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.rig.TargetRoles;
import org.mobiface.export.ImageTextures;

class GltfReaderTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    static Path fixture(String name) throws Exception {
        return Path.of(GltfReaderTest.class.getResource(name).toURI());
    }

    static MorphMesh read(String name, List<String> warnings) throws Exception {
        return GltfReader.read(fixture(name), ImageTextures.INSTANCE, warnings);
    }

    static List<String> names(MorphMesh m) {
        return m.targets().stream().map(MorphTarget::name).toList();
    }

    @Test
    void readyPlayerMeStyleOculusAvatar() throws Exception {
        List<String> warnings = new ArrayList<>();
        MorphMesh m = read("oculus.gltf", warnings);
        assertEquals(17, m.targets().size());
        // Node transforms: parent translates y by 1.5, child scales by 2.
        float[] p = m.base().positions();
        assertEquals(2f, p[6], 1e-6f);
        assertEquals(3.5f, p[7], 1e-6f);
        // Sparse accessors: target 5 moves vertex 1 by z 0.06, scaled by 2.
        MorphTarget t = m.targets().get(5);
        assertEquals(1, t.size());
        assertEquals(1, t.verticesView()[0]);
        assertEquals(0.12f, t.positionDeltasView()[2], 1e-6f);
        // The external texture is missing: a warning and a plain material.
        assertEquals(1, warnings.size(), warnings.toString());
        assertTrue(
                warnings.get(0).contains("/images/0/uri: texture skin-missing.png not found"),
                warnings.get(0));
        assertNull(m.base().materials().get("skin").texture());
        assertEquals(0.8f, m.base().materials().get("skin").diffuse()[1], 1e-6f);

        TargetRoles r = TargetRoles.resolve(names(m), null);
        assertEquals(TargetRoles.OCULUS15, r.visemeSet());
        assertEquals(names(m).indexOf("viseme_PP"), r.ingredients("viseme_PP").get(0).target());
        assertEquals(names(m).indexOf("viseme_ih"), r.ingredients("viseme_I").get(0).target());
        assertEquals(2, r.ingredients("blink").size(), "eyeBlinkLeft + eyeBlinkRight");
        assertEquals(
                List.of("anger", "disgust", "joy", "fear", "surprise", "sadness"),
                r.missingRoles());
        assertTrue(r.message().contains("no joy target"), r.message());
    }

    @Test
    void arkitAvatarGetsEveryRoleFromRecipes() throws Exception {
        List<String> warnings = new ArrayList<>();
        MorphMesh m = read("arkit.gltf", warnings);
        assertEquals(52, m.targets().size());
        assertEquals("blendShape1.eyeBlinkLeft", m.targets().get(0).name());
        assertEquals(List.of(), warnings);
        // Embedded data: URI PNG; glTF v runs down, ours up.
        assertEquals(2, m.base().textures().get("skin").width());
        assertEquals(0xFFFF0000, m.base().textures().get("skin").pixel(0, 0));
        assertEquals(0f, m.base().texCoordsView()[1], 1e-6f);
        TargetRoles r = TargetRoles.resolve(names(m), null);
        assertEquals(List.of(), r.missingRoles(), r.message());
        assertEquals(TargetRoles.OCULUS15, r.visemeSet());
        assertEquals(6, r.ingredients("disgust").size());
        assertEquals(names(m).indexOf("noseSneerLeft"), r.ingredients("disgust").get(0).target());
        assertEquals(
                names(m).indexOf("blendShape1.eyeBlinkLeft"),
                r.ingredients("blink").get(0).target());
        assertTrue(r.ruleOf("surprise").startsWith("arkit.roles:"));
    }

    @Test
    void vrm0AvatarWithRotatedNode() throws Exception {
        MorphMesh m = read("vrm0.gltf", new ArrayList<>());
        float[] p = m.base().positions();
        // 90 degrees about +y: (1,0,0) -> (0,0,-1).
        assertEquals(0f, p[3], 1e-6f);
        assertEquals(-1f, p[5], 1e-6f);
        float[] n = m.base().normals();
        assertEquals(1f, n[0], 1e-6f, "normal (0,0,1) turns to (1,0,0)");
        TargetRoles r = TargetRoles.resolve(names(m), null);
        assertEquals(names(m).indexOf("Joy"), r.ingredients("joy").get(0).target());
        assertEquals(names(m).indexOf("Sorrow"), r.ingredients("sadness").get(0).target());
        assertEquals(names(m).indexOf("A"), r.ingredients("viseme_aa").get(0).target());
        assertEquals(names(m).indexOf("A"), r.ingredients("aa").get(0).target());
        assertEquals(TargetRoles.VRM5, r.visemeSet(), "VRM's own vowels");
        assertTrue(r.missingRoles().containsAll(List.of("fear", "disgust")));
        assertTrue(r.message().contains("no fear target"), r.message());
    }

    @Test
    void vrm1GlbWithImageInABufferView() throws Exception {
        MorphMesh m = read("vrm1.glb", new ArrayList<>());
        assertEquals(13, m.targets().size());
        assertNotNull(m.base().materials().get("skin").texture());
        TargetRoles r = TargetRoles.resolve(names(m), null);
        assertEquals(names(m).indexOf("happy"), r.ingredients("joy").get(0).target());
        assertEquals(names(m).indexOf("ou"), r.ingredients("viseme_U").get(0).target());
        assertEquals(names(m).indexOf("blink"), r.ingredients("blink").get(0).target());
        assertEquals(names(m).indexOf("blinkRight"), r.ingredients("blinkRight").get(0).target());
    }

    @Test
    void skinnedMeshIsShownInItsBindPose() throws Exception {
        ObjectNode root = (ObjectNode) JSON.readTree(Files.readAllBytes(fixture("arkit.gltf")));
        ObjectNode node = at(root, "nodes", 0);
        node.put("skin", 0).putArray("translation").add(5).add(5).add(5);
        // A joint of its own at the origin, in the scene: the bind pose is the vertices as stored.
        int joint = root.withArray("nodes").size();
        root.withArray("nodes").addObject().put("name", "Head");
        ((ArrayNode) root.withArray("scenes").get(0).withArray("nodes")).add(joint);
        root.putArray("skins").addObject().putArray("joints").add(joint);
        root.putArray("animations").addObject().put("name", "idle");
        MorphMesh m =
                GltfReader.read(
                        JSON.writeValueAsBytes(root),
                        "skinned.gltf",
                        null,
                        ImageTextures.INSTANCE,
                        new ArrayList<>());
        assertEquals(
                1f, m.base().positions()[3], 0f, "the skinned node's transform is not applied");
        // gltfpack's way: the joint moved by t and its inverse bind matrix undoing t and
        // scaling by 2 (the dequantisation): world(joint) * inverseBind = scale 2.
        ObjectNode j = at(root, "nodes", joint);
        j.putArray("translation").add(0).add(3).add(0);
        float[] ibm = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, -3, 0, 1};
        ((ObjectNode) root.withArray("skins").get(0))
                .put("inverseBindMatrices", addFloats(root, ibm, "MAT4"));
        m =
                GltfReader.read(
                        JSON.writeValueAsBytes(root),
                        "skinned.gltf",
                        null,
                        ImageTextures.INSTANCE,
                        new ArrayList<>());
        assertEquals(2f, m.base().positions()[3], 1e-6f, "the bind pose dequantises");
    }

    /** Appends floats as a new buffer (data: URI), view and accessor; returns the accessor. */
    private static int addFloats(ObjectNode root, float[] f, String type) {
        java.nio.ByteBuffer bb =
                java.nio.ByteBuffer.allocate(4 * f.length).order(java.nio.ByteOrder.LITTLE_ENDIAN);
        for (float x : f) {
            bb.putFloat(x);
        }
        ArrayNode buffers = root.withArray("buffers");
        buffers.addObject()
                .put("byteLength", 4 * f.length)
                .put(
                        "uri",
                        "data:application/octet-stream;base64,"
                                + java.util.Base64.getEncoder().encodeToString(bb.array()));
        ArrayNode views = root.withArray("bufferViews");
        views.addObject().put("buffer", buffers.size() - 1).put("byteLength", 4 * f.length);
        ArrayNode accessors = root.withArray("accessors");
        int comps = type.equals("MAT4") ? 16 : Integer.parseInt(type.substring(3));
        accessors
                .addObject()
                .put("bufferView", views.size() - 1)
                .put("componentType", 5126)
                .put("count", f.length / comps)
                .put("type", type);
        return accessors.size() - 1;
    }

    @Test
    void severalMeshesAndPrimitivesMergeIntoOneModelWithTargetsMergedByName() throws Exception {
        ObjectNode root = (ObjectNode) JSON.readTree(Files.readAllBytes(fixture("arkit.gltf")));
        // Two nodes show the same mesh side by side; a second mesh draws a strip without material.
        ArrayNode nodes = root.putArray("nodes");
        nodes.addObject().put("mesh", 0);
        nodes.addObject().put("mesh", 0).putArray("translation").add(3).add(0).add(0);
        nodes.addObject().put("mesh", 1);
        root.putArray("scenes").addObject().putArray("nodes").add(0).add(1).add(2);
        ObjectNode strip = ((ArrayNode) root.get("meshes")).addObject().put("name", "strip");
        strip.putArray("primitives")
                .addObject()
                .put("mode", 5)
                .putObject("attributes")
                .put("POSITION", 0);
        MorphMesh m =
                GltfReader.read(
                        JSON.writeValueAsBytes(root),
                        "multi.gltf",
                        null,
                        ImageTextures.INSTANCE,
                        new ArrayList<>());
        assertEquals(12, m.base().vertexCount());
        assertEquals(3, m.base().parts().size());
        assertEquals(2 + 2 + 2, m.base().triangleCount());
        assertEquals("strip", m.base().parts().get(2).name());
        assertEquals("default", m.base().parts().get(2).material());
        assertEquals(4f, m.base().positions()[3 * 5], 1e-6f, "second instance moved by 3");
        assertEquals(52, m.targets().size());
        MorphTarget jaw = m.target("jawOpen");
        assertEquals(2, jaw.size(), "one vertex from each instance");
        assertEquals(jaw.verticesView()[0] + 4, jaw.verticesView()[1]);
    }

    // ---- bad input ---------------------------------------------------------------------------

    /** The ARKit fixture's JSON, edited, read from memory. */
    static InvalidInputException failsEdited(Consumer<ObjectNode> edit) throws Exception {
        ObjectNode root = (ObjectNode) JSON.readTree(Files.readAllBytes(fixture("arkit.gltf")));
        edit.accept(root);
        byte[] data = JSON.writeValueAsBytes(root);
        return assertThrows(
                InvalidInputException.class,
                () ->
                        GltfReader.read(
                                data,
                                "edited.gltf",
                                null,
                                ImageTextures.INSTANCE,
                                new ArrayList<>()));
    }

    static ObjectNode at(ObjectNode root, String key, int i) {
        return (ObjectNode) root.get(key).get(i);
    }

    @Test
    void countsThatLieAndIndicesOutOfRangeNameTheJsonPointer() throws Exception {
        InvalidInputException e = failsEdited(r -> at(r, "accessors", 0).put("count", 40));
        assertEquals("/accessors/0/count", e.field());
        assertTrue(e.getMessage().contains("need"), e.getMessage());
        e = failsEdited(r -> at(r, "bufferViews", 0).put("byteLength", 1 << 20));
        assertEquals("/bufferViews/0", e.field());
        e = failsEdited(r -> ((ObjectNode) r.get("buffers").get(0)).put("byteLength", 1 << 20));
        assertEquals("/buffers/0/byteLength", e.field());
        e =
                failsEdited(
                        r ->
                                ((ObjectNode) r.get("meshes").get(0).get("primitives").get(0))
                                        .put("indices", 99));
        assertTrue(e.getMessage().contains("refers to /accessors/99"), e.getMessage());
        e = failsEdited(r -> at(r, "accessors", 1).put("count", 3));
        assertEquals("/accessors/1/count", e.field(), "NORMAL count differs from POSITION");
        e = failsEdited(r -> at(r, "accessors", 0).put("type", "VEC2"));
        assertEquals("/accessors/0/type", e.field());
        e = failsEdited(r -> at(r, "accessors", 0).put("componentType", 5127));
        assertEquals("/accessors/0/componentType", e.field());
        e = failsEdited(r -> at(r, "accessors", 0).put("count", 100_000_000));
        assertTrue(e.getMessage().contains("outside 1..2000000"), e.getMessage());
        e = failsEdited(r -> r.putObject("asset").put("version", "1.0"));
        assertEquals("/asset/version", e.field());
        e = failsEdited(r -> r.putArray("extensionsRequired").add("KHR_draco_mesh_compression"));
        assertEquals("/extensionsRequired/0", e.field());
        e = failsEdited(r -> at(r, "nodes", 0).putArray("children").add(0));
        assertTrue(e.getMessage().contains("cycle"), e.getMessage());
        e = failsEdited(r -> at(r, "nodes", 0).putArray("translation").add(1).add(2));
        assertEquals("/nodes/0/translation", e.field());
        e =
                failsEdited(
                        r ->
                                at(r, "nodes", 0)
                                        .putArray("scale")
                                        .add(1)
                                        .add(new java.math.BigDecimal("1e999"))
                                        .add(1));
        assertEquals("/nodes/0/scale/1", e.field());
        e = failsEdited(r -> at(r, "nodes", 0).putArray("scale").add(1e300).add(1e300).add(1e300));
        assertTrue(e.getMessage().contains("not finite after the node transform"), e.getMessage());
        e =
                failsEdited(
                        r ->
                                at(r, "materials", 0)
                                        .withObject("/pbrMetallicRoughness")
                                        .put("baseColorFactor", "red"));
        assertEquals("/materials/0/pbrMetallicRoughness/baseColorFactor", e.field());
    }

    @Test
    void indexBeyondTheVertexCountIsRefused() throws Exception {
        InvalidInputException e =
                failsEdited(
                        r -> {
                            ObjectNode buf = (ObjectNode) r.get("buffers").get(0);
                            byte[] b =
                                    Base64.getDecoder()
                                            .decode(buf.get("uri").asText().substring(37));
                            int off = r.get("bufferViews").get(3).get("byteOffset").asInt();
                            ByteBuffer.wrap(b)
                                    .order(ByteOrder.LITTLE_ENDIAN)
                                    .putShort(off + 2, (short) 7);
                            buf.put(
                                    "uri",
                                    "data:application/octet-stream;base64,"
                                            + Base64.getEncoder().encodeToString(b));
                        });
        assertEquals("/accessors/3", e.field());
        assertTrue(e.getMessage().contains("index 7 at 1 is not below 4"), e.getMessage());
    }

    @Test
    void nanInTheBinaryDataIsRefused() throws Exception {
        InvalidInputException e =
                failsEdited(
                        r -> {
                            ObjectNode buf = (ObjectNode) r.get("buffers").get(0);
                            byte[] b =
                                    Base64.getDecoder()
                                            .decode(buf.get("uri").asText().substring(37));
                            ByteBuffer.wrap(b)
                                    .order(ByteOrder.LITTLE_ENDIAN)
                                    .putFloat(4, Float.NaN);
                            buf.put(
                                    "uri",
                                    "data:application/octet-stream;base64,"
                                            + Base64.getEncoder().encodeToString(b));
                        });
        assertEquals("/accessors/0", e.field());
        assertTrue(e.getMessage().contains("element 0 is not a finite number"), e.getMessage());
    }

    @Test
    void badJsonNamesLineAndColumn() {
        byte[] data =
                "{\n  \"asset\": {\"version\": \"2.0\"},\n  \"meshes\": [,]\n}"
                        .getBytes(StandardCharsets.UTF_8);
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () -> GltfReader.read(data, "bad.gltf", null, null, new ArrayList<>()));
        assertEquals(3, e.line());
        assertTrue(e.column() > 0);
        assertThrows(
                InvalidInputException.class,
                () ->
                        GltfReader.read(
                                "[1]".getBytes(StandardCharsets.UTF_8),
                                "a.gltf",
                                null,
                                null,
                                new ArrayList<>()));
        assertThrows(
                InvalidInputException.class,
                () ->
                        GltfReader.read(
                                "{} {}".getBytes(StandardCharsets.UTF_8),
                                "a.gltf",
                                null,
                                null,
                                new ArrayList<>()));
        StringBuilder deep = new StringBuilder();
        for (int i = 0; i < 100_000; i++) {
            deep.append('[');
        }
        assertThrows(
                InvalidInputException.class,
                () ->
                        GltfReader.read(
                                deep.toString().getBytes(StandardCharsets.UTF_8),
                                "deep.gltf",
                                null,
                                null,
                                new ArrayList<>()));
    }

    @Test
    void truncatedAndLyingGlbNamesTheByteOffset() throws Exception {
        byte[] glb = Files.readAllBytes(fixture("vrm1.glb"));
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () ->
                                GltfReader.read(
                                        Arrays.copyOf(glb, glb.length - 10),
                                        "t.glb",
                                        null,
                                        null,
                                        new ArrayList<>()));
        assertEquals("byte 8", e.field());
        byte[] lying = glb.clone();
        ByteBuffer.wrap(lying).order(ByteOrder.LITTLE_ENDIAN).putInt(12, 1 << 30);
        e =
                assertThrows(
                        InvalidInputException.class,
                        () -> GltfReader.read(lying, "l.glb", null, null, new ArrayList<>()));
        assertEquals("byte 12", e.field());
        byte[] v1 = glb.clone();
        v1[4] = 1;
        e =
                assertThrows(
                        InvalidInputException.class,
                        () -> GltfReader.read(v1, "v.glb", null, null, new ArrayList<>()));
        assertEquals("byte 4", e.field());
        e =
                assertThrows(
                        InvalidInputException.class,
                        () ->
                                GltfReader.read(
                                        Arrays.copyOf(glb, 14),
                                        "h.glb",
                                        null,
                                        null,
                                        new ArrayList<>()));
        assertTrue(e.getMessage().contains("truncated GLB header"), e.getMessage());
    }

    @Test
    void sparseIndicesMustIncreaseAndStayInRange() throws Exception {
        InvalidInputException e =
                failsEdited(
                        r -> {
                            // Give target 0 a sparse part whose index is the bits of 1.0f: far
                            // beyond 4 vertices.
                            ObjectNode a = at(r, "accessors", 4);
                            ArrayNode views = (ArrayNode) r.get("bufferViews");
                            a.putObject("sparse")
                                    .put("count", 1)
                                    .<ObjectNode>set(
                                            "indices",
                                            JSON.createObjectNode()
                                                    .put("bufferView", 1)
                                                    .put("byteOffset", 8)
                                                    .put("componentType", 5125))
                                    .set("values", JSON.createObjectNode().put("bufferView", 1));
                            assertTrue(views.size() > 1);
                        });
        assertEquals("/accessors/4/sparse/indices", e.field());
        assertTrue(e.getMessage().contains("not below 4"), e.getMessage());
    }

    @Test
    void fuzzedFilesOnlyEverGiveInvalidInput() throws Exception {
        byte[][] good = {
            Files.readAllBytes(fixture("vrm1.glb")),
            GltfWriter.glb(TestHeads.sphere(3, 4), ImageTextures.INSTANCE),
            GltfWriter.gltf(TestHeads.sphere(2, 3), ImageTextures.INSTANCE),
        };
        Random rnd = new Random(7);
        for (int i = 0; i < 900; i++) {
            byte[] b = good[i % good.length].clone();
            switch (rnd.nextInt(3)) {
                case 0 -> b = Arrays.copyOf(b, rnd.nextInt(b.length + 1));
                case 1 -> {
                    for (int k = 0; k < 1 + rnd.nextInt(6); k++) {
                        b[rnd.nextInt(b.length)] = (byte) rnd.nextInt(256);
                    }
                }
                default -> {
                    // Flip a digit inside the JSON part so numbers and indices change meaning.
                    int at = rnd.nextInt(Math.min(b.length, 4000));
                    if (b[at] >= '0' && b[at] <= '9') {
                        b[at] = (byte) ('0' + rnd.nextInt(10));
                    } else {
                        b[at] = (byte) "9-.e,]}\"".charAt(rnd.nextInt(8));
                    }
                }
            }
            byte[] data = b;
            try {
                GltfReader.read(data, "fuzz.glb", null, ImageTextures.INSTANCE, new ArrayList<>());
            } catch (InvalidInputException e) {
                assertEquals(1, e.getMessage().split("\n").length, e.getMessage());
            } catch (Exception e) {
                throw new AssertionError("fuzz case " + i + " threw " + e, e);
            }
        }
    }
}
