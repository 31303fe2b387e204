package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;
import org.mobiface.core.script.Script;
import org.mobiface.core.script.ScriptParser;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * The launcher's process allocates kevin16 on a thread while it reads its command line, only for
 * command lines that will speak with it, and a voice allocated that way speaks exactly as one
 * allocated on the spot.
 */
class VoicePreallocationTest {
    @Test
    void onlyCommandsThatSpeakWithKevin16StartIt() {
        assertTrue(Main.speaksWithKevin16("timeline", "examples/paper.xml", "-o", "x.json"));
        assertTrue(Main.speaksWithKevin16("render", "x.xml", "-o", "x.mp4"));
        assertTrue(Main.speaksWithKevin16("say", "--text", "Hello."));
        assertTrue(Main.speaksWithKevin16("export", "x.xml", "-o", "x.glb"));
        assertFalse(Main.speaksWithKevin16("timeline"), "no script: an error, not speech");
        assertFalse(Main.speaksWithKevin16("timeline", "--lang", "de", "--text", "Hallo."));
        assertFalse(Main.speaksWithKevin16("timeline", "--voice=espeak:en", "x.xml"));
        assertFalse(Main.speaksWithKevin16("timeline", "--audio", "a.wav", "t.txt"));
        assertFalse(Main.speaksWithKevin16("render", "x.xml", "--help"));
        assertFalse(Main.speaksWithKevin16("model", "info", "x.glb"));
        assertFalse(Main.speaksWithKevin16("bench", "pipeline"));
    }

    @Test
    void aPreallocatedVoiceSpeaksAsOneAllocatedOnTheSpot() throws Exception {
        Script s =
                ScriptParser.parse(
                        "t.txt", "Hello there, how are you?".getBytes(StandardCharsets.UTF_8));
        FreeTTSSynthesizer.preallocate("kevin16");
        Utterance taken;
        try (FreeTTSSynthesizer a = new FreeTTSSynthesizer("kevin16")) {
            a.allocate(); // takes the preallocated voice
            taken = a.speak(s, null);
        }
        Utterance own;
        try (FreeTTSSynthesizer b = new FreeTTSSynthesizer("kevin16")) {
            b.allocate(); // nothing left to take: allocates its own
            own = b.speak(s, null);
        }
        assertArrayEquals(own.samples(), taken.samples());
        assertEquals(labels(own), labels(taken));
    }

    private static String labels(Utterance u) {
        StringBuilder sb = new StringBuilder();
        for (TimedLabel p : u.phones()) {
            sb.append(p.label()).append(' ').append(p.start()).append(' ');
        }
        return sb.toString();
    }
}
