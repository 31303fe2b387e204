package org.mobiface.android;

import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.Arrays;
import java.util.Locale;
import org.junit.Test;
import org.junit.runner.RunWith;
import org.mobiface.core.script.ScriptParser;
import org.mobiface.core.speech.Utterance;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;
import org.robolectric.RobolectricTestRunner;
import org.robolectric.annotation.Config;

/**
 * Speech on the app's code path (AndroidSpeech, as the Activity calls it, under Robolectric) gives
 * the desktop's utterance for the paper's sample: the same phones at the same samples and the same
 * sample count. Also measures both paths' synthesis time in this run, for BENCHMARKS.md.
 */
@RunWith(RobolectricTestRunner.class)
@Config(sdk = 35)
public class AndroidSpeechTest {
    @Test
    public void paperSampleGivesTheDesktopsPhonesAndSamples() throws Exception {
        String paper =
                new String(
                        Files.readAllBytes(Models.home().resolve("examples/paper.xml")),
                        StandardCharsets.UTF_8);
        FreeTTSSynthesizer desktop = new FreeTTSSynthesizer("kevin16");
        desktop.allocate();
        AndroidSpeech android = new AndroidSpeech();
        Utterance d = desktop.speak(ScriptParser.parse("paper.xml", paper), null);
        Utterance a = android.speak("paper.xml", paper);

        assertTrue(d.phones().size() > 20);
        assertEquals(d.phones(), a.phones());
        assertEquals(d.words(), a.words());
        assertEquals(d.length(), a.length());
        assertTrue(Arrays.equals(d.samples(), a.samples()));

        // Timing, interleaved, median of 5 each after the warm-up above.
        long[] dt = new long[5];
        long[] at = new long[5];
        for (int i = 0; i < 5; i++) {
            long t0 = System.nanoTime();
            desktop.speak(ScriptParser.parse("paper.xml", paper), null);
            long t1 = System.nanoTime();
            android.speak("paper.xml", paper);
            long t2 = System.nanoTime();
            dt[i] = t1 - t0;
            at[i] = t2 - t1;
        }
        Arrays.sort(dt);
        Arrays.sort(at);
        Measurements.write(
                "speech.properties",
                String.format(
                        Locale.ROOT,
                        "# paper's sample, kevin16, median of 5, under Robolectric (sdk 35)%n"
                                + "audio.seconds=%.3f%ndesktop.ms=%.1f%nandroid.ms=%.1f%n"
                                + "ratio.android.to.desktop=%.3f%n",
                        a.durationSeconds(),
                        dt[2] / 1e6,
                        at[2] / 1e6,
                        at[2] / (double) dt[2]));
        desktop.deallocate();
        android.close();
    }
}
