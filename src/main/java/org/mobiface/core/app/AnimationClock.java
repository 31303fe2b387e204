package org.mobiface.core.app;

/**
 * Where the animation's time comes from. While speech plays it is the audio line's frame position,
 * so lips stay on the sound even when frames drop; without audio it is the wall clock; offline it
 * is stepped frame by frame. Implementations are thread-safe: the render loop reads while the
 * lifecycle pauses and resumes.
 */
public interface AnimationClock {
    /** Seconds of animation time since start; frozen while paused. */
    double seconds();

    /** Starts from zero. */
    void start();

    /** Freezes the time (and the sound, where there is sound). */
    void pause();

    /** Continues from where {@link #pause()} froze it. */
    void resume();

    boolean isRunning();

    /** Releases what the clock holds (an audio line); idempotent. */
    default void close() {}
}
