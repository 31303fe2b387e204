package org.mobiface.export;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.rig.TargetBinding;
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
 * on the incisors). Renewed again for issue 9's upper face: the six upper-face roles ({@code
 * joyUpper}, ...) join every frame's weights, non-zero where an emotion meets speech; every other
 * weight and the mouth are as before. To renew it after an intended change, run the test with
 * {@code -Dmobiface.updateGoldens=true} (it rewrites
 * src/test/resources/org/mobiface/export/paper-scripted.timeline.json and fails), look at the diff
 * and say why in the commit.
 */
class GoldenTimelineTest {
    private static final String GOLDEN = "paper-scripted.timeline.json";

    @Test
    void thePaperSamplesTimelineIsByteForByteTheGolden() throws Exception {
        Performance p = paper();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        new TimelineWriter(p, 30, new MouthOfModel(DefaultHead.generate()))
                .writeJson(out, "scripted");
        if (Boolean.getBoolean("mobiface.updateGoldens")) {
            Files.write(
                    Paths.get("src/test/resources/org/mobiface/export", GOLDEN), out.toByteArray());
            fail("not checked: -Dmobiface.updateGoldens=true rewrote " + GOLDEN);
        }
        byte[] golden;
        try (InputStream in = getClass().getResourceAsStream(GOLDEN)) {
            assertNotNull(in, "golden timeline missing from the test resources");
            golden = in.readAllBytes();
        }
        // As text, so a failure shows the first differing frame.
        assertEquals(
                new String(golden, StandardCharsets.UTF_8),
                new String(out.toByteArray(), StandardCharsets.UTF_8));
    }

    /**
     * A frame's weights are written as one raw value (TimelineWriter.writeFrames), so the names are
     * quoted there, not by the generator: a model's target names that JSON must escape (a quote, a
     * backslash, a control character) and non-ASCII ones come back exactly, in order, in every
     * frame, each with a number.
     */
    @Test
    void weightNamesThatJsonMustEscapeComeBackExactly() throws Exception {
        List<String> names =
                List.of(
                        "quote\"d",
                        "back\\slash",
                        "bell\u0007",
                        "Mund auf \u00e9 \ud83d\ude00",
                        "viseme2");
        MorphMesh head = DefaultHead.generate();
        List<MorphTarget> targets = new ArrayList<>();
        for (String n : names) {
            targets.add(new MorphTarget(n, new int[0], new float[0], new float[0]));
        }
        MorphMesh model = new MorphMesh(head.base(), targets, List.of());
        Performance p = paper();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        new TimelineWriter(p, 30, null)
                .keyedBy(names, new TargetBinding(p.animation().targetNames(), model))
                .writeJson(out, "scripted");
        com.fasterxml.jackson.databind.JsonNode frames =
                new com.fasterxml.jackson.databind.ObjectMapper()
                        .readTree(out.toByteArray())
                        .get("frames");
        assertEquals(p.frameCount(30), frames.size());
        for (com.fasterxml.jackson.databind.JsonNode f : frames) {
            List<String> keys = new ArrayList<>();
            f.get("weights").fieldNames().forEachRemaining(keys::add);
            assertEquals(names, keys);
            for (String n : names) {
                assertTrue(f.get("weights").get(n).isNumber(), n);
            }
        }
    }

    private static Performance paper() throws Exception {
        ScriptedSynthesizer synth = new ScriptedSynthesizer();
        synth.allocate();
        return Performance.of(
                synth.speak(
                        ScriptParser.parse(
                                "paper.xml", Files.readAllBytes(Paths.get("examples/paper.xml"))),
                        null),
                VisemeSets.builtin(VisemeSets.DEFAULT),
                AnimationOptions.defaults());
    }
}
