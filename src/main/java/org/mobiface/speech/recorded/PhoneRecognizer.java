package org.mobiface.speech.recorded;

import java.util.function.Consumer;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.audio.PcmRecording;
import org.mobiface.core.speech.Utterance;

/** Lip-sync of a recording without a transcript: its phones recognised. */
public final class PhoneRecognizer {
    private PhoneRecognizer() {}

    public static Utterance recognise(PcmRecording recording, Consumer<String> messages) {
        throw InvalidInputException.of(
                recording.source(),
                "no transcript given; give one with --transcript FILE or --text");
    }
}
