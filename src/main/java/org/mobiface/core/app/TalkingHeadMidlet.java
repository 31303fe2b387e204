package org.mobiface.core.app;

import java.util.ArrayDeque;
import java.util.Collections;
import java.util.List;
import java.util.function.Function;
import java.util.function.LongSupplier;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.script.Emotion;
import org.mobiface.core.speech.EmotionSpan;
import org.mobiface.core.speech.TimedLabel;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSet;

/**
 * The talking head as a MIDlet: it says what the face looks like at time t and nothing about how it
 * is drawn. It holds the performance being spoken with its clock (an {@link AudioClock}, so the
 * animation time is the audio line's position, or a {@link WallClock} without sound), a queue of
 * performances still to speak (the interactive loop: "as the movements finish, the next text input
 * is processed in the same way"), replay, and the emotion preview overlay of keys 1 to 6.
 *
 * <p>A "take" is one playing of a performance with its own clock; replay starts a new take of the
 * same performance at 0. A take is finished once its audio, and a release tail of {@link
 * #RELEASE_TAIL_SECONDS} for the mouth to close, have passed; then the next queued performance
 * starts. With nothing to speak the face rests (the pose of a short silence).
 *
 * <p>The {@link MidletHost} drives the lifecycle: pause freezes the clock and stops the sound,
 * resume continues where it stopped. The render loop reads time through {@link #clock()} and
 * weights through {@link #weightsAt}; it reads them in that order on one thread, so both describe
 * the same take even when the take changes in between.
 *
 * <p>Thread-safe: keys (AWT thread), the synthesis thread ({@link #enqueue}) and the render thread
 * may call it at once; state changes are synchronized, {@link #weightsAt} is for the render thread.
 */
public final class TalkingHeadMidlet implements Midlet, RenderLoop.Scene {
    /** Seconds after the last sample before a take counts as finished: the mouth closes. */
    public static final double RELEASE_TAIL_SECONDS = 0.6;

    /** Length of an emotion preview (keys 1 to 6): ramp in, hold, ramp out. */
    public static final double PREVIEW_SECONDS = 1.5;

    /** Ramp-in and ramp-out time of a preview, each. */
    static final double PREVIEW_RAMP_SECONDS = 0.4;

    /** The emotions keys 1 to 6 preview, in key order. */
    public static final List<Emotion> PREVIEW_KEYS =
            Collections.unmodifiableList(
                    java.util.Arrays.asList(
                            Emotion.ANGER,
                            Emotion.DISGUST,
                            Emotion.JOY,
                            Emotion.FEAR,
                            Emotion.SURPRISE,
                            Emotion.SADNESS));

    private final Function<Utterance, AnimationClock> clocks;
    private final LongSupplier nanos;
    private final Take idle;
    private final List<String> targetNames;
    private final int[] emotionTargets; // animation index per PREVIEW_KEYS entry, -1 if absent
    private final ArrayDeque<Performance> queue = new ArrayDeque<>();
    private final WallClock previewClock;
    private final SceneClock sceneClock = new SceneClock();

    // Guarded by this.
    private Take current;
    private Take lastSpoken;
    private boolean started;
    private boolean paused;
    private boolean destroyed;
    private boolean inputClosed;
    private int spoken;
    private int previewTarget = -1;

    // Render thread only: the take of the frame being drawn (set by the clock read).
    private Take frame;

    /**
     * @param set the viseme set every performance uses (it fixes the animation's targets)
     * @param options the animation options every performance uses
     * @param clocks opens the clock of a spoken take: the host's audio out (the desktop's {@code
     *     SpeechPlayer.speakerOrWallClock}), a {@link WallClock} without sound
     */
    public TalkingHeadMidlet(
            VisemeSet set, AnimationOptions options, Function<Utterance, AnimationClock> clocks) {
        this(set, options, clocks, System::nanoTime);
    }

