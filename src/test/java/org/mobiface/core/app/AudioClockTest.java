package org.mobiface.core.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Collections;
import org.junit.jupiter.api.Test;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;

class AudioClockTest {
    private static Utterance silence(int rate, int samples) {
        return new Utterance(
                rate,
                new short[samples],
                Collections.<TimedLabel>emptyList(),
                Collections.<TimedLabel>emptyList(),
                Collections.<TimedLabel>emptyList(),
                Collections.emptyList(),
                Collections.singletonList(new TimedLabel("speech", 0, samples)));
    }

    private static void awaitWritten(FakeAudioLine line, long frames) throws InterruptedException {
        for (int i = 0; i < 2000 && line.written() < frames; i++) {
            Thread.sleep(1);
        }
        assertEquals(frames, line.written());
    }

    @Test
    void animationTimeIsTheLinesFramePosition() throws InterruptedException {
        FakeAudioLine line = new FakeAudioLine();
        AudioClock player = new AudioClock(line, silence(16000, 16000));
        player.start();
        awaitWritten(line, 16000);
        assertEquals(0.0, player.seconds());
        line.play(4000);
        assertEquals(0.25, player.seconds(), 1e-12);
        line.play(8000);
        assertEquals(0.75, player.seconds(), 1e-12);
        player.close();
        assertTrue(line.isClosed());
    }

    @Test
    void pauseStopsTheSoundAndTheClockAndResumeContinuesWhereItStopped()
            throws InterruptedException {
        FakeAudioLine line = new FakeAudioLine();
        AudioClock player = new AudioClock(line, silence(8000, 8000));
        MidletHost host =
                new MidletHost(
                        new Midlet() {
                            private boolean started;

                            @Override
                            public void startApp() {
                                if (started) {
                                    player.resume();
                                } else {
                                    started = true;
                                    player.start();
                                }
                            }

                            @Override
                            public void pauseApp() {
                                player.pause();
                            }

                            @Override
                            public void destroyApp(boolean unconditional) {
                                player.close();
                            }
                        });
        host.start();
        awaitWritten(line, 8000);
        line.play(2000);
        assertEquals(0.25, player.seconds(), 1e-12);

        host.pause();
        assertEquals(MidletHost.State.PAUSED, host.state());
        assertFalse(line.isStarted(), "the sound stops");
        line.play(4000); // the device would play, but the line is stopped
        assertEquals(0.25, player.seconds(), 1e-12, "the clock stops");

        host.resume();
        assertTrue(line.isStarted());
        line.play(2000);
        assertEquals(0.5, player.seconds(), 1e-12, "continues where it stopped");

        host.destroy();
        assertTrue(line.isClosed());
        assertEquals(MidletHost.State.DESTROYED, host.state());
    }

    @Test
    void afterTheLastSampleTheClockRunsOnSoReleaseRampsFinish() throws InterruptedException {
        FakeAudioLine line = new FakeAudioLine();
        AudioClock player = new AudioClock(line, silence(8000, 800));
        player.start();
        awaitWritten(line, 800);
        line.play(800);
        for (int i = 0; i < 2000 && player.seconds() <= 0.1; i++) {
            Thread.sleep(1);
        }
        assertTrue(player.finished());
        assertTrue(player.seconds() > 0.1, "keeps counting after the end");
        player.close();
    }
}
