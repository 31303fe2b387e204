package org.mobiface.speech.espeak;

import com.sun.jna.Native;
import com.sun.jna.NativeLong;
import com.sun.jna.Pointer;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import org.mobiface.core.InvalidInputException;

/**
 * The one libespeak-ng of the process, loaded at run time through JNA and initialised for
 * synchronous output with IPA phone events (../shared/ESPEAK.md has the measurements behind each
 * choice). Every {@link EspeakSynthesizer} shares it: the C library is global state, so one voice
 * is selected per call and calls are serialised on this object.
 *
 * <p>The JNA callback is a field: a callback only the C side holds would be garbage-collected and
 * crash the next synth. The callback copies the samples and the events of each buffer into growing
 * arrays; it never throws into C (a failure is kept and reported after the synth returns).
 *
 * <p>Thread-safe by being synchronized; libespeak-ng itself is only ever called under this lock.
 */
final class EspeakEngine {
    /** System property naming the library (a path or a name such as {@code espeak-ng}). */
    static final String LIBRARY_PROPERTY = "mobiface.espeak.library";

    /** Environment variable with the same meaning; the property wins. */
    static final String LIBRARY_ENV = "MOBIFACE_ESPEAK_LIBRARY";

    /** The Debian package holding the library. */
    static final String LIBRARY_PACKAGE = "libespeak-ng1";

    /** The Debian package holding the voices and dictionaries. */
    static final String DATA_PACKAGE = "espeak-ng-data";

    private static EspeakEngine instance;

    private final EspeakLibrary lib;
    private final int sampleRate;
    private final String version;

    @SuppressWarnings("FieldCanBeLocal") // must stay reachable while the library holds it
    private final EspeakLibrary.SynthCallback callback = this::received;

    // The capture of the synth in progress.
    private short[] pcm = new short[1 << 16];
    private int pcmCount;
    private int[] eventType = new int[256];
    private int[] eventSample = new int[256];
    private int[] eventTextPosition = new int[256];
    private int[] eventLength = new int[256];
    private String[] eventName = new String[256];
    private int eventCount;
    private Throwable callbackFailure;

    private EspeakEngine(EspeakLibrary lib, int sampleRate, String version) {
        this.lib = lib;
        this.sampleRate = sampleRate;
        this.version = version;
        lib.espeak_SetSynthCallback(callback);
    }

    /**
     * The engine, loading and initialising the library on first use.
     *
     * @throws InvalidInputException when the library or its data is missing: one line naming the
     *     Debian package, for the command line's exit code 2
     */
    static synchronized EspeakEngine get() {
        if (instance == null) {
            instance = load(libraryName());
        }
        return instance;
    }

    static String libraryName() {
        String name = System.getProperty(LIBRARY_PROPERTY);
        if (name == null || name.isEmpty()) {
            name = System.getenv(LIBRARY_ENV);
        }
        return name == null || name.isEmpty() ? "espeak-ng" : name;
    }

    private static EspeakEngine load(String name) {
        EspeakLibrary lib;
        try {
            lib = Native.load(name, EspeakLibrary.class);
        } catch (UnsatisfiedLinkError e) {
            throw InvalidInputException.of(
                            "espeak-ng",
                            "the speech library libespeak-ng cannot be loaded ("
                                    + name
                                    + "); install the Debian package "
                                    + LIBRARY_PACKAGE
                                    + " (apt-get install "
                                    + LIBRARY_PACKAGE
                                    + ") or point "
                                    + LIBRARY_ENV
                                    + " at libespeak-ng.so.1")
                    .withCause(e);
        }
        int rate =
                lib.espeak_Initialize(
                        EspeakLibrary.AUDIO_OUTPUT_SYNCHRONOUS,
                        100,
                        null,
                        EspeakLibrary.INITIALIZE_PHONEME_EVENTS
                                | EspeakLibrary.INITIALIZE_PHONEME_IPA
                                | EspeakLibrary.INITIALIZE_DONT_EXIT);
        if (rate <= 0) {
            throw InvalidInputException.of(
                    "espeak-ng",
                    "libespeak-ng found no voice data; install the Debian package "
                            + DATA_PACKAGE
                            + " (apt-get install "
                            + DATA_PACKAGE
                            + ")");
        }
        String version = lib.espeak_Info(null);
        return new EspeakEngine(lib, rate, version == null ? "?" : version);
    }

    int sampleRate() {
        return sampleRate;
    }

    String version() {
        return version;
    }

    /** Whether espeak-ng has a voice (or language) of this name. */
    synchronized boolean hasVoice(String voice) {
        return lib.espeak_SetVoiceByName(voice) == EspeakLibrary.EE_OK;
    }

