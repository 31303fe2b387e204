package org.mobiface.android;

import static org.junit.Assert.assertArrayEquals;
import static org.junit.Assert.assertEquals;

import android.media.AudioFormat;
import android.media.AudioManager;
import android.media.AudioTrack;
import java.util.Collections;
import java.util.concurrent.Semaphore;
import org.junit.Test;
import org.junit.runner.RunWith;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.app.AudioClock;
import org.mobiface.core.app.MidletHost;
import org.mobiface.core.app.TalkingHeadMidlet;
import org.mobiface.core.speech.EmotionSpan;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSet;
import org.mobiface.core.viseme.VisemeSets;
import org.robolectric.RobolectricTestRunner;
import org.robolectric.annotation.Config;

/**
 * The AudioTrack's playback head as the animation's master clock through the core's talking head
 * and lifecycle. Robolectric's AudioTrack counts a written frame as played, so the track here lets
 * the player write only when the test says (as a phone's hardware takes samples only as fast as it
 * plays them): the head, and so the animation time, is where the test put it.
 */
@RunWith(RobolectricTestRunner.class)
@Config(sdk = 35)
public class AudioTrackClockTest {
    private static final int RATE = 16000;

    /** A streaming track whose writes wait for a permit each. */
    static final class GatedTrack extends AudioTrack {
        final Semaphore permits = new Semaphore(0);

        @SuppressWarnings("deprecation")
        GatedTrack() {
            super(
                    AudioManager.STREAM_MUSIC,
                    RATE,
                    AudioFormat.CHANNEL_OUT_MONO,
                    AudioFormat.ENCODING_PCM_16BIT,
                    4096,
                    AudioTrack.MODE_STREAM);
        }

        @Override
        public int write(byte[] data, int offset, int size) {
            try {
                permits.acquire();
            } catch (InterruptedException e) {
                return 0;
            }
            return super.write(data, offset, size);
        }
    }

    @Test
    public void playbackHeadDrivesAnimationTimeThroughPauseAndResume() {
        GatedTrack track = new GatedTrack();
        VisemeSet set = VisemeSets.resolve(VisemeSets.DEFAULT);
        AnimationOptions options = AnimationOptions.defaults();
        TalkingHeadMidlet head =
                new TalkingHeadMidlet(
                        set, options, u -> new AudioClock(new AudioTrackLine(track), u));
        MidletHost host = new MidletHost(head);
        Performance p = Performance.of(twoSecondsOfAa(), set, options);
        host.start();
        head.enqueue(p);
        head.clock().seconds(); // takes the queued performance: the player starts feeding

        // The player writes 20 ms a chunk (320 frames at 16 kHz).
        track.permits.release(10);
        Wait.until("10 chunks played", () -> track.getPlaybackHeadPosition() == 3200);
        assertEquals(0.2, head.clock().seconds(), 1e-9);
        assertEquals(AudioTrack.PLAYSTATE_PLAYING, track.getPlayState());
        float[] w = new float[head.targetCount()];
        float[] expected = new float[head.targetCount()];
        head.weightsAt(head.clock().seconds(), w);
        p.animation().evaluate(0.2, expected);
        assertArrayEquals("the animation is evaluated at the head's time", expected, w, 0f);

        host.pause();
        assertEquals("pause acts on the track", AudioTrack.PLAYSTATE_PAUSED, track.getPlayState());
        assertEquals("time is frozen while paused", 0.2, head.clock().seconds(), 1e-9);

        host.resume();
        assertEquals(AudioTrack.PLAYSTATE_PLAYING, track.getPlayState());
        assertEquals("resume continues from the pause", 0.2, head.clock().seconds(), 1e-9);
        track.permits.release(5);
        Wait.until("5 more chunks played", () -> track.getPlaybackHeadPosition() == 4800);
        assertEquals(0.3, head.clock().seconds(), 1e-9);
        host.destroy();
    }

    /** Two seconds of one open vowel: enough to be mid-utterance throughout. */
    static Utterance twoSecondsOfAa() {
        int n = 2 * RATE;
        return new Utterance(
                RATE,
                new short[n],
                Collections.singletonList(new TimedLabel("aa", 0, n)),
                Collections.singletonList(new TimedLabel("aa", 0, n)),
                Collections.<TimedLabel>emptyList(),
                Collections.<EmotionSpan>emptyList(),
                Collections.singletonList(new TimedLabel("speech", 0, n)));
    }
}