    /** As above, with the nanosecond source of the silent clocks and the preview (tests). */
    public TalkingHeadMidlet(
            VisemeSet set,
            AnimationOptions options,
            Function<Utterance, AnimationClock> clocks,
            LongSupplier nanos) {
        this.clocks = clocks;
        this.nanos = nanos;
        this.idle = new Take(rest(set, options), false);
        this.current = idle;
        this.targetNames = idle.performance.animation().targetNames();
        this.previewClock = new WallClock(nanos);
        this.emotionTargets = new int[PREVIEW_KEYS.size()];
        for (int i = 0; i < emotionTargets.length; i++) {
            emotionTargets[i] = targetNames.indexOf(PREVIEW_KEYS.get(i).targetName());
        }
    }

    /**
     * The face at rest: a performance of a tenth of a second of silence, no blink. It also tells
     * the animation's target names before anything was spoken.
     */
    static Performance rest(VisemeSet set, AnimationOptions options) {
        int rate = 16000;
        int n = rate / 10;
        Utterance silence =
                new Utterance(
                        rate,
                        new short[n],
                        Collections.<TimedLabel>emptyList(),
                        Collections.singletonList(new TimedLabel("pau", 0, n)),
                        Collections.<TimedLabel>emptyList(),
                        Collections.<EmotionSpan>emptyList(),
                        Collections.singletonList(new TimedLabel("rest", 0, n)));
        return Performance.of(silence, set, options.toBuilder().blink(false).build());
    }

    /** The animation's targets (viseme targets, six emotions, blink), the order of weightsAt. */
    public List<String> targetNames() {
        return targetNames;
    }

    @Override
    public int targetCount() {
        return targetNames.size();
    }

    /** The clock the render loop reads: the current take's time. Read-only: see the class. */
    public AnimationClock clock() {
        return sceneClock;
    }

    /** Queues a performance; it starts when the ones before it have finished. */
    public synchronized void enqueue(Performance p) {
        if (!p.animation().targetNames().equals(targetNames)) {
            throw new IllegalArgumentException(
                    "performance drives other targets than this head's: "
                            + p.animation().targetNames());
        }
        if (!destroyed) {
            queue.add(p);
        }
    }

    /**
     * Waits until fewer than {@code n} performances are queued behind the one playing (or the head
     * is destroyed). An input loop calls it before it reads the next line, so that text typed or
     * piped faster than it is spoken waits in its source instead of piling up here as audio: the
     * paper's "as the movements finish, the next text input is processed".
     *
     * @param n at least 1
     */
    public synchronized void awaitQueueBelow(int n) throws InterruptedException {
        if (n < 1) {
            throw new IllegalArgumentException("n must be at least 1");
        }
        while (!destroyed && queue.size() >= n) {
            wait();
        }
    }

    /** Performances queued and not yet started. */
    public synchronized int queued() {
        return queue.size();
    }

    /** No more performances will be queued: {@link #isDone()} may become true. */
    public synchronized void endOfInput() {
        inputClosed = true;
    }

    /** True when input has ended, nothing is queued and the last take has finished. */
    public synchronized boolean isDone() {
        return inputClosed && queue.isEmpty() && finished(current);
    }

    /** Takes started, replays excluded. */
    public synchronized int utterancesSpoken() {
        return spoken;
    }

    /** Speaks the current (or the last) performance again from its start; nothing if none. */
    public synchronized void replay() {
        Take last = current.spoken ? current : lastSpoken;
        if (last == null || destroyed) {
            return;
        }
        close(current);
        current = new Take(last.performance, true);
        lastSpoken = current;
        if (started && !paused) {
            begin(current);
        }
    }

    /** Ramps the emotion in over the current animation for {@link #PREVIEW_SECONDS}. */
    public synchronized void previewEmotion(Emotion emotion) {
        int k = PREVIEW_KEYS.indexOf(emotion);
        if (k < 0) {
            throw new IllegalArgumentException("no preview of " + emotion);
        }
        previewTarget = emotionTargets[k];
        previewClock.start();
        if (paused) {
            previewClock.pause();
        }
    }

