package org.mobiface.export;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.BlendMode;
import org.mobiface.core.anim.FaceAnimation;
import org.mobiface.core.anim.InterpolationMode;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.script.ScriptParser;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSet;
import org.mobiface.core.viseme.VisemeSets;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * Speech owns the lips under every emotion, on the default head's geometry (issue 9): "Bob's big
 * map of five vivid fjords", spoken by FreeTTS under each of the six emotions at 1.0 and 0.5 and
 * once with overlapping spans, keeps the lips closed (open ≤ 0.05 MNS0, and ≤ 0.02 at worst) at
 * every 30 fps frame inside a b, m or p phone and the lower lip within 1 mm of the upper incisors
 * (9.10) at every frame inside an f or v, under both blend modes, coarticulated and smooth, at the
 * master and the shipped 922- and 304-triangle levels. Linear keeps the paper's equations; it is
 * reported, and wherever its keyframes close the lips (viseme3 at 1) emotion no longer opens them.
 * The emotion still shows at a closure: joy's corners up and sadness's down against neutral,
 * surprise's brows up.
 */
class LipContactsTest {
    static final String SENTENCE = "Bob's big map of five vivid fjords.";
    static final String[] EMOTIONS = {"anger", "disgust", "joy", "fear", "surprise", "sadness"};
    static final int FPS = 30;

    private static final Map<String, Utterance> SPOKEN = new LinkedHashMap<>();
    private static final List<MorphMesh> LEVELS = new ArrayList<>();
    private static final List<String> LEVEL_NAMES = new ArrayList<>();
    private static final VisemeSet SET = VisemeSets.builtin(VisemeSets.DEFAULT);
    private static FreeTTSSynthesizer synth;

    @BeforeAll
    static void speakAndLoad() throws Exception {
        synth = new FreeTTSSynthesizer(FreeTTSSynthesizer.DEFAULT_VOICE);
        synth.allocate();
        for (String e : EMOTIONS) {
            for (String i : new String[] {"1.0", "0.5"}) {
                speak(
                        e + " " + i,
                        "<" + e + " intensity=\"" + i + "\">" + SENTENCE + "</" + e + ">");
            }
        }
        speak(
                "overlapping",
                "<surprise intensity=\"0.8\">Bob's big <fear intensity=\"0.7\">map of five</fear>"
                        + " <disgust>vivid</disgust> fjords.</surprise>");
        speak("neutral", SENTENCE);
        LEVELS.add(DefaultHead.generate());
        LEVEL_NAMES.add("master");
        for (int lod : new int[] {922, 304}) {
            LEVELS.add(
                    ModelFiles.read(
                            Path.of("assets", "lod", "default-head-" + lod + ".mfm"),
                            new ArrayList<>()));
            LEVEL_NAMES.add(Integer.toString(lod));
        }
    }

    @AfterAll
    static void release() {
        synth.deallocate();
    }

    private static void speak(String name, String body) {
        String xml = "<speech>" + body + "</speech>";
        SPOKEN.put(
                name,
                synth.speak(ScriptParser.parse(name, xml.getBytes(StandardCharsets.UTF_8)), null));
    }

    private static Performance perform(String name, InterpolationMode i, BlendMode b) {
        return Performance.of(
                SPOKEN.get(name),
                SET,
                AnimationOptions.builder().interpolation(i).blend(b).build());
    }

    @Test
    void everyClosureAndContactHoldsUnderEveryEmotionModeAndLevel() {
        StringBuilder failures = new StringBuilder();
        int measured = 0;
        for (String name : SPOKEN.keySet()) {
            for (InterpolationMode i :
                    new InterpolationMode[] {
                        InterpolationMode.COARTICULATED, InterpolationMode.SMOOTH
                    }) {
                for (BlendMode b : BlendMode.values()) {
                    Performance p = perform(name, i, b);
                    for (int l = 0; l < LEVELS.size(); l++) {
                        LipContacts c = LipContacts.measure(p, LEVELS.get(l), FPS);
                        assertTrue(c.closures.frames >= 8 && c.contacts.frames >= 6, name);
                        if (c.closures.framesMet != c.closures.frames
                                || c.contacts.framesMet != c.contacts.frames
                                || c.closures.worst > 0.02) {
                            failures.append(
                                    String.format(
                                            Locale.ROOT,
                                            "%s %s %s %s: closures %s (worst %.3f), contacts %s"
                                                    + " (worst %.2f mm)%n",
                                            name,
                                            i.cliName(),
                                            b.cliName(),
                                            LEVEL_NAMES.get(l),
                                            c.closures,
                                            c.closures.worst,
                                            c.contacts,
                                            1000 * c.contacts.worst));
                        }
                        measured++;
                    }
                }
            }
        }
        assertEquals(14 * 2 * 2 * 3, measured);
        assertEquals("", failures.toString());
    }

