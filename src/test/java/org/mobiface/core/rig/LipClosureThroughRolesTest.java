package org.mobiface.core.rig;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.mesh.FloatBlender;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.script.ScriptParser;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSets;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * Imported avatars keep their lips together at b/m/p under emotions that open the mouth, through
 * their roles (issue 9): synthetic avatars whose targets carry ARKit, Oculus and VRM names, with an
 * upper-lip vertex, a lower-lip vertex and a brow vertex that the targets move as those rigs do
 * (jawOpen, mouthOpen, mouthFunnel and mouthLowerDown part the lips; the Oculus visemes open or
 * close them). "Bob's big map of five vivid fjords" under surprise, fear and disgust, spoken by
 * FreeTTS with the oculus15 set, is bound and blended; at every frame inside a b/m/p phone the lip
 * vertices are within 0.5 mm. The ARKit surprise keeps its raised brows there.
 */
class LipClosureThroughRolesTest {
    private static final int UPPER = 0;
    private static final int LOWER = 1;
    private static final int BROW = 2;
    private static final int FPS = 30;

    private static final List<Utterance> SPOKEN = new ArrayList<>();
    private static FreeTTSSynthesizer synth;

    @BeforeAll
    static void speak() {
        synth = new FreeTTSSynthesizer(FreeTTSSynthesizer.DEFAULT_VOICE);
        synth.allocate();
        for (String e : new String[] {"surprise", "fear", "disgust"}) {
            String xml =
                    "<speech><" + e + ">Bob's big map of five vivid fjords.</" + e + "></speech>";
            SPOKEN.add(
                    synth.speak(ScriptParser.parse(e, xml.getBytes(StandardCharsets.UTF_8)), null));
        }
    }

    @AfterAll
    static void release() {
        synth.deallocate();
    }

    /** One named target moving the upper lip, lower lip and brow by (0, dy) each. */
    private static MorphTarget target(String name, double upper, double lower, double brow) {
        return new MorphTarget(
                name,
                new int[] {UPPER, LOWER, BROW},
                new float[] {0, (float) upper, 0, 0, (float) lower, 0, 0, (float) brow, 0},
                new float[9]);
    }

    private static MorphMesh avatar(List<MorphTarget> targets) {
        Mesh base =
                new Mesh(
                        new float[] {0, 0, 0, 0, 0, 0, 0, 0.05f, 0, 0.03f, 0, 0},
                        new float[] {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1},
                        new float[8],
                        List.of(new MeshPart("skin", "skin", new int[] {0, 3, 2, 1, 3, 2})),
                        List.of(
                                new Material(
                                        "skin", new float[] {1, 1, 1, 1}, new float[3], 0, null)),
                        Collections.emptyList());
        return new MorphMesh(base, targets, Collections.emptyList());
    }

    /** ARKit's shapes that matter here (the others move nothing a lip test sees). */
    private static List<MorphTarget> arkit() {
        List<MorphTarget> t = new ArrayList<>();
        t.add(target("jawOpen", 0, -0.020, 0));
        t.add(target("mouthOpen", 0.003, -0.010, 0));
        t.add(target("mouthFunnel", 0.004, -0.004, 0));
        t.add(target("mouthLowerDownLeft", 0, -0.003, 0));
        t.add(target("mouthLowerDownRight", 0, -0.003, 0));
        t.add(target("mouthUpperUpLeft", 0.002, 0, 0));
        t.add(target("mouthUpperUpRight", 0.002, 0, 0));
        t.add(target("browInnerUp", 0, 0, 0.006));
        t.add(target("browOuterUpLeft", 0, 0, 0.004));
        t.add(target("browOuterUpRight", 0, 0, 0.004));
        t.add(target("browDownLeft", 0, 0, -0.004));
        t.add(target("browDownRight", 0, 0, -0.004));
        for (String n :
                new String[] {
                    "mouthClose", "mouthPressLeft", "mouthPressRight", "mouthRollLower",
                    "mouthRollUpper", "mouthPucker", "mouthSmileLeft", "mouthSmileRight",
                    "mouthFrownLeft", "mouthFrownRight", "mouthStretchLeft", "mouthStretchRight",
                    "cheekSquintLeft", "cheekSquintRight", "eyeWideLeft", "eyeWideRight",
                    "eyeSquintLeft", "eyeSquintRight", "noseSneerLeft", "noseSneerRight",
                    "eyeBlinkLeft", "eyeBlinkRight", "tongueOut"
                }) {
            t.add(target(n, 0, 0, 0));
        }
        return t;
    }

    /** Oculus visemes as Ready Player Me avatars carry them beside the ARKit shapes. */
    private static List<MorphTarget> oculus() {
        List<MorphTarget> t = new ArrayList<>();
        t.add(target("viseme_sil", 0, 0, 0));
        t.add(target("viseme_PP", 0, 0, 0)); // lips pressed: together
        t.add(target("viseme_FF", 0, -0.002, 0));
        String[] open = {"TH", "DD", "kk", "CH", "SS", "nn", "RR", "aa", "E", "I", "O", "U"};
        for (int i = 0; i < open.length; i++) {
            t.add(target("viseme_" + open[i], 0.001, -0.004 - 0.001 * i, 0));
        }
        t.addAll(arkit());
        return t;
    }

