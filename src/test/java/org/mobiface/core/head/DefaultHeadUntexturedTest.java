package org.mobiface.core.head;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;

/**
 * The untextured head (what the timeline measures the mouth on) is the textured one without its
 * textures: every array bit for bit, so a measurement on it is the same number.
 */
class DefaultHeadUntexturedTest {
    @Test
    void isTheDefaultHeadBitForBitWithoutTheTextures() {
        MorphMesh full = DefaultHead.generate();
        MorphMesh shape = DefaultHead.generateUntextured();
        assertFalse(full.base().textures().isEmpty());
        assertTrue(shape.base().textures().isEmpty());
        assertArrayEquals(full.base().positionsView(), shape.base().positionsView());
        assertArrayEquals(full.base().normalsView(), shape.base().normalsView());
        assertArrayEquals(full.base().texCoords(), shape.base().texCoords());
        assertEquals(full.base().parts().size(), shape.base().parts().size());
        for (int p = 0; p < full.base().parts().size(); p++) {
            assertEquals(full.base().parts().get(p).name(), shape.base().parts().get(p).name());
            assertArrayEquals(
                    full.base().parts().get(p).indices(), shape.base().parts().get(p).indices());
        }
        assertEquals(full.base().materials().keySet(), shape.base().materials().keySet());
        assertEquals(full.targets().size(), shape.targets().size());
        for (int t = 0; t < full.targets().size(); t++) {
            MorphTarget a = full.targets().get(t);
            MorphTarget b = shape.targets().get(t);
            assertEquals(a.name(), b.name());
            assertArrayEquals(a.verticesView(), b.verticesView(), a.name());
            assertArrayEquals(a.positionDeltasView(), b.positionDeltasView(), a.name());
            assertArrayEquals(a.normalDeltasView(), b.normalDeltasView(), a.name());
        }
        assertEquals(full.featurePoints().keySet(), shape.featurePoints().keySet());
        for (FeaturePoint fp : full.featurePoints().values()) {
            assertEquals(fp.vertex(), shape.featurePoints().get(fp.id()).vertex(), fp.id());
        }
    }
}
