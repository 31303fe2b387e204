package org.mobiface.export.gltf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.util.ArrayList;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.format.TestHeads;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.export.ImageTextures;

/**
 * glTF's {@code material.doubleSided} (default false) through the writer and the reader: a
 * double-sided material is written with {@code "doubleSided": true}, a single-sided one without the
 * key, and each reads back as it was.
 */
class GltfDoubleSidedTest {
    private static final ObjectMapper JSON = new ObjectMapper();
    private static final MorphMesh HEAD = TestHeads.sphere(10, 12);

    @Test
    void theFlagSurvivesAWriteAndARead() throws Exception {
        for (boolean sides : new boolean[] {true, false}) {
            MorphMesh model = HEAD.withDoubleSided(sides);
            byte[] gltf = GltfWriter.gltf(model, ImageTextures.INSTANCE);
            for (JsonNode m : JSON.readTree(gltf).get("materials")) {
                if (sides) {
                    assertTrue(m.get("doubleSided").booleanValue(), m.toString());
                } else {
                    assertFalse(m.has("doubleSided"), "false is glTF's default: " + m);
                }
            }
            MorphMesh back =
                    GltfReader.read(
                            gltf, "sided.gltf", null, ImageTextures.INSTANCE, new ArrayList<>());
            assertEquals(2, back.base().materials().size());
            for (Material m : back.base().materials().values()) {
                assertEquals(sides, m.doubleSided(), m.name());
            }
        }
    }

    @Test
    void aMaterialWithoutTheKeyIsSingleSidedAndANonBooleanIsRefused() throws Exception {
        MorphMesh arkit =
                GltfReaderTest.read("arkit.gltf", new ArrayList<>()); // no doubleSided in it
        for (Material m : arkit.base().materials().values()) {
            assertFalse(m.doubleSided(), m.name());
        }
        InvalidInputException e =
                GltfReaderTest.failsEdited(
                        r -> GltfReaderTest.at(r, "materials", 0).put("doubleSided", "yes"));
        assertEquals("/materials/0/doubleSided", e.field());
    }
}
