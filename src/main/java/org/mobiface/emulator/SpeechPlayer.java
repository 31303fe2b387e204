package org.mobiface.emulator;

import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Consumer;
import java.util.function.Function;
import javax.sound.sampled.AudioFormat;
import javax.sound.sampled.AudioSystem;
import javax.sound.sampled.DataLine;
import javax.sound.sampled.LineUnavailableException;
import javax.sound.sampled.SourceDataLine;
import org.mobiface.core.app.AnimationClock;
import org.mobiface.core.app.AudioClock;
import org.mobiface.core.app.AudioLine;
import org.mobiface.core.app.HeardPosition;
import org.mobiface.core.app.WallClock;
import org.mobiface.core.speech.Utterance;

/**
 * The desktop's sound out: javax.sound's {@link SourceDataLine} behind the core's {@link
 * AudioLine}, so that the core's {@link AudioClock} plays the speech and keeps the animation on the
 * sample being heard. An Android host supplies an {@code AudioTrack} the same way.
 */
public final class SpeechPlayer {
    private SpeechPlayer() {}

    /**
     * Opens the default audio device for the utterance's format.
     *
     * @return the player (not started), or null when the machine has no usable audio output
     */
    public static AudioClock open(Utterance utterance) {
        AudioFormat format = new AudioFormat(utterance.sampleRate(), 16, 1, true, false);
        try {
            SourceDataLine sdl =
                    (SourceDataLine)
                            AudioSystem.getLine(new DataLine.Info(SourceDataLine.class, format));
            // About 100 ms of buffer: small enough that the position tracks what is heard.
            sdl.open(format, Math.max(2048, utterance.sampleRate() / 10 * 2));
            return new AudioClock(new SourceLine(sdl, utterance.sampleRate()), utterance);
        } catch (LineUnavailableException | IllegalArgumentException | SecurityException e) {
            return null;
        }
    }

    /**
     * Clocks for spoken takes: the default audio device; where there is none, a {@link WallClock}
     * (silent, same timing) and one warning, the first time only.
     */
    public static Function<Utterance, AnimationClock> speakerOrWallClock(Consumer<String> warn) {
        AtomicBoolean warned = new AtomicBoolean();
        return u -> {
            AudioClock p = open(u);
            if (p != null) {
                return p;
            }
            if (warned.compareAndSet(false, true)) {
                warn.accept("no audio output device; the head speaks silently on the wall clock");
            }
            return new WallClock();
        };
    }

    /**
     * javax.sound's line; its position is the {@link HeardPosition}, since ALSA's PulseAudio plugin
     * reports a period as played the moment the line starts.
     */
    private static final class SourceLine implements AudioLine {
        private final SourceDataLine line;
        private final HeardPosition heard;

        SourceLine(SourceDataLine line, int sampleRate) {
            this.line = line;
            this.heard = new HeardPosition(sampleRate);
        }

        @Override
        public int write(byte[] data, int offset, int length) {
            return line.write(data, offset, length);
        }

        @Override
        public void start() {
            heard.started();
            line.start();
        }

        @Override
        public void stop() {
            line.stop();
            heard.stopped();
        }

        @Override
        public void flush() {
            line.flush();
        }

        @Override
        public long framePosition() {
            return heard.of(line.getLongFramePosition());
        }

        @Override
        public void close() {
            line.close();
        }
    }
}
