package org.mobiface.export;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;

import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Paths;
import org.junit.jupiter.api.Test;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.script.ScriptParser;
import org.mobiface.core.speech.ScriptedSynthesizer;
import org.mobiface.core.viseme.VisemeSets;

/**
 * The timeline of the paper's sample is byte for byte the golden one: every frame's weights and the
 * mouth measured on the default head (binding, blend of the lip points, metrics) as the code wrote
 * them before the package refactor of issue 8. The speech comes from the deterministic scripted
 * synthesizer, so the golden does not depend on FreeTTS's build. With the golden images and the
 * assets manifest this proves the refactor changed no output.
 *
 * <p>The golden is the pre-refactor output (main at the start of issue 8) with one intended
 * difference: at 0.5 s the mouth's open reads 0.2822, not 0.2823, because the mouth is now blended
 * by the core's blender, which skips weights below 2^-16 as the renderers' blend always did
 * (viseme15 is 3.5e-6 there); the timeline now measures the face that is drawn. Renewed once since,
 * for issue 9 (speech owns the mouth): the six lips-together roles ({@code joyClosed}, ...) join
 * every frame's weights, and only the frames in and around the b, m, f and v phones changed (the
 * contact held over the whole phone, the emotion's share moved to its variant, viseme8's lower lip
 * on the incisors). To renew it after an intended change, write the new timeline over
 * src/test/resources/org/mobiface/export/paper-scripted.timeline.json and say why in the commit.
 */
class GoldenTimelineTest {
    @Test
    void thePaperSamplesTimelineIsByteForByteTheGolden() throws Exception {
        ScriptedSynthesizer synth = new ScriptedSynthesizer();
        synth.allocate();
        Performance p =
                Performance.of(
                        synth.speak(
                                ScriptParser.parse(
                                        "paper.xml",
                                        Files.readAllBytes(Paths.get("examples/paper.xml"))),
                                null),
                        VisemeSets.builtin(VisemeSets.DEFAULT),
                        AnimationOptions.defaults());
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        new TimelineWriter(p, 30, new MouthOfModel(DefaultHead.generate()))
                .writeJson(out, "scripted");
        byte[] golden;
        try (InputStream in = getClass().getResourceAsStream("paper-scripted.timeline.json")) {
            assertNotNull(in, "golden timeline missing from the test resources");
            golden = in.readAllBytes();
        }
        // As text, so a failure shows the first differing frame.
        assertEquals(
                new String(golden, StandardCharsets.UTF_8),
                new String(out.toByteArray(), StandardCharsets.UTF_8));
    }
}
