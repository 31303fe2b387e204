package org.mobiface.core.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.script.Emotion;
import org.mobiface.core.speech.EmotionSpan;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSet;
import org.mobiface.core.viseme.VisemeSets;

/**
 * The talking head's lifecycle, clock, queue and preview, with fake audio lines and a fake time.
 */
class TalkingHeadMidletTest {
    private static final int RATE = 8000;
    private static final VisemeSet SET = VisemeSets.resolve(VisemeSets.DEFAULT);
    private static final AnimationOptions OPTIONS = AnimationOptions.builder().blink(false).build();

    private final List<FakeAudioLine> lines = new ArrayList<>();
    private final AtomicLong nanos = new AtomicLong();
    private final TalkingHeadMidlet head =
            new TalkingHeadMidlet(
                    SET,
                    OPTIONS,
                    u -> {
                        FakeAudioLine line = new FakeAudioLine();
                        synchronized (lines) {
                            lines.add(line);
                        }
                        return new AudioClock(line, u);
                    },
                    nanos::get);
    private final MidletHost host = new MidletHost(head);
    private final float[] weights = new float[head.targetCount()];

    /** "pau m aa pau", one second of silent audio; "aa" is viseme2 in Table 1. */
    private static Performance speech() {
        List<TimedLabel> phones = new ArrayList<>();
        phones.add(new TimedLabel("pau", 0, 2000));
        phones.add(new TimedLabel("m", 2000, 3000));
        phones.add(new TimedLabel("aa", 3000, 6000));
        phones.add(new TimedLabel("pau", 6000, RATE));
        Utterance u =
                new Utterance(
                        RATE,
                        new short[RATE],
                        Collections.singletonList(new TimedLabel("ma", 2000, 6000)),
                        phones,
                        Collections.<TimedLabel>emptyList(),
                        Collections.<EmotionSpan>emptyList(),
                        Collections.singletonList(new TimedLabel("ma", 0, RATE)));
        return Performance.of(u, SET, OPTIONS);
    }

    private FakeAudioLine line(int i) throws InterruptedException {
        for (int k = 0; k < 2000; k++) {
            synchronized (lines) {
                if (lines.size() > i && lines.get(i).written() == RATE) {
                    return lines.get(i);
                }
            }
            Thread.sleep(1);
        }
        throw new AssertionError("the player never wrote line " + i);
    }

    /** Time of the next frame, as the render loop reads it. */
    private double frameTime() {
        return head.clock().seconds();
    }

    private float weight(String target) {
        head.weightsAt(frameTime(), weights);
        return weights[head.targetNames().indexOf(target)];
    }

    @Test
    void targetsAreTheVisemeSetsThenTheEmotionsThenBlink() {
        List<String> names = head.targetNames();
        assertEquals("viseme1", names.get(0));
        assertTrue(names.contains("joy"));
        assertEquals("blink", names.get(names.size() - 7));
        assertEquals("sadnessClosed", names.get(names.size() - 1));
    }

    @Test
    void pauseStopsTheClockAndTheSoundAndResumeContinuesWhereItStopped()
            throws InterruptedException {
        head.enqueue(speech());
        head.endOfInput();
        host.start();
        assertEquals(0.0, frameTime());
        FakeAudioLine line = line(0);
        assertTrue(line.isStarted());
        line.play(2000);
        assertEquals(0.25, frameTime(), 1e-12);

        host.pause();
        assertFalse(line.isStarted(), "the sound stops");
        line.play(3000); // a stopped line plays nothing
        assertEquals(0.25, frameTime(), 1e-12);

        host.resume();
        assertTrue(line.isStarted());
        assertEquals(0.25, frameTime(), 1e-12, "resume continues where pause stopped");
        line.play(2000);
        assertEquals(0.5, frameTime(), 1e-12);
        assertEquals(1, head.utterancesSpoken());
        assertFalse(head.isDone());
        host.destroy();
        assertTrue(line.isClosed());
    }

    @Test
    void theMouthFollowsTheAudioClock() throws InterruptedException {
        head.enqueue(speech());
        host.start();
        frameTime();
        FakeAudioLine line = line(0);
        line.play(4500); // the middle of "aa"
        assertTrue(weight("viseme2") > 0.5f, "viseme2 at the middle of aa: " + weight("viseme2"));
        host.destroy();
    }