    /** What one synth call produced: samples and events, positions relative to its start. */
    static final class Capture {
        final short[] pcm;
        final int[] type;
        final int[] sample;
        final int[] textPosition;
        final int[] length;
        final String[] name;

        Capture(
                short[] pcm,
                int[] type,
                int[] sample,
                int[] textPosition,
                int[] length,
                String[] name) {
            this.pcm = pcm;
            this.type = type;
            this.sample = sample;
            this.textPosition = textPosition;
            this.length = length;
            this.name = name;
        }

        int events() {
            return type.length;
        }
    }

    /**
     * Speaks {@code text} (plain text, no SSML) with {@code voice}.
     *
     * @throws IllegalStateException if espeak-ng refuses the call or the voice
     */
    synchronized Capture synth(String voice, String text) {
        // Selecting the voice before every call also resets what a previous call left behind.
        if (lib.espeak_SetVoiceByName(voice) != EspeakLibrary.EE_OK) {
            throw new IllegalStateException("espeak-ng has no voice " + voice);
        }
        pcmCount = 0;
        eventCount = 0;
        callbackFailure = null;
        byte[] utf8 = (text + "\0").getBytes(StandardCharsets.UTF_8);
        int err =
                lib.espeak_Synth(
                        utf8,
                        new NativeLong(utf8.length),
                        0,
                        EspeakLibrary.POS_CHARACTER,
                        0,
                        EspeakLibrary.CHARS_UTF8,
                        null,
                        null);
        int sync = lib.espeak_Synchronize();
        if (err != EspeakLibrary.EE_OK || sync != EspeakLibrary.EE_OK) {
            throw new IllegalStateException(
                    "espeak-ng failed to synthesise (error " + err + "/" + sync + ")");
        }
        if (callbackFailure != null) {
            throw new IllegalStateException("espeak-ng callback failed", callbackFailure);
        }
        return new Capture(
                Arrays.copyOf(pcm, pcmCount),
                Arrays.copyOf(eventType, eventCount),
                Arrays.copyOf(eventSample, eventCount),
                Arrays.copyOf(eventTextPosition, eventCount),
                Arrays.copyOf(eventLength, eventCount),
                Arrays.copyOf(eventName, eventCount));
    }

    /** The C side's callback: keep the samples and events; 0 means "go on". */
    private int received(Pointer wav, int numSamples, Pointer events) {
        try {
            if (wav != null && numSamples > 0) {
                if (pcm.length < pcmCount + numSamples) {
                    pcm = Arrays.copyOf(pcm, Math.max(pcmCount + numSamples, pcm.length * 2));
                }
                wav.read(0, pcm, pcmCount, numSamples);
                pcmCount += numSamples;
            }
            if (events != null) {
                for (long off = 0; ; off += EspeakLibrary.EVENT_SIZE) {
                    int type = events.getInt(off + EspeakLibrary.EVENT_TYPE);
                    if (type == EspeakLibrary.EVENT_LIST_TERMINATED) {
                        break;
                    }
                    if (type == EspeakLibrary.EVENT_WORD || type == EspeakLibrary.EVENT_PHONEME) {
                        keep(events, off, type);
                    }
                }
            }
        } catch (RuntimeException | Error e) {
            callbackFailure = e;
            return 1;
        }
        return 0;
    }

    private void keep(Pointer events, long off, int type) {
        if (eventCount == eventType.length) {
            int n = eventCount * 2;
            eventType = Arrays.copyOf(eventType, n);
            eventSample = Arrays.copyOf(eventSample, n);
            eventTextPosition = Arrays.copyOf(eventTextPosition, n);
            eventLength = Arrays.copyOf(eventLength, n);
            eventName = Arrays.copyOf(eventName, n);
        }
        eventType[eventCount] = type;
        eventSample[eventCount] = events.getInt(off + EspeakLibrary.EVENT_SAMPLE);
        eventTextPosition[eventCount] = events.getInt(off + EspeakLibrary.EVENT_TEXT_POSITION);
        eventLength[eventCount] = events.getInt(off + EspeakLibrary.EVENT_LENGTH);
        String name = "";
        if (type == EspeakLibrary.EVENT_PHONEME) {
            byte[] id = events.getByteArray(off + EspeakLibrary.EVENT_ID, EspeakLibrary.ID_LENGTH);
            int n = 0;
            while (n < id.length && id[n] != 0) {
                n++;
            }
            name = new String(id, 0, n, StandardCharsets.UTF_8);
        }
        eventName[eventCount] = name;
        eventCount++;
    }
}