    /** VRM 1.0 presets: whole-face expressions, "surprised" opens the mouth. */
    private static List<MorphTarget> vrm() {
        List<MorphTarget> t = new ArrayList<>();
        t.add(target("aa", 0.002, -0.015, 0));
        t.add(target("ih", 0.001, -0.005, 0));
        t.add(target("ou", 0.002, -0.006, 0));
        t.add(target("ee", 0.001, -0.006, 0));
        t.add(target("oh", 0.002, -0.010, 0));
        t.add(target("happy", 0, 0, 0.002));
        t.add(target("angry", 0, 0, -0.004));
        t.add(target("sad", 0, 0, 0.002));
        t.add(target("surprised", 0.002, -0.012, 0.008));
        t.add(target("blink", 0, 0, 0));
        return t;
    }

    /** Worst lip gap over the b/m/p frames, and the lowest brow there (metres). */
    private static double[] atClosures(MorphMesh model, RoleMapping mapping, Utterance u) {
        Performance p =
                Performance.of(u, VisemeSets.builtin("oculus15"), AnimationOptions.defaults());
        RiggedAnimation rig = new RiggedAnimation(p.animation(), model, mapping);
        float[] weights = new float[rig.targetCount()];
        FloatBlender blender = new FloatBlender(model);
        float[] pos = new float[3 * model.base().vertexCount()];
        double worstGap = 0;
        double lowestBrow = Double.MAX_VALUE;
        int frames = 0;
        for (TimedLabel ph : u.phones()) {
            String s = ph.label().toLowerCase(java.util.Locale.ROOT);
            if (!s.equals("b") && !s.equals("m") && !s.equals("p")) {
                continue;
            }
            double rate = u.sampleRate();
            for (int k = (int) Math.ceil(ph.start() / rate * FPS);
                    k / (double) FPS * rate < ph.end();
                    k++) {
                rig.evaluate(k / (double) FPS, weights);
                blender.blend(weights, pos, null);
                worstGap = Math.max(worstGap, Math.abs(pos[3 * UPPER + 1] - pos[3 * LOWER + 1]));
                if (k / (double) FPS > 0.3) { // past the emotion's onset ramp
                    lowestBrow = Math.min(lowestBrow, pos[3 * BROW + 1] - 0.05);
                }
                frames++;
            }
        }
        assertTrue(frames >= 8, "b/m/p frames: " + frames);
        return new double[] {worstGap, lowestBrow};
    }

    @Test
    void arkitAvatarKeepsItsLipsTogetherAndItsSurprisedBrows() {
        MorphMesh m = avatar(arkit());
        for (Utterance u : SPOKEN) {
            double[] r = atClosures(m, null, u);
            assertTrue(r[0] <= 0.0005, "ARKit lip gap at a closure: " + r[0]);
        }
        // surprise = browInnerUp + browOuterUp*... keeps its brows up while the lips close
        assertTrue(atClosures(m, null, SPOKEN.get(0))[1] > 0.002, "surprised brows at closures");
    }

    @Test
    void oculusAvatarKeepsItsLipsTogether() {
        MorphMesh m = avatar(oculus());
        assertEquals(TargetRoles.OCULUS15, TargetRoles.resolve(names(m), null).visemeSet());
        for (Utterance u : SPOKEN) {
            assertTrue(atClosures(m, null, u)[0] <= 0.0005, "Oculus lip gap at a closure");
        }
    }

    @Test
    void aUserRecipeWithMouthOpenFunnelAndLowerDownStillCloses() {
        RoleMapping mine =
                RoleMapping.parse(
                        "mine.roles",
                        "surprise = browInnerUp + mouthOpen*0.8 + jawOpen*0.3\n"
                                + "fear = browInnerUp*0.5 + mouthFunnel + mouthLowerDownLeft"
                                + " + mouthLowerDownRight\n"
                                + "disgust = browDownLeft + browDownRight + mouthUpperUpLeft"
                                + " + mouthUpperUpRight + mouthLowerDownLeft\n");
        MorphMesh m = avatar(arkit());
        TargetRoles roles = TargetRoles.resolve(names(m), mine);
        assertEquals(1, roles.ingredients("surpriseClosed").size(), "browInnerUp only");
        for (Utterance u : SPOKEN) {
            assertTrue(atClosures(m, mine, u)[0] <= 0.0005, "user recipe lip gap at a closure");
        }
    }

    @Test
    void vrmAvatarKeepsItsLipsTogetherByLettingSurprisedGiveWay() {
        MorphMesh m = avatar(vrm());
        TargetRoles roles = TargetRoles.resolve(names(m), null);
        assertTrue(roles.ingredients("surpriseClosed").isEmpty(), "surprised parts the lips");
        assertEquals("happy", roles.ingredients("joyClosed").get(0).name());
        assertTrue(atClosures(m, null, SPOKEN.get(0))[0] <= 0.0005, "VRM lip gap at a closure");
    }

    private static List<String> names(MorphMesh m) {
        List<String> n = new ArrayList<>();
        for (MorphTarget t : m.targets()) {
            n.add(t.name());
        }
        return n;
    }
}
