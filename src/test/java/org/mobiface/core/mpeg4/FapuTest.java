package org.mobiface.core.mpeg4;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.mesh.MorphMesh;

class FapuTest {
    @Test
    void unitsOfTheDefaultHeadAreThoseOfAnAdultFace() {
        MorphMesh head = DefaultHead.generate();
        Fapu f = Fapu.of(head);
        assertTrue(f.es0() > 0.058 && f.es0() < 0.070, "ES0 " + f.es0());
        assertTrue(f.irisd0() > 0.007 && f.irisd0() < 0.012, "IRISD0 " + f.irisd0());
        assertTrue(f.ens0() > 0.040 && f.ens0() < 0.065, "ENS0 " + f.ens0());
        assertTrue(f.mns0() > 0.015 && f.mns0() < 0.028, "MNS0 " + f.mns0());
        assertTrue(f.mw0() > 0.042 && f.mw0() < 0.058, "MW0 " + f.mw0());
        assertEquals(f.mw0() / 1024, f.unit(Fapu.Unit.MW), 1e-15);
        assertEquals(f.irisd0(), f.distance(Fapu.Unit.IRISD), 0);
    }

    @Test
    void distancesComeFromTheFeaturePoints() {
        float[] p = {0, 0, 0, 3, 4, 0};
        assertEquals(5, Fapu.distance(p, 0, 1), 1e-9);
    }
}