    /**
     * Linear is the paper's equations 1 and 2: between keyframes the mouth is between shapes, so
     * most frames of a short b/m/p are not closed; the share is reported. Where the keyframes do
     * close the lips (viseme3 ≥ 0.99), no emotion holds them apart any more.
     */
    @Test
    void linearClosesWhereverItsKeyframesCloseAndReportsItsShare() {
        MorphMesh head = LEVELS.get(0);
        StringBuilder report = new StringBuilder();
        int atKeys = 0;
        for (String name : SPOKEN.keySet()) {
            for (BlendMode b : BlendMode.values()) {
                Performance p = perform(name, InterpolationMode.LINEAR, b);
                LipContacts c = LipContacts.measure(p, head, FPS);
                report.append(name).append(' ').append(b.cliName()).append(": ");
                report.append(c.closures).append("\n");
                FaceAnimation a = p.animation();
                int v3 = a.targetIndex("viseme3");
                float[] w = new float[a.targetCount()];
                MouthOfModel mouth = new MouthOfModel(head);
                for (double t = 0; t < a.durationSeconds(); t += 0.002) {
                    a.evaluate(t, w);
                    if (w[v3] >= 0.99f) {
                        mouth.pose(a.targetNames(), w);
                        assertTrue(
                                mouth.open() <= 0.05,
                                name + " " + b.cliName() + " at " + t + ": " + mouth.open());
                        atKeys++;
                    }
                }
            }
        }
        System.out.print("linear b/m/p frames closed:\n" + report);
        assertTrue(atKeys > 20, "keyframe closures seen: " + atKeys);
    }

    /** Frame times inside b/m/p phones of an utterance. */
    private static List<Double> closureFrames(Utterance u) {
        List<Double> out = new ArrayList<>();
        double rate = u.sampleRate();
        for (TimedLabel ph : u.phones()) {
            if (LipContacts.bilabial(ph.label())) {
                for (int k = (int) Math.ceil(ph.start() / rate * FPS);
                        k / (double) FPS * rate < ph.end();
                        k++) {
                    out.add(k / (double) FPS);
                }
            }
        }
        return out;
    }

    /** The probed point's height at time t of the named utterance under the defaults. */
    private static double height(String name, double t, String point) {
        Performance p = perform(name, InterpolationMode.COARTICULATED, BlendMode.LAYERED);
        FaceAnimation a = p.animation();
        float[] w = new float[a.targetCount()];
        a.evaluate(t, w);
        MouthOfModel m = new MouthOfModel(LEVELS.get(0), "4.3", "4.4");
        m.pose(a.targetNames(), w);
        return m.coordinate(point, 1);
    }

    @Test
    void theEmotionStillShowsAtClosures() {
        // The utterances differ in timing a little, so each is compared with neutral at its own
        // closure frames, neutral being evaluated at the same time (its mouth is closed or at rest
        // there too: corners and brows at rest).
        double rest83 = LEVELS.get(0).base().positionsView()[3 * corner() + 1];
        int checked = 0;
        for (String emotion : new String[] {"joy 1.0", "sadness 1.0", "surprise 1.0"}) {
            for (double t : closureFrames(SPOKEN.get(emotion))) {
                if (t < 0.3) {
                    continue; // the emotion's onset ramp
                }
                double corners = height(emotion, t, "8.3") + height(emotion, t, "8.4");
                double brows = height(emotion, t, "4.3") + height(emotion, t, "4.4");
                double neutralBrows = height("neutral", t, "4.3") + height("neutral", t, "4.4");
                String at = emotion + " at " + t;
                switch (emotion) {
                    case "joy 1.0" -> assertTrue(corners > 2 * rest83 + 0.002, at + " corners");
                    case "sadness 1.0" -> assertTrue(corners < 2 * rest83 - 0.002, at + " corners");
                    default -> assertTrue(brows > neutralBrows + 0.004, at + " brows");
                }
                checked++;
            }
        }
        assertTrue(checked >= 9, "closure frames checked: " + checked);
    }

    private static int corner() {
        return LEVELS.get(0).featurePoints().get("8.3").vertex();
    }
}
