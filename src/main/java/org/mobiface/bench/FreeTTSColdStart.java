package org.mobiface.bench;

import com.sun.speech.freetts.Voice;
import com.sun.speech.freetts.audio.NullAudioPlayer;
import com.sun.speech.freetts.en.us.cmu_us_kal.KevinVoiceDirectory;

/**
 * The baseline process of {@code mobiface bench startup}: FreeTTS's own cold start and nothing of
 * mobiface, in a fresh JVM with plain options. It makes kevin16 from its voice directory, allocates
 * it, speaks the text given as the arguments into FreeTTS's {@link NullAudioPlayer} and exits: what
 * any program that speaks with FreeTTS pays before its first sentence is done. A mobiface command
 * that speaks cannot start faster than this; the start-up goal is a ratio to it.
 *
 * <p>Usage: {@code FreeTTSColdStart WORDS...}. Prints one line, {@code startupMillis=...}: the time
 * from the JVM's start (the runtime bean's start time, as {@link LodStartup} measures its first
 * frame) to the end of the speak.
 */
public final class FreeTTSColdStart {
    private FreeTTSColdStart() {}

    public static void main(String[] args) {
        Voice voice = null;
        for (Voice v : new KevinVoiceDirectory().getVoices()) {
            if (v.getName().equals("kevin16")) {
                voice = v;
            }
        }
        if (voice == null) {
            throw new IllegalStateException("FreeTTS has no kevin16");
        }
        voice.allocate();
        voice.setAudioPlayer(new NullAudioPlayer());
        if (!voice.speak(String.join(" ", args))) {
            throw new IllegalStateException("FreeTTS did not speak");
        }
        long millis =
                System.currentTimeMillis()
                        - java.lang.management.ManagementFactory.getRuntimeMXBean().getStartTime();
        voice.deallocate();
        System.out.println("startupMillis=" + millis);
    }
}
