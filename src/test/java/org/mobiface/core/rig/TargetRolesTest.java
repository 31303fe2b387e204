package org.mobiface.core.rig;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;

class TargetRolesTest {
    static final List<String> OURS = new ArrayList<>();

    static {
        for (int i = 1; i <= 16; i++) {
            OURS.add("viseme" + i);
        }
        OURS.addAll(List.of("anger", "disgust", "joy", "fear", "surprise", "sadness", "blink"));
    }

    @Test
    void ourNamesResolveOneToOneWithNothingMissing() {
        TargetRoles r = TargetRoles.resolve(OURS, null);
        assertEquals(TargetRoles.TABLE1, r.visemeSet());
        assertEquals(List.of(), r.missingRoles());
        assertEquals(OURS.indexOf("joy"), r.ingredients("joy").get(0).target());
        assertEquals(1f, r.ingredients("joy").get(0).weight());
        assertTrue(r.ruleOf("joy").startsWith("mobiface.roles:"), r.ruleOf("joy"));
        assertTrue(r.message().startsWith("all roles present"), r.message());
    }

    @Test
    void missingRolesAreNamedWithWhatTheAnimationDoes() {
        List<String> names = new ArrayList<>(OURS);
        names.remove("blink");
        names.remove("fear");
        names.remove("viseme3");
        TargetRoles r = TargetRoles.resolve(names, null);
        assertEquals(List.of("viseme3", "fear", "blink"), r.missingRoles());
        assertTrue(r.message().contains("no blink target: eyes stay open"), r.message());
        assertTrue(r.message().contains("no fear target: fear is not shown"), r.message());
        assertTrue(r.message().contains("viseme set table1 lacks viseme3"), r.message());
        TargetRoles none = TargetRoles.resolve(List.of("hat"), null);
        assertNull(none.visemeSet());
        assertTrue(none.message().contains("the mouth does not move with speech"), none.message());
    }

    @Test
    void perEyeBlinksMakeTheBlinkRole() {
        TargetRoles r = TargetRoles.resolve(List.of("blinkLeft", "blinkRight"), null);
        assertEquals(2, r.ingredients("blink").size());
        assertEquals(0, r.ingredients("blinkLeft").get(0).target());
    }

    @Test
    void oculusNamesDriveTheOculus15Set() {
        List<String> names = new ArrayList<>();
        for (String v : "sil PP FF TH DD kk CH SS nn RR aa E ih O U".split(" ")) {
            names.add("viseme_" + v);
        }
        TargetRoles r = TargetRoles.resolve(names, null);
        assertEquals(TargetRoles.OCULUS15, r.visemeSet());
        assertEquals(names.indexOf("viseme_ih"), r.ingredients("viseme_I").get(0).target());
        assertEquals(
                List.of("anger", "disgust", "joy", "fear", "surprise", "sadness", "blink"),
                r.missingRoles());
    }

    @Test
    void arkitShapesComposeEmotionsByFacsRecipes() {
        List<String> names =
                List.of(
                        "cheekSquintLeft",
                        "cheekSquintRight",
                        "mouthSmileLeft",
                        "blendShape1.mouthSmileRight",
                        "eyeBlinkLeft",
                        "eyeBlinkRight",
                        "jawOpen",
                        "mouthFunnel");
        TargetRoles r = TargetRoles.resolve(names, null);
        assertEquals(4, r.ingredients("joy").size());
        assertEquals(3, r.ingredients("joy").get(3).target(), "matched after the last '.'");
        assertEquals(0.6f, r.ingredients("joy").get(0).weight(), 1e-6f);
        assertEquals(2, r.ingredients("blink").size());
        assertEquals(TargetRoles.OCULUS15, r.visemeSet(), "O from jawOpen + mouthFunnel");
        assertEquals(2, r.ingredients("viseme_O").size());
        assertTrue(r.missingRoles().contains("sadness"));
        assertTrue(r.ruleOf("joy").startsWith("arkit.roles:"));
    }

