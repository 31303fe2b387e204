package org.mobiface.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Locale;
import java.util.function.Consumer;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.align.ForcedAligner;
import org.mobiface.core.audio.PcmRecording;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.Synthesizer;
import org.mobiface.core.speech.Utterance;
import org.mobiface.speech.recorded.PhoneRecognizer;
import org.mobiface.speech.recorded.RecordingFiles;
import org.mobiface.speech.recorded.TranscriptAligner;

/**
 * Where a speaking command's {@link Utterance} comes from, in one place: synthesised from the
 * script, or a recording (--audio) with its transcript aligned to it, or with its phones recognised
 * when there is no transcript. Every command that speaks (timeline, render, say, rhubarb) calls
 * {@link #utterance}.
 */
final class Speaking {
    /** The utterance and the name of what it came from, for messages. */
    static final class Spoken {
        final Utterance utterance;
        final String source;

        Spoken(Utterance utterance, String source) {
            this.utterance = utterance;
            this.source = source;
        }
    }

    private Speaking() {}

    /**
     * The messages sink of a command: each line on stderr as {@code mobiface: ...}, none when
     * quiet.
     */
    static Consumer<String> stderrUnless(boolean quiet) {
        return m -> {
            if (!quiet) {
                System.err.println("mobiface: " + m);
            }
        };
    }

    /**
     * @param messages receives the lines worth saying on stderr (channel choice, warnings)
     */
    static Spoken utterance(
            ScriptArgument script,
            SpeechOptions speech,
            AudioOptions audio,
            Consumer<String> messages)
            throws IOException {
        if (audio.audio == null) {
            if (audio.transcript != null) {
                throw InvalidInputException.inField(
                        "command line", "--transcript", "a transcript needs --audio FILE");
            }
            Script parsed = ScriptInput.read(script.script, speech.text);
            return new Spoken(speech.speak(parsed), parsed.sourceName());
        }
        Path transcript = audio.transcript;
        if (transcript != null && script.script != null) {
            throw InvalidInputException.inField(
                    "command line",
                    "--transcript",
                    "give the transcript as SCRIPT or --transcript, not both");
        }
        if (transcript == null) {
            transcript = script.script;
        }
        return recording(audio.audio, channel(audio.channel), transcript, speech, messages);
    }

    /**
     * A recording lip-synced: aligned to the transcript (a file, or --text), or its phones
     * recognised when both are null.
     */
    static Spoken recording(
            Path audioFile,
            int channel,
            Path transcript,
            SpeechOptions speech,
            Consumer<String> messages)
            throws IOException {
        PcmRecording rec = RecordingFiles.read(audioFile, channel);
        messages.accept(
                String.format(
                        Locale.ROOT,
                        "%s: %.2f s at %d Hz, %s",
                        rec.source(),
                        rec.durationSeconds(),
                        rec.sampleRate(),
                        rec.channelChoice()));
        if (transcript == null && speech.text == null) {
            return new Spoken(PhoneRecognizer.recognise(rec, messages), rec.source());
        }
        Script parsed = ScriptInput.read(transcript, speech.text);
        try (Synthesizer synth = speech.newSynthesizer()) {
            synth.allocate();
            ForcedAligner.Result r =
                    new TranscriptAligner(synth).align(parsed, parsed.sourceName(), rec, messages);
            messages.accept(
                    String.format(
                            Locale.ROOT,
                            "%s aligned to %s: %d words, confidence %.2f",
                            parsed.sourceName(),
                            rec.source(),
                            r.utterance().words().size(),
                            r.confidence()));
            return new Spoken(r.utterance(), rec.source());
        }
    }

    /** {@code mix} → 0, {@code N} → N (1-based). */
    static int channel(String value) {
        if (value == null || value.equalsIgnoreCase("mix")) {
            return 0;
        }
        try {
            int n = Integer.parseInt(value.trim());
            if (n >= 1) {
                return n;
            }
        } catch (NumberFormatException e) {
            // fall through to the message
        }
        throw InvalidInputException.inField(
                "command line",
                "--channel",
                "expected mix or a channel number from 1, got '" + value + "'");
    }
}
