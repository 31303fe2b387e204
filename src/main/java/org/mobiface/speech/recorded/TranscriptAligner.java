package org.mobiface.speech.recorded;

import java.util.Locale;
import java.util.function.Consumer;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.align.ForcedAligner;
import org.mobiface.core.audio.PcmRecording;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.Synthesizer;
import org.mobiface.core.speech.Utterance;

/**
 * Lip-sync of a recording whose words are known: the transcript (plain text or mobiface markup) is
 * spoken by our own engine, whose phone times are exact (docs/speech-timing.md), and {@link
 * ForcedAligner} carries those phones, words, marks and emotion spans onto the recording's clock.
 * The emotions of a markup transcript therefore land on the recorded words they tag.
 *
 * <p>Quality gate: a confidence below {@link #REJECT_BELOW} means the transcript does not belong to
 * the recording (a user error, refused); below {@link #WARN_BELOW} the alignment is kept with a
 * warning. The thresholds come from the measurements in docs/alignment.md. Not thread-safe (it owns
 * one synthesizer).
 */
public final class TranscriptAligner {
    /** Below this the transcript is taken not to be what the recording says. */
    public static final double REJECT_BELOW = 0.06;

    /** Below this a warning says the match is poor. */
    public static final double WARN_BELOW = 0.12;

    /** Reference speech this many times longer or shorter than the recording is refused. */
    static final double MAX_DURATION_RATIO = 4;

    private final Synthesizer reference;

    /**
     * @param reference an allocated synthesizer (FreeTTS kevin16 by default)
     */
    public TranscriptAligner(Synthesizer reference) {
        this.reference = reference;
    }

    /**
     * @param transcriptName the transcript's file or {@code <text>}, for messages
     * @param warnings receives a warning line when the match is poor
     */
    public ForcedAligner.Result align(
            Script transcript,
            String transcriptName,
            PcmRecording recording,
            Consumer<String> warnings) {
        Utterance spoken = reference.speak(transcript, null);
        if (spoken.words().isEmpty()) {
            throw InvalidInputException.of(transcriptName, "the transcript has no words to align");
        }
        double ratio = spoken.durationSeconds() / recording.durationSeconds();
        if (ratio > MAX_DURATION_RATIO || ratio < 1 / MAX_DURATION_RATIO) {
            throw InvalidInputException.of(
                    transcriptName,
                    String.format(
                            Locale.ROOT,
                            "does not match %s: read aloud it lasts %.1f s, the recording %.1f s",
                            recording.source(),
                            spoken.durationSeconds(),
                            recording.durationSeconds()));
        }
        ForcedAligner.Result r = ForcedAligner.align(spoken, recording);
        if (r.confidence() < REJECT_BELOW) {
            throw InvalidInputException.of(
                    transcriptName,
                    String.format(
                            Locale.ROOT,
                            "does not match the speech in %s (alignment confidence %.2f, below"
                                    + " %.2f)",
                            recording.source(),
                            r.confidence(),
                            REJECT_BELOW));
        }
        if (r.confidence() < WARN_BELOW) {
            warnings.accept(
                    String.format(
                            Locale.ROOT,
                            "warning: %s matches %s poorly (alignment confidence %.2f; %.2f or more is"
                                    + " usual): check the transcript",
                            transcriptName,
                            recording.source(),
                            r.confidence(),
                            WARN_BELOW));
        }
        return r;
    }
}
