package org.mobiface.export.gltf;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.ArrayList;
import java.util.Base64;
import java.util.HashSet;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.mesh.MorphTarget;

/**
 * The reader's stages on their own: each is called with the data it reads and checked on what it
 * returns, without the stages before it (which is what making their inputs visible is for).
 */
class GltfStagesTest {
    private static final ObjectMapper JSON = new ObjectMapper();
    private static final GltfJson AT = new GltfJson("t.gltf");

    private static JsonNode tree(String json) throws Exception {
        return JSON.readTree(json.replace('\'', '"'));
    }

    @Test
    void sceneWalkGivesEachMeshItsWorldTransformAndSkipsADegenerateOne() throws Exception {
        // No scenes: the nodes nobody lists as a child (0 and 2) are the roots.
        JsonNode root =
                tree(
                        "{'nodes': [{'translation': [0, 1, 0], 'children': [1]},"
                                + " {'scale': [2, 2, 2], 'mesh': 0},"
                                + " {'scale': [0, 0, 0], 'mesh': 1}]}");
        List<String> warnings = new ArrayList<>();
        List<GltfScene.Instance> shown = GltfScene.instances(AT, root, null, warnings);
        assertEquals(1, shown.size());
        GltfScene.Instance i = shown.get(0);
        assertEquals(0, i.mesh);
        assertEquals("/nodes/1", i.nodePtr);
        assertEquals(-1, i.skin);
        float[] p = {1, 0, 0};
        i.transform.points(p);
        assertArrayEquals(new float[] {2, 1, 0}, p, 1e-6f);
        assertEquals(
                List.of("t.gltf: /nodes/2: degenerate transform (zero scale); mesh skipped"),
                warnings);
    }

    @Test
    void withoutNodesEveryMeshIsShownAsStored() throws Exception {
        JsonNode root = tree("{'meshes': [{}, {}]}");
        List<GltfScene.Instance> shown = GltfScene.instances(AT, root, null, new ArrayList<>());
        assertEquals(2, shown.size());
        assertEquals("/meshes/1", shown.get(1).nodePtr);
        assertSame(Transform.IDENTITY, shown.get(1).transform);
    }

    @Test
    void aNodeReachedTwiceIsRefusedWithItsPointer() throws Exception {
        JsonNode root =
                tree(
                        "{'scenes': [{'nodes': [0]}], 'nodes': [{'children': [1]}, {'children': [0]}]}");
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () -> GltfScene.instances(AT, root, null, new ArrayList<>()));
        assertEquals(
                "t.gltf: /nodes/0: reached twice: the node graph has a cycle or a node with two"
                        + " parents",
                e.getMessage());
    }

    /** One triangle (0,0,0), (1,0,0), (0,1,0) and one morph target moving vertex 2 by z 0.5. */
    private static JsonNode triangleFile(String primitives) throws Exception {
        ByteBuffer b = ByteBuffer.allocate(72).order(ByteOrder.LITTLE_ENDIAN);
        for (float f : new float[] {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.5f}) {
            b.putFloat(f);
        }
        String uri =
                "data:application/octet-stream;base64,"
                        + Base64.getEncoder().encodeToString(b.array());
        return tree(
                "{'buffers': [{'byteLength': 72, 'uri': '"
                        + uri
                        + "'}], 'bufferViews': [{'buffer': 0, 'byteLength': 36},"
                        + " {'buffer': 0, 'byteOffset': 36, 'byteLength': 36}],"
                        + " 'accessors': [{'bufferView': 0, 'componentType': 5126, 'count': 3,"
                        + " 'type': 'VEC3'}, {'bufferView': 1, 'componentType': 5126, 'count': 3,"
                        + " 'type': 'VEC3'}], 'materials': [{'name': 'skin'}],"
                        + " 'meshes': [{'extras': {'targetNames': ['up']}, 'primitives': "
                        + primitives
                        + "}]}");
    }

    @Test
    void primitivesSharingTheirAccessorsShareOneBlockAndAMirrorFlipsTheWinding() throws Exception {
        JsonNode root =
                triangleFile(
                        "[{'attributes': {'POSITION': 0}, 'material': 0,"
                                + " 'targets': [{'POSITION': 1}]},"
                                + " {'attributes': {'POSITION': 0}, 'targets': [{'POSITION': 1}]}]");
        GltfAccessors acc = new GltfAccessors("t.gltf", AT, root, null, null);
        List<String> warnings = new ArrayList<>();
        GltfReader.Materials materials = GltfReader.Materials.read(AT, root, acc, null, warnings);
        Transform mirror =
                Transform.trs(new double[3], new double[] {0, 0, 0, 1}, new double[] {-1, 1, 1});
        List<GltfScene.Instance> shown = List.of(new GltfScene.Instance(0, mirror, "/nodes/0", -1));

        GltfGeometry g =
                GltfGeometry.read(AT, root, acc, shown, materials, new HashSet<>(), warnings);

        assertEquals(3, g.vertexCount); // one block for both primitives
        assertEquals(1, g.blocks.size());
        assertSame(g.blocks.get(0), g.firstBlock.get(0));
        assertEquals(-1f, g.positions[3], 0f); // x mirrored
        assertTrue(g.needsNormals[0] && g.needsNormals[1] && g.needsNormals[2]);
        assertEquals(2, g.parts.size());
        assertEquals("skin", g.parts.get(0).material());
        assertEquals("default", g.parts.get(1).material());
        assertTrue(g.usesDefaultMaterial);
        assertEquals(
                List.of(0, 2, 1),
                List.of(g.parts.get(0).index(0), g.parts.get(0).index(1), g.parts.get(0).index(2)));
        assertNull(materials.uvTransforms.get("skin"));
        assertEquals(List.of(), warnings);

        // The targets stage reads only the blocks: the target's delta is mirrored like its block.
        List<MorphTarget> targets =
                GltfTargets.read(
                        AT,
                        acc,
                        g.blocks,
                        g.vertexCount,
                        1e-6f,
                        VrmExpressions.read(AT, root),
                        warnings);
        assertEquals(1, targets.size());
        assertEquals("up", targets.get(0).name());
        assertArrayEquals(new int[] {2}, targets.get(0).verticesView());
        assertArrayEquals(new float[] {0, 0, 0.5f}, targets.get(0).positionDeltasView(), 1e-6f);
    }

    @Test
    void theGeometryStageRefusesASceneWithoutTriangles() throws Exception {
        JsonNode root = triangleFile("[{'attributes': {'POSITION': 0}, 'mode': 1}]");
        GltfAccessors acc = new GltfAccessors("t.gltf", AT, root, null, null);
        List<String> warnings = new ArrayList<>();
        List<GltfScene.Instance> shown =
                List.of(new GltfScene.Instance(0, Transform.IDENTITY, "/meshes/0", -1));
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () ->
                                GltfGeometry.read(
                                        AT,
                                        root,
                                        acc,
                                        shown,
                                        GltfReader.Materials.read(AT, root, acc, null, warnings),
                                        new HashSet<>(),
                                        warnings));
        assertEquals(
                "t.gltf: no triangles to show (no mesh with a triangle primitive in the scene)",
                e.getMessage());
        assertEquals(
                List.of(
                        "t.gltf: /meshes/0/primitives/0: points or lines skipped (only triangles"
                                + " are drawn)"),
                warnings);
    }
}
