package org.mobiface.android;

import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.Test;
import org.junit.runner.RunWith;
import org.mobiface.core.mesh.MorphMesh;
import org.robolectric.RobolectricTestRunner;
import org.robolectric.annotation.Config;

/**
 * The phone draws each part as its material's sidedness says (the handset level's file, a version 2
 * {@code .mfm}): before each part's draw call the shared frame code enables back-face culling and
 * one-sided lighting for the single-sided skin, eyes and tongue, and disables both for the
 * double-sided teeth, mouth cavity and eye sockets; with every material double-sided, as a version
 * 1 file reads, only the closed eyes and tongue are culled. Driven through the ES 1.1 renderer
 * (recording GL11); the ES 2.0 renderer runs the same {@code FaceFrameRenderer} loop and passes the
 * same decision to its {@code uTwoSided} uniform.
 */
@RunWith(RobolectricTestRunner.class)
@Config(sdk = 35)
public class SidedPartsTest {
    private static final int CULL_FACE = 2884;
    private static final int LIGHT_MODEL_TWO_SIDE = 2898;

    /** Per draw call, in order: "part:cull,twoSidedLight". */
    private static List<String> sides(MorphMesh model) {
        RecordingGl rec = new RecordingGl();
        Es11FaceRenderer r = new Es11FaceRenderer(model);
        r.use(rec.gl);
        r.init();
        rec.calls.clear();
        r.draw(Models.pose(model), 240, 320);
        List<String> out = new ArrayList<>();
        String cull = "?";
        String light = "?";
        int part = 0;
        for (String c : rec.calls) {
            if (c.equals("glEnable(" + CULL_FACE + ")")) {
                cull = "cull";
            } else if (c.equals("glDisable(" + CULL_FACE + ")")) {
                cull = "both";
            } else if (c.startsWith("glLightModelf(" + LIGHT_MODEL_TWO_SIDE + ", ")) {
                light = c.endsWith("1.0000)") ? "twoSided" : "oneSided";
            } else if (c.startsWith("glDrawElements(4, ")) {
                out.add(model.base().parts().get(part++).name() + ":" + cull + "," + light);
            }
        }
        return out;
    }

    @Test
    public void eachPartIsCulledAndLitAsItsMaterialSays() throws Exception {
        MorphMesh level = Models.level(922);
        assertEquals(
                List.of(
                        "skin:cull,oneSided",
                        "mouth:both,twoSided",
                        "teeth:both,twoSided",
                        "tongue:cull,oneSided",
                        "eyes:cull,oneSided",
                        "eyeSockets:both,twoSided"),
                sides(level));
        List<String> doubleSided = sides(level.withDoubleSided(true));
        assertTrue(doubleSided.toString(), doubleSided.contains("skin:both,twoSided"));
        assertTrue(doubleSided.toString(), doubleSided.contains("eyes:cull,oneSided"));
    }
}