    @Test
    void replayRestartsAtZero() throws InterruptedException {
        head.enqueue(speech());
        host.start();
        frameTime();
        FakeAudioLine first = line(0);
        first.play(6000);
        assertEquals(0.75, frameTime(), 1e-12);

        head.replay();
        assertTrue(first.isClosed(), "the old take's line is closed");
        assertEquals(0.0, frameTime(), 1e-12);
        FakeAudioLine second = line(1);
        second.play(800);
        assertEquals(0.1, frameTime(), 1e-12);
        assertEquals(1, head.utterancesSpoken(), "a replay is not another utterance");
        host.destroy();
    }

    @Test
    void queuedPerformancesFollowEachOtherAndThenItIsDone() throws InterruptedException {
        head.enqueue(speech());
        head.enqueue(speech());
        host.start();
        frameTime();
        FakeAudioLine first = line(0);
        first.play(RATE);
        // Past the audio, the take runs on for its release tail on the wall clock.
        for (int k = 0;
                k < 5000 && frameTime() < 1.0 + TalkingHeadMidlet.RELEASE_TAIL_SECONDS;
                k++) {
            Thread.sleep(1);
        }
        assertEquals(0.0, frameTime(), 1e-12, "the second performance started at 0");
        assertEquals(2, head.utterancesSpoken());
        assertFalse(head.isDone(), "input not closed yet");
        head.endOfInput();
        assertFalse(head.isDone(), "the second is still playing");
        line(1).play(RATE);
        for (int k = 0; k < 5000 && !head.isDone(); k++) {
            frameTime();
            Thread.sleep(1);
        }
        assertTrue(head.isDone());
        host.destroy();
    }

    @Test
    void anInputLoopWaitsForRoomUntilTheQueuedPerformanceStarts() throws Exception {
        head.enqueue(speech());
        head.enqueue(speech());
        CountDownLatch room = new CountDownLatch(1);
        Thread reader =
                new Thread(
                        () -> {
                            try {
                                head.awaitQueueBelow(2);
                                room.countDown();
                            } catch (InterruptedException e) {
                                Thread.currentThread().interrupt();
                            }
                        });
        reader.start();
        assertFalse(
                room.await(200, TimeUnit.MILLISECONDS),
                "two performances wait: no room for a third");
        host.start();
        frameTime(); // the first take starts: one left in the queue
        assertTrue(room.await(5, TimeUnit.SECONDS), "room once one started");
        assertEquals(1, head.queued());
        reader.join();
        host.destroy();
    }

    @Test
    void destroyingTheHeadReleasesAWaitingInputLoop() throws Exception {
        head.enqueue(speech());
        Thread reader =
                new Thread(
                        () -> {
                            try {
                                head.awaitQueueBelow(1);
                            } catch (InterruptedException e) {
                                Thread.currentThread().interrupt();
                            }
                        });
        reader.start();
        host.start();
        host.destroy();
        reader.join(5000);
        assertFalse(reader.isAlive(), "the waiting loop was let go");
    }

    @Test
    void emotionPreviewRaisesThatEmotionsWeightThenLetsItGo() {
        host.start();
        assertEquals(0f, weight("surprise"));
        head.previewEmotion(Emotion.SURPRISE);
        nanos.addAndGet(750_000_000L); // the middle of the preview
        assertEquals(1f, weight("surprise"), 1e-6f);
        assertEquals(0f, weight("joy"));

        host.pause(); // the preview freezes with the clock
        nanos.addAndGet(5_000_000_000L);
        assertEquals(1f, weight("surprise"), 1e-6f);
        host.resume();

        nanos.addAndGet(650_000_000L); // 1.4 s: ramping out
        float out = weight("surprise");
        assertTrue(out > 0f && out < 0.5f, "ramping out: " + out);
        nanos.addAndGet(200_000_000L);
        assertEquals(0f, weight("surprise"));
        host.destroy();
    }

    @Test
    void previewEnvelopeRampsInHoldsAndRampsOut() {
        assertEquals(0, TalkingHeadMidlet.previewEnvelope(0));
        assertEquals(0.5, TalkingHeadMidlet.previewEnvelope(0.2), 1e-12);
        assertEquals(1, TalkingHeadMidlet.previewEnvelope(0.75), 1e-12);
        assertEquals(0.5, TalkingHeadMidlet.previewEnvelope(1.3), 1e-12);
        assertEquals(0, TalkingHeadMidlet.previewEnvelope(1.5));
    }

    @Test
    void withNothingQueuedTheFaceRestsAndInputEndIsDone() {
        host.start();
        assertEquals(0f, weight("viseme2"));
        assertFalse(head.isDone());
        head.endOfInput();
        assertTrue(head.isDone());
        assertEquals(0, head.utterancesSpoken());
        host.destroy();
    }
}
