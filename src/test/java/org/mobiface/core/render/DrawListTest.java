package org.mobiface.core.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.emulator.gl.ProceduralHead;

class DrawListTest {
    @Test
    void closedPartsAreCulledAndTexturesGetSlots() {
        DrawList d = new DrawList(ProceduralHead.build().base());
        DrawList.Range[] r = d.ranges();
        assertEquals("skin", r[0].part());
        assertTrue(r[0].cull(), "the ellipsoid is closed despite its UV seam and poles");
        assertTrue(r[1].cull(), "two closed eyeballs make a closed part");
        assertEquals(0, r[0].textureSlot());
        assertEquals(-1, r[1].textureSlot());
        assertArrayEquals(new String[] {"skinTexture"}, d.textureNames());
        assertEquals(r[0].count(), r[1].first());
        assertEquals(r[0].count() + r[1].count(), d.indices().remaining());
    }

    /** A single quad of one material: every edge but the diagonal is used once, so it is open. */
    private static Mesh quad(Material m) {
        return new Mesh(
                new float[] {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0},
                new float[] {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1},
                new float[8],
                List.of(new MeshPart("mask", m.name(), new int[] {0, 1, 2, 0, 2, 3})),
                List.of(m),
                List.of());
    }

    @Test
    void anOpenPartIsDrawnTwoFaced() {
        Material m = new Material("m", new float[] {1, 1, 1, 1}, new float[3], 1, "gone");
        DrawList d = new DrawList(quad(m));
        assertFalse(d.ranges()[0].cull());
        assertEquals(-1, d.ranges()[0].textureSlot(), "a missing texture draws untextured");
    }

    @Test
    void aSingleSidedOpenPartIsCulledADoubleSidedClosedOneToo() {
        Material m = new Material("m", new float[] {1, 1, 1, 1}, new float[3], 1, null, false);
        assertTrue(new DrawList(quad(m)).ranges()[0].cull(), "single-sided: culled though open");
        Mesh closed = ProceduralHead.build().withDoubleSided(true).base();
        assertTrue(new DrawList(closed).ranges()[0].cull(), "closed: culled though double-sided");
    }

    /**
     * The default head says which of its parts are seen from one side only (DefaultHead's
     * materials): the skin is culled although it is open at the eyes and the mouth; the open parts
     * seen from inside or from both sides are drawn two-faced.
     */
    @Test
    void theDefaultHeadCullsItsSkinAndKeepsItsInsidePartsTwoFaced() {
        java.util.Map<String, Boolean> cull = new java.util.TreeMap<>();
        for (DrawList.Range r : new DrawList(DefaultHead.generateUntextured().base()).ranges()) {
            cull.put(r.part(), r.cull());
        }
        assertEquals(
                "{eyeSockets=false, eyes=true, mouth=false, skin=true, teeth=false, tongue=true}",
                cull.toString());
        java.util.Map<String, Boolean> before = new java.util.TreeMap<>();
        Mesh doubleSided = DefaultHead.generateUntextured().withDoubleSided(true).base();
        for (DrawList.Range r : new DrawList(doubleSided).ranges()) {
            before.put(r.part(), r.cull());
        }
        assertEquals(false, before.get("skin"), "the skin alone is an open surface");
    }

    @Test
    void refusesMoreVerticesThanSixteenBitIndicesReach() {
        int n = 65537;
        Mesh big =
                new Mesh(
                        new float[n * 3],
                        new float[n * 3],
                        new float[n * 2],
                        new ArrayList<>(),
                        List.of(),
                        List.of());
        InvalidInputException e =
                assertThrows(InvalidInputException.class, () -> new DrawList(big));
        assertTrue(e.getMessage().contains("65536"), e.getMessage());
        assertFalse(e.getMessage().contains("\n"));
        assertEquals(1, Arrays.asList(e.getMessage().split("\n")).size());
    }
}
