package org.mobiface.speech.espeak;

import com.sun.jna.Callback;
import com.sun.jna.Library;
import com.sun.jna.NativeLong;
import com.sun.jna.Pointer;

/**
 * The part of libespeak-ng's C API ({@code speak_lib.h}, the "old" API) that {@link
 * EspeakSynthesizer} calls (and the tests' espeak recordings), bound through JNA. Only this API can
 * turn phoneme events on (espeak-ng issue #1387); the constants are the header's. The library is
 * global state: call it from one thread.
 */
public interface EspeakLibrary extends Library {
    /**
     * {@code AUDIO_OUTPUT_SYNCHRONOUS}: samples go to the callback, synth calls return when done.
     */
    int AUDIO_OUTPUT_SYNCHRONOUS = 2;

    /** {@code espeakINITIALIZE_PHONEME_EVENTS}: send an event per phone. */
    int INITIALIZE_PHONEME_EVENTS = 0x0001;

    /** {@code espeakINITIALIZE_PHONEME_IPA}: phone events name IPA phones, not mnemonics. */
    int INITIALIZE_PHONEME_IPA = 0x0002;

    /** {@code espeakINITIALIZE_DONT_EXIT}: return an error instead of exiting the process. */
    int INITIALIZE_DONT_EXIT = 0x8000;

    /** {@code POS_CHARACTER}. */
    int POS_CHARACTER = 1;

    /** {@code espeakCHARS_UTF8}. */
    int CHARS_UTF8 = 1;

    /** {@code EE_OK}. */
    int EE_OK = 0;

    // espeak_EVENT_TYPE
    int EVENT_LIST_TERMINATED = 0;
    int EVENT_WORD = 1;
    int EVENT_SENTENCE = 2;
    int EVENT_MARK = 3;
    int EVENT_PLAY = 4;
    int EVENT_END = 5;
    int EVENT_MSG_TERMINATED = 6;
    int EVENT_PHONEME = 7;
    int EVENT_SAMPLERATE = 8;

    /**
     * Layout of {@code espeak_EVENT} on LP64 (x86-64, arm64), measured: ../shared/ESPEAK.md. Read
     * with {@link Pointer#getInt} rather than a JNA Structure, which would allocate per event.
     */
    int EVENT_SIZE = 40;

    int EVENT_TYPE = 0;
    int EVENT_TEXT_POSITION = 8;
    int EVENT_LENGTH = 12;

    /** {@code sample}: the exact sample index of the event from the start of the synth call. */
    int EVENT_SAMPLE = 20;

    /** {@code id.string[8]} for phoneme events, not zero-terminated when all 8 bytes are used. */
    int EVENT_ID = 32;

    int ID_LENGTH = 8;

    /** {@code t_espeak_callback}: samples and the events that fall in them; return 0 to go on. */
    interface SynthCallback extends Callback {
        int invoke(Pointer wav, int numsamples, Pointer events);
    }

    /** Returns the sample rate in Hz, or -1 on failure. */
    int espeak_Initialize(int output, int buflength, String path, int options);

    void espeak_SetSynthCallback(SynthCallback callback);

    int espeak_SetVoiceByName(String name);

    /** {@code espeakRATE}: speaking rate in words per minute (espeak's default is 175). */
    int PARAMETER_RATE = 1;

    /** Sets a synthesis parameter; {@code relative} 0 sets the value itself. */
    int espeak_SetParameter(int parameter, int value, int relative);

    int espeak_Synth(
            byte[] text,
            NativeLong size,
            int position,
            int positionType,
            int endPosition,
            int flags,
            Pointer uniqueIdentifier,
            Pointer userData);

    int espeak_Synchronize();

    int espeak_Terminate();

    /** The version string; {@code path} receives the data folder. */
    String espeak_Info(Pointer[] path);
}
