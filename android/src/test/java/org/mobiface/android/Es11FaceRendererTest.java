package org.mobiface.android;

import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.List;
import javax.microedition.khronos.opengles.GL10;
import org.junit.Test;
import org.junit.runner.RunWith;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.DrawList;
import org.robolectric.RobolectricTestRunner;
import org.robolectric.annotation.Config;

/**
 * The ES 1.1 renderer driven directly (Robolectric's GLSurfaceView runs no GL thread) against a
 * recording GL11, on the handset level of the default head.
 */
@RunWith(RobolectricTestRunner.class)
@Config(sdk = 35)
public class Es11FaceRendererTest {
    private static List<String> frame(MorphMesh model, RecordingGl rec) {
        Es11FaceRenderer r = new Es11FaceRenderer(model);
        r.use(rec.gl);
        rec.calls.add("init");
        r.init();
        rec.calls.add("frame");
        r.draw(Models.pose(model), 240, 320);
        rec.calls.add("end");
        return rec.calls;
    }

    @Test
    public void arraysAreGlFixedOneDrawPerPartBuffersSizedByTheLevelsVertices() throws Exception {
        MorphMesh model = Models.level(922);
        RecordingGl rec = new RecordingGl();
        frame(model, rec);
        int v = model.base().vertexCount();

        assertEquals(
                List.of("glVertexPointer(3, " + GL10.GL_FIXED + ", 0, 0)"),
                rec.named("glVertexPointer"));
        assertEquals(
                List.of("glNormalPointer(" + GL10.GL_FIXED + ", 0, " + v * 3 * 4 + ")"),
                rec.named("glNormalPointer"));
        assertEquals(
                List.of("glTexCoordPointer(2, " + GL10.GL_FIXED + ", 0, 0)"),
                rec.named("glTexCoordPointer"));

        DrawList.Range[] parts = new DrawList(model.base()).ranges();
        List<String> draws = rec.named("glDrawElements");
        assertEquals(model.base().parts().size(), parts.length);
        assertEquals("one draw call per part", parts.length, draws.size());
        for (int i = 0; i < parts.length; i++) {
            assertEquals(
                    "glDrawElements(4, "
                            + parts[i].count()
                            + ", "
                            + GL10.GL_UNSIGNED_SHORT
                            + ", "
                            + parts[i].first() * 2
                            + ")",
                    draws.get(i));
        }

        // The dynamic VBO: positions then normals, 3 ints of 16.16 each per vertex.
        assertTrue(rec.calls.contains("glBufferData(34962, " + v * 6 * 4 + ", null, 35048)"));
        assertEquals(
                List.of("glBufferSubData(34962, 0, " + v * 6 * 4 + ", buffer:" + v * 6 + ")"),
                rec.named("glBufferSubData"));
        assertTrue(
                "texture coordinates: 2 per vertex",
                rec.calls.contains(
                        "glBufferData(34962, " + v * 2 * 4 + ", buffer:" + v * 2 + ", 35044)"));
    }

    @Test
    public void callsMatchTheDesktopEs1RenderersForTheSamePose() throws Exception {
        List<String> calls = frame(Models.level(922), new RecordingGl());
        String golden =
                new String(
                        Files.readAllBytes(
                                Models.home()
                                        .resolve(
                                                "src/test/resources/org/mobiface/emulator/gl/golden/es1-calls-922.txt")),
                        StandardCharsets.UTF_8);
        // The desktop's recording (Es1CallSequenceTest keeps it true to the JOGL renderer).
        assertEquals(golden, String.join("\n", calls) + "\n");
    }
}
