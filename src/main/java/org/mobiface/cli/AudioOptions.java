package org.mobiface.cli;

import java.nio.file.Path;
import picocli.CommandLine.Option;

/**
 * The options of the speaking commands that lip-sync a recording instead of synthesising: the
 * audio, its transcript and the channel to use. Without a transcript the phones are recognised.
 */
final class AudioOptions {
    @Option(
            names = "--audio",
            paramLabel = "FILE",
            description =
                    "Lip-sync this recording (WAV; FLAC, OGG, MP3 through ffmpeg) instead of"
                            + " synthesising: its words come from the transcript (SCRIPT,"
                            + " --transcript or --text) aligned to it, or are recognised without"
                            + " one (docs/alignment.md).")
    Path audio;

    @Option(
            names = "--transcript",
            paramLabel = "FILE",
            description =
                    "With --audio: what the recording says, plain text or markup (its emotions"
                            + " land on the aligned words). Same as giving it as SCRIPT.")
    Path transcript;

    @Option(
            names = "--channel",
            paramLabel = "N|mix",
            defaultValue = "mix",
            description =
                    "With --audio: the channel to use (1 = left, 2 = right, ...) or mix (default:"
                            + " all channels mixed down to mono).")
    String channel;
}
