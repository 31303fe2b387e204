package org.mobiface.emulator.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.ShortBuffer;
import org.junit.jupiter.api.parallel.Isolated;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.DrawList;

/** The W key's wireframe on both pipelines, offscreen (run under xvfb-run -a). */
@Isolated
class WireframeTest {
    private static final MorphMesh HEAD = ProceduralHead.build();

    @ParameterizedTest
    @EnumSource(GlApi.class)
    void drawsTheEdgesAsLinesAndGoesBackToFilled(GlApi api) {
        try (OffscreenRenderer r = OffscreenRenderer.open(HEAD, api, 240, 320, 0)) {
            float[] pose = {0, 0};
            int filled = ImageMeasures.foregroundCount(r.render(pose));
            r.setWireframe(true);
            BufferedImage wire = r.render(pose);
            ImageMeasures.save(wire, "wireframe-" + api.id());
            int lines = ImageMeasures.foregroundCount(wire);
            assertTrue(lines > 2000, api + ": lines drawn: " + lines);
            assertTrue(lines < filled * 0.8, api + ": lines " + lines + " vs filled " + filled);
            r.setWireframe(false);
            assertEquals(filled, ImageMeasures.foregroundCount(r.render(pose)), api + ": filled");
        }
    }

    @org.junit.jupiter.api.Test
    void theEdgeListHasEachEdgeOnce() {
        DrawList list = new DrawList(HEAD.base());
        ShortBuffer lines = list.lineIndices();
        java.util.Set<Long> seen = new java.util.HashSet<>();
        for (int i = 0; i < lines.limit(); i += 2) {
            int a = lines.get(i) & 0xFFFF;
            int b = lines.get(i + 1) & 0xFFFF;
            assertTrue(seen.add((long) Math.min(a, b) << 32 | Math.max(a, b)), "edge twice");
        }
        // A closed triangle mesh has 3/2 edges per triangle; the index-level list may have more
        // (seams), never fewer.
        assertTrue(seen.size() >= HEAD.base().triangleCount() * 3 / 2 - 64, "" + seen.size());
    }
}