    /**
     * The upper-face roles (surpriseUpper, ...): a model's own target, a VRoid model's brow and eye
     * parts, else the emotion's recipe within roles/upper-face.txt; a whole-face emotion target has
     * no upper part (the neutral face), and an emotion the model lacks has no role at all.
     */
    @Test
    void upperFaceRolesAreTheEmotionsBrowsLidsAndCheeks() {
        List<String> arkit =
                List.of(
                        "browInnerUp",
                        "browOuterUpLeft",
                        "browOuterUpRight",
                        "eyeWideLeft",
                        "eyeWideRight",
                        "jawOpen",
                        "cheekSquintLeft",
                        "cheekSquintRight",
                        "mouthSmileLeft",
                        "mouthSmileRight");
        TargetRoles a = TargetRoles.resolve(arkit, null);
        assertEquals(
                "[browInnerUp*1.0, browOuterUpLeft*1.0, browOuterUpRight*1.0, eyeWideLeft*1.0,"
                        + " eyeWideRight*1.0]",
                a.ingredients("surpriseUpper").toString());
        assertEquals(
                "[cheekSquintLeft*0.6, cheekSquintRight*0.6]",
                a.ingredients("joyUpper").toString());
        assertTrue(
                a.ruleOf("joyUpper").endsWith("within roles/upper-face.txt"), a.ruleOf("joyUpper"));
        assertNull(a.ingredients("angerUpper"), "no anger, no anger part");

        List<String> ours = new ArrayList<>(OURS);
        TargetRoles whole = TargetRoles.resolve(ours, null);
        assertTrue(whole.ingredients("joyUpper").isEmpty(), "a whole-face joy has no split");
        ours.add("joyUpper");
        TargetRoles own = TargetRoles.resolve(ours, null);
        assertEquals("joyUpper", own.ingredients("joyUpper").get(0).name());

        TargetRoles vroid =
                TargetRoles.resolve(List.of("Fcl_ALL_Joy", "Fcl_BRW_Joy", "Fcl_EYE_Joy"), null);
        assertEquals(
                "[Fcl_BRW_Joy*1.0, Fcl_EYE_Joy*1.0]", vroid.ingredients("joyUpper").toString());
        TargetRoles vrm1 = TargetRoles.resolve(List.of("happy", "surprised"), null);
        assertTrue(vrm1.ingredients("joyUpper").isEmpty(), "VRM's happy is the whole face");
    }

    @Test
    void vrmPresetsMapToRoles() {
        TargetRoles v0 =
                TargetRoles.resolve(
                        List.of(
                                "A",
                                "I",
                                "U",
                                "E",
                                "O",
                                "Blink",
                                "Blink_L",
                                "Blink_R",
                                "Joy",
                                "Angry",
                                "Sorrow",
                                "Fun",
                                "Surprised"),
                        null);
        // VRM's own five vowels (vrm5), not Oculus visemes composed of them.
        assertEquals(TargetRoles.VRM5, v0.visemeSet());
        assertEquals("vrm5", v0.autoVisemes());
        assertTrue(v0.autoVisemesReason().contains("5 of VRM's 5 vowel presets"));
        assertEquals(0, v0.ingredients("aa").get(0).target());
        assertEquals(0, v0.ingredients("viseme_aa").get(0).target(), "for --visemes oculus15");
        assertEquals(8, v0.ingredients("joy").get(0).target(), "Joy before Fun");
        assertEquals(9, v0.ingredients("anger").get(0).target());
        assertEquals(10, v0.ingredients("sadness").get(0).target());
        assertEquals(5, v0.ingredients("blink").get(0).target());
        assertEquals(6, v0.ingredients("blinkLeft").get(0).target());
        assertEquals(List.of("disgust", "fear"), v0.missingRoles());
        assertTrue(!v0.missingRoles().contains("viseme_sil"), "silence is the neutral face");
        TargetRoles v1 =
                TargetRoles.resolve(
                        List.of(
                                "aa",
                                "ih",
                                "ou",
                                "ee",
                                "oh",
                                "blink",
                                "blinkLeft",
                                "blinkRight",
                                "happy",
                                "angry",
                                "sad",
                                "relaxed",
                                "surprised"),
                        null);
        assertEquals(TargetRoles.VRM5, v1.visemeSet());
        assertEquals(2, v1.ingredients("ou").get(0).target());
        assertEquals(2, v1.ingredients("viseme_U").get(0).target());
        assertEquals(8, v1.ingredients("joy").get(0).target());
        assertEquals(10, v1.ingredients("sadness").get(0).target());
        assertEquals(12, v1.ingredients("surprise").get(0).target());
    }

    @Test
    void userMappingComesFirstAndCoversOtherNames() {
        RoleMapping mine =
                RoleMapping.parse(
                        "my.roles",
                        """
                # my rig
                joy = Smile * 0.8 + "Cheek Raise"   # both
                blink = Eyes_Closed
                viseme_aa = viseme_aa*0.5
                """);
        TargetRoles r =
                TargetRoles.resolve(
                        List.of("Smile", "Cheek Raise", "Eyes_Closed", "viseme_aa"), mine);
        assertEquals(0.8f, r.ingredients("joy").get(0).weight(), 1e-6f);
        assertEquals(1, r.ingredients("joy").get(1).target());
        assertEquals(2, r.ingredients("blink").get(0).target());
        assertEquals(0.5f, r.ingredients("viseme_aa").get(0).weight(), 1e-6f);
        assertEquals("my.roles:2", r.ruleOf("joy"));
    }

    @Test
    void badMappingLinesNameFileAndLine() {
        String[] bad = {
            "joy Smile",
            "joy = Smile * x",
            "joy = Smile * 99",
            "joy = \"Smile",
            "bad role! = Smile",
            "joy = Smile + + Frown",
            "joy = Smile * NaN"
        };
        for (String b : bad) {
            InvalidInputException e =
                    assertThrows(
                            InvalidInputException.class,
                            () -> RoleMapping.parse("m.roles", "# c\n" + b));
            assertEquals("m.roles", e.source());
            assertEquals(2, e.line(), b);
        }
    }

    @Test
    void builtInTablesParse() {
        for (String t : RoleMapping.BUILT_IN) {
            assertTrue(RoleMapping.builtIn(t).rules().size() > 5, t);
        }
    }
}
