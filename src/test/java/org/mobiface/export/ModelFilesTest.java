package org.mobiface.export;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.format.TestHeads;
import org.mobiface.core.mesh.MorphMesh;

class ModelFilesTest {
    @TempDir Path dir;

    @Test
    void objSetToGltfToGlbAndBackKeepsTopologyAndGeometry() throws Exception {
        MorphMesh head = TestHeads.sphere(10, 16);
        List<String> warnings = new ArrayList<>();
        ModelFiles.write(head, dir.resolve("set"), "objset");
        MorphMesh fromObj = ModelFiles.read(dir.resolve("set"), warnings);
        TestHeads.assertSameModel(head, fromObj, 1e-6f);

        ModelFiles.write(fromObj, dir.resolve("head.gltf"), "gltf");
        MorphMesh fromGltf = ModelFiles.read(dir.resolve("head.gltf"), warnings);
        TestHeads.assertSameModel(head, fromGltf, 1e-6f);

        ModelFiles.write(fromGltf, dir.resolve("head.glb"), "glb");
        MorphMesh fromGlb = ModelFiles.read(dir.resolve("head.glb"), warnings);
        TestHeads.assertSameModel(head, fromGlb, 1e-6f);

        ModelFiles.write(fromGlb, dir.resolve("back"), "objset");
        MorphMesh back = ModelFiles.read(dir.resolve("back").resolve("neutral.obj"), warnings);
        TestHeads.assertSameModel(head, back, 1e-6f);
        assertEquals(List.of(), warnings);
    }

    @Test
    void writingIsDeterministicAndAtomic() throws Exception {
        MorphMesh head = TestHeads.sphere(4, 6);
        ModelFiles.write(head, dir.resolve("a.glb"), "glb");
        ModelFiles.write(head, dir.resolve("b.glb"), "glb");
        assertArrayEquals(
                Files.readAllBytes(dir.resolve("a.glb")), Files.readAllBytes(dir.resolve("b.glb")));
        // Overwriting a set replaces it whole; no temporary files are left behind.
        ModelFiles.write(head, dir.resolve("set"), "objset");
        Files.writeString(dir.resolve("set").resolve("stale.obj"), "garbage");
        ModelFiles.write(head, dir.resolve("set"), "objset");
        assertTrue(Files.notExists(dir.resolve("set").resolve("stale.obj")));
        try (Stream<Path> s = Files.list(dir)) {
            assertEquals(
                    List.of("a.glb", "b.glb", "set"),
                    s.map(p -> p.getFileName().toString()).sorted().toList());
        }
    }

    @Test
    void unknownFormatsAndPathsAreUserErrors() throws Exception {
        MorphMesh head = TestHeads.sphere(2, 3);
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () -> ModelFiles.write(head, dir.resolve("x"), "fbx"));
        assertEquals("--format", e.source());
        assertThrows(
                InvalidInputException.class,
                () -> ModelFiles.read(dir.resolve("none.glb"), new ArrayList<>()));
        Files.writeString(dir.resolve("a.fbx"), "x");
        assertThrows(
                InvalidInputException.class,
                () -> ModelFiles.read(dir.resolve("a.fbx"), new ArrayList<>()));
        // A folder without neutral.obj is no OBJ set.
        assertThrows(InvalidInputException.class, () -> ModelFiles.read(dir, new ArrayList<>()));
    }

    @Test
    void theCompactBinaryFormatRoundTripsThroughTheFacade() throws Exception {
        MorphMesh head = TestHeads.sphere(2, 3);
        Path file = dir.resolve("head" + ModelFiles.BINARY_EXTENSION);
        ModelFiles.write(head, file, "binary");
        MorphMesh back = ModelFiles.read(file, new ArrayList<>());
        assertEquals(head.base().vertexCount(), back.base().vertexCount());
        assertEquals(head.base().triangleCount(), back.base().triangleCount());
        assertEquals(head.targets().size(), back.targets().size());
        assertEquals(head.featurePoints().keySet(), back.featurePoints().keySet());
    }

    @Test
    void aSingleObjReadsAsAModelWithoutTargets() throws Exception {
        Files.writeString(dir.resolve("cube.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        MorphMesh m = ModelFiles.read(dir.resolve("cube.obj"), new ArrayList<>());
        assertEquals(3, m.base().vertexCount());
        assertEquals(0, m.targets().size());
        assertEquals(1f, m.base().normals()[2], 1e-6f, "normals computed when the file has none");
    }

    @Test
    void gltfWithExternalBufferBesideIt() throws Exception {
        // A .gltf whose buffer is a separate file next to it, and one that reaches outside its
        // folder.
        String json =
                new String(
                        Files.readAllBytes(
                                Path.of(
                                        ModelFilesTest.class
                                                .getResource("gltf/vrm0.gltf")
                                                .toURI())));
        int start = json.indexOf("data:application/octet-stream;base64,");
        int end = json.indexOf('"', start);
        byte[] bin = java.util.Base64.getDecoder().decode(json.substring(start + 37, end));
        Files.write(dir.resolve("head.bin"), bin);
        Files.writeString(
                dir.resolve("ext.gltf"),
                json.substring(0, start) + "head.bin" + json.substring(end));
        assertEquals(
                13, ModelFiles.read(dir.resolve("ext.gltf"), new ArrayList<>()).targets().size());
        Files.writeString(
                dir.resolve("out.gltf"),
                json.substring(0, start) + "../head.bin" + json.substring(end));
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () -> ModelFiles.read(dir.resolve("out.gltf"), new ArrayList<>()));
        assertEquals("/buffers/0/uri", e.field());
    }

    @Test
    void externalTextureBesideTheGltfIsLoaded() throws Exception {
        Path src = Path.of(ModelFilesTest.class.getResource("gltf/oculus.gltf").toURI());
        Files.copy(src, dir.resolve("avatar.gltf"));
        byte[] png =
                ImageTextures.INSTANCE.encode(
                        new org.mobiface.core.mesh.TextureImage(
                                "t", 2, 2, new int[] {-1, -1, -1, 0xFF00FF00}));
        Files.write(dir.resolve("skin-missing.png"), png);
        List<String> warnings = new ArrayList<>();
        MorphMesh m = ModelFiles.read(dir.resolve("avatar.gltf"), warnings);
        assertEquals(List.of(), warnings);
        assertEquals(0xFF00FF00, m.base().textures().get("skin-missing.png").pixel(1, 1));
    }
}
