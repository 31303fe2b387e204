package org.mobiface.core.viseme;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mobiface.core.speech.TimedLabel;

class PhonemeToVisemeTest {
    private final VisemeSet facegen = VisemeSets.builtin("facegen16");

    /** "computer" as FreeTTS times it, in samples, between two pauses. */
    private static List<TimedLabel> computer() {
        String[] phones = {"pau", "k", "ax", "m", "p", "y", "uw", "t", "er", "pau"};
        long[] lengths = {800, 1400, 860, 1190, 1580, 910, 1630, 1180, 1600, 3200};
        List<TimedLabel> out = new ArrayList<>();
        long t = 0;
        for (int i = 0; i < phones.length; i++) {
            out.add(new TimedLabel(phones[i], t, t + lengths[i]));
            t += lengths[i];
        }
        return out;
    }

    @Test
    void keyframesAreOnePerPhoneWithTheSameTimes() {
        List<TimedLabel> phones = computer();
        List<TimedLabel> keys = PhonemeToViseme.keyframes(phones, facegen);
        assertEquals(phones.size(), keys.size());
        List<String> labels = new ArrayList<>();
        for (int i = 0; i < keys.size(); i++) {
            assertEquals(phones.get(i).start(), keys.get(i).start());
            assertEquals(phones.get(i).end(), keys.get(i).end());
            labels.add(keys.get(i).label());
        }
        assertEquals(
                Arrays.asList(
                        "neutral",
                        "viseme10",
                        "viseme1",
                        "viseme3",
                        "viseme3",
                        "viseme5",
                        "viseme16",
                        "viseme5",
                        "viseme14",
                        "neutral"),
                labels);
    }

    @Test
    void cuesMergeTouchingEqualVisemes() {
        List<TimedLabel> cues = PhonemeToViseme.cues(computer(), facegen);
        // m and p are both viseme3: one cue. "computer" is then 7 cues between the pauses,
        // as the paper's figure caption counts.
        assertEquals(
                Arrays.asList(
                        new TimedLabel("neutral", 0, 800),
                        new TimedLabel("viseme10", 800, 2200),
                        new TimedLabel("viseme1", 2200, 3060),
                        new TimedLabel("viseme3", 3060, 5830),
                        new TimedLabel("viseme5", 5830, 6740),
                        new TimedLabel("viseme16", 6740, 8370),
                        new TimedLabel("viseme5", 8370, 9550),
                        new TimedLabel("viseme14", 9550, 11150),
                        new TimedLabel("neutral", 11150, 14350)),
                cues);
    }

    @Test
    void cuesKeepGapsAndDropZeroLengthPhones() {
        List<TimedLabel> phones =
                Arrays.asList(
                        new TimedLabel("m", 0, 100),
                        new TimedLabel("b", 200, 300), // gap before: not merged
                        new TimedLabel("k", 300, 300), // zero length: dropped
                        new TimedLabel("p", 300, 400)); // touches b, same viseme: merged
        assertEquals(
                Arrays.asList(
                        new TimedLabel("viseme3", 0, 100), new TimedLabel("viseme3", 200, 400)),
                PhonemeToViseme.cues(phones, facegen));
        assertEquals(4, PhonemeToViseme.keyframes(phones, facegen).size());
    }

    @Test
    void cuesOfKeyframesAreTheCuesOfThePhones() {
        List<TimedLabel> phones =
                Arrays.asList(
                        new TimedLabel("m", 0, 100),
                        new TimedLabel("b", 200, 300),
                        new TimedLabel("k", 300, 300),
                        new TimedLabel("p", 300, 400),
                        new TimedLabel("aa", 400, 520));
        List<TimedLabel> keys = PhonemeToViseme.keyframes(phones, facegen);
        assertEquals(PhonemeToViseme.cues(phones, facegen), PhonemeToViseme.cues(phones, keys));
        assertEquals(
                PhonemeToViseme.cues(computer(), facegen),
                PhonemeToViseme.cues(computer(), PhonemeToViseme.keyframes(computer(), facegen)));
        assertThrows(
                IllegalArgumentException.class,
                () -> PhonemeToViseme.cues(phones, keys.subList(0, 2)),
                "one keyframe per phone");
        List<TimedLabel> overlapping =
                Arrays.asList(new TimedLabel("m", 0, 100), new TimedLabel("aa", 50, 150));
        IllegalArgumentException e =
                assertThrows(
                        IllegalArgumentException.class,
                        () ->
                                PhonemeToViseme.cues(
                                        overlapping,
                                        PhonemeToViseme.keyframes(overlapping, facegen)));
        assertTrue(e.getMessage().contains("phone 1 aa"), e.getMessage());
    }

    @Test
    void cuesRefuseOverlappingPhones() {
        List<TimedLabel> phones =
                Arrays.asList(new TimedLabel("m", 0, 100), new TimedLabel("aa", 50, 150));
        assertThrows(IllegalArgumentException.class, () -> PhonemeToViseme.cues(phones, facegen));
    }

    @Test
    void anUncoveredPhoneIsAnIllegalArgument() {
        List<TimedLabel> phones = Collections.singletonList(new TimedLabel("q", 0, 10));
        assertThrows(
                IllegalArgumentException.class, () -> PhonemeToViseme.keyframes(phones, facegen));
        assertThrows(IllegalArgumentException.class, () -> PhonemeToViseme.cues(phones, facegen));
    }

    @Test
    void emptyInEmptyOut() {
        assertEquals(0, PhonemeToViseme.keyframes(Collections.emptyList(), facegen).size());
        assertEquals(0, PhonemeToViseme.cues(Collections.emptyList(), facegen).size());
    }

    @Test
    void otherSetsLabelWithTheirOwnNames() {
        List<TimedLabel> keys =
                PhonemeToViseme.keyframes(computer(), VisemeSets.builtin("oculus15"));
        assertEquals("kk", keys.get(1).label());
        assertEquals("PP", keys.get(3).label());
        assertEquals("sil", keys.get(0).label());
    }
}