    /** First start, and every resume (MIDP calls startApp for both). */
    @Override
    public synchronized void startApp() {
        if (!started) {
            started = true;
        } else {
            paused = false;
            if (current.clock != null) {
                current.clock.resume();
            }
            previewClock.resume();
        }
        advance();
    }

    @Override
    public synchronized void pauseApp() {
        paused = true;
        if (current.clock != null) {
            current.clock.pause();
        }
        previewClock.pause();
    }

    @Override
    public synchronized void destroyApp(boolean unconditional) {
        destroyed = true;
        queue.clear();
        notifyAll(); // an input loop waiting for room stops waiting
        close(current);
        current = idle;
    }

    /** Seconds of the current take (the frame's time), taking the next queued one when due. */
    private synchronized double tick() {
        advance();
        frame = current;
        return current.clock == null ? 0 : current.clock.seconds();
    }

    private void advance() {
        if (!started || paused || destroyed) {
            return;
        }
        if (!current.begun) {
            begin(current);
        }
        if (finished(current) && !queue.isEmpty()) {
            close(current);
            current = new Take(queue.poll(), true);
            lastSpoken = current;
            spoken++;
            begin(current);
            notifyAll(); // room for the next line (awaitQueueBelow)
        }
    }

    private void begin(Take t) {
        t.clock = t.spoken ? clocks.apply(t.performance.utterance()) : new WallClock(nanos);
        t.clock.start();
        t.begun = true;
    }

    private static boolean finished(Take t) {
        if (!t.spoken) {
            return true; // resting never holds up what is queued
        }
        return t.begun
                && t.clock.seconds()
                        >= t.performance.utterance().durationSeconds() + RELEASE_TAIL_SECONDS;
    }

    private static void close(Take t) {
        if (t.clock != null) {
            t.clock.close();
        }
    }

    /**
     * The weights of the frame whose time {@link #clock()} just gave, plus the emotion preview.
     * Render thread only; allocates nothing.
     */
    @Override
    public void weightsAt(double seconds, float[] out) {
        Take f = frame == null ? idle : frame;
        int target;
        double t;
        synchronized (this) {
            target = previewTarget;
            t = previewClock.seconds();
        }
        // The previewed emotion rises over whatever the script asked for and the other emotions
        // give way, after the blend rule (under paper the rule is applied again: sum <= 1).
        float p = target < 0 ? 0f : (float) previewEnvelope(t);
        f.performance.animation().evaluate(seconds, out, p > 0f ? target : -1, p);
    }

    /** 0 -> 1 (smoothstep) over the ramp, held, then back to 0 by {@link #PREVIEW_SECONDS}. */
    static double previewEnvelope(double t) {
        if (t <= 0 || t >= PREVIEW_SECONDS) {
            return 0;
        }
        double x = Math.min(1, Math.min(t, PREVIEW_SECONDS - t) / PREVIEW_RAMP_SECONDS);
        return x * x * (3 - 2 * x);
    }

    /** One playing of a performance. Guarded by the midlet's lock. */
    private static final class Take {
        final Performance performance;
        final boolean spoken;
        AnimationClock clock;
        boolean begun;

        Take(Performance performance, boolean spoken) {
            this.performance = performance;
            this.spoken = spoken;
        }
    }

    /** What the render loop reads as its clock; the host, not the loop, drives the lifecycle. */
    private final class SceneClock implements AnimationClock {
        @Override
        public double seconds() {
            return tick();
        }

        @Override
        public void start() {
            throw new UnsupportedOperationException("the MidletHost starts the talking head");
        }

        @Override
        public void pause() {
            throw new UnsupportedOperationException("the MidletHost pauses the talking head");
        }

        @Override
        public void resume() {
            throw new UnsupportedOperationException("the MidletHost resumes the talking head");
        }

        @Override
        public boolean isRunning() {
            synchronized (TalkingHeadMidlet.this) {
                return started && !paused && !destroyed;
            }
        }
    }
}
