package org.mobiface.speech.recorded;

import com.sun.jna.Native;
import com.sun.jna.NativeLong;
import com.sun.jna.Pointer;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.speech.espeak.EspeakLibrary;

/**
 * Test recordings by another engine: espeak-ng (libespeak-ng1, loaded through JNA) speaks English
 * and reports every phoneme with the exact sample it starts at and the text position of its word
 * (/work/shared/ESPEAK.md: the {@code sample} field of espeak_EVENT, exact in every test). That is
 * ground truth that owes nothing to FreeTTS. Not thread-safe (the library is global state); tests
 * call it from one thread.
 */
final class EspeakRecorder {
    static final int RATE = 22050;

    /** What espeak said: its samples, its phonemes (mnemonics) and words by start sample. */
    static final class Speech {
        final short[] pcm;
        final List<TimedLabel> phones;

        /** Per phone, the 1-based character position of the word it belongs to. */
        final int[] wordPositions;

        Speech(short[] pcm, List<TimedLabel> phones, int[] wordPositions) {
            this.pcm = pcm;
            this.phones = phones;
            this.wordPositions = wordPositions;
        }
    }

    private static EspeakLibrary lib;
    private static EspeakLibrary.SynthCallback callback; // strong reference: JNA must not lose it
    private static short[] buffer;
    private static int length;
    private static final List<long[]> phoneStarts = new ArrayList<>();
    private static final List<String> phoneNames = new ArrayList<>();

    private EspeakRecorder() {}

    /** True when libespeak-ng can be loaded here. */
    static boolean available() {
        try {
            init();
            return true;
        } catch (UnsatisfiedLinkError e) {
            return false;
        }
    }

    private static synchronized void init() {
        if (lib != null) {
            return;
        }
        EspeakLibrary l = Native.load("espeak-ng", EspeakLibrary.class);
        int rate =
                l.espeak_Initialize(
                        EspeakLibrary.AUDIO_OUTPUT_SYNCHRONOUS,
                        500,
                        null,
                        EspeakLibrary.INITIALIZE_PHONEME_EVENTS);
        if (rate != RATE) {
            throw new IllegalStateException("espeak-ng runs at " + rate + " Hz");
        }
        callback =
                (wav, n, events) -> {
                    if (wav != null && n > 0) {
                        ensure(n);
                        short[] s = wav.getShortArray(0, n);
                        System.arraycopy(s, 0, buffer, length, n);
                        length += n;
                    }
                    for (int k = 0; events != null; k++) {
                        Pointer e = events.share((long) EspeakLibrary.EVENT_SIZE * k);
                        int type = e.getInt(EspeakLibrary.EVENT_TYPE);
                        if (type == EspeakLibrary.EVENT_LIST_TERMINATED) {
                            break;
                        }
                        int sample = e.getInt(EspeakLibrary.EVENT_SAMPLE);
                        if (type == EspeakLibrary.EVENT_PHONEME) {
                            byte[] id =
                                    e.getByteArray(EspeakLibrary.EVENT_ID, EspeakLibrary.ID_LENGTH);
                            int len = 0;
                            while (len < EspeakLibrary.ID_LENGTH && id[len] != 0) {
                                len++;
                            }
                            phoneNames.add(new String(id, 0, len, StandardCharsets.UTF_8));
                            phoneStarts.add(
                                    new long[] {
                                        sample, e.getInt(EspeakLibrary.EVENT_TEXT_POSITION)
                                    });
                        }
                    }
                    return 0;
                };
        l.espeak_SetSynthCallback(callback);
        if (l.espeak_SetVoiceByName("en-us") != 0) {
            throw new IllegalStateException("espeak-ng has no en-us voice");
        }
        lib = l;
    }

    private static void ensure(int more) {
        if (buffer == null) {
            buffer = new short[1 << 16];
        }
        if (length + more > buffer.length) {
            buffer = java.util.Arrays.copyOf(buffer, Math.max(length + more, buffer.length * 2));
        }
    }

    /** Speaks plain text at the given rate (words per minute; espeak's default is 175). */
    static synchronized Speech speak(String text, int wordsPerMinute) {
        init();
        length = 0;
        phoneStarts.clear();
        phoneNames.clear();
        lib.espeak_SetParameter(EspeakLibrary.PARAMETER_RATE, wordsPerMinute, 0);
        byte[] bytes = (text + "\0").getBytes(StandardCharsets.UTF_8);
        int rc =
                lib.espeak_Synth(
                        bytes,
                        new NativeLong(bytes.length),
                        0,
                        EspeakLibrary.POS_CHARACTER,
                        0,
                        EspeakLibrary.CHARS_UTF8,
                        null,
                        null);
        if (rc != EspeakLibrary.EE_OK) {
            throw new IllegalStateException("espeak_Synth failed: " + rc);
        }
        lib.espeak_Synchronize();
        short[] pcm = java.util.Arrays.copyOf(buffer, length);
        List<TimedLabel> phones = new ArrayList<>();
        for (int i = 0; i < phoneNames.size(); i++) {
            long start = Math.min(phoneStarts.get(i)[0], length);
            long end = i + 1 < phoneNames.size() ? phoneStarts.get(i + 1)[0] : length;
            end = Math.max(start, Math.min(end, length));
            phones.add(new TimedLabel(phoneNames.get(i), start, end));
        }
        int[] positions = new int[phoneNames.size()];
        for (int i = 0; i < positions.length; i++) {
            positions[i] = (int) phoneStarts.get(i)[1];
        }
        return new Speech(pcm, phones, positions);
    }
}
