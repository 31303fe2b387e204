package org.mobiface.core.app;

/**
 * Owns a {@link Midlet}'s lifecycle the way a Java ME application manager does: paused -> active ->
 * paused ... -> destroyed. Transitions that make no sense (resume before start, anything after
 * destroy) are refused. Thread-safe: a window's key handler may pause while the render loop runs.
 */
public final class MidletHost {
    /** MIDP's states, plus LOADED for "constructed, never started". */
    public enum State {
        LOADED,
        ACTIVE,
        PAUSED,
        DESTROYED
    }

    private final Midlet midlet;
    private State state = State.LOADED;

    public MidletHost(Midlet midlet) {
        this.midlet = midlet;
    }

    public synchronized State state() {
        return state;
    }

    /** First start. */
    public synchronized void start() {
        require(State.LOADED, "start");
        midlet.startApp();
        state = State.ACTIVE;
    }

    public synchronized void pause() {
        require(State.ACTIVE, "pause");
        midlet.pauseApp();
        state = State.PAUSED;
    }

    public synchronized void resume() {
        require(State.PAUSED, "resume");
        midlet.startApp();
        state = State.ACTIVE;
    }

    /** Pauses when active, resumes when paused (the window's P key). */
    public synchronized void togglePause() {
        if (state == State.ACTIVE) {
            pause();
        } else if (state == State.PAUSED) {
            resume();
        }
    }

    /** Destroys the application; idempotent. */
    public synchronized void destroy() {
        if (state != State.DESTROYED) {
            midlet.destroyApp(true);
            state = State.DESTROYED;
        }
    }

    private void require(State expected, String what) {
        if (state != expected) {
            throw new IllegalStateException("cannot " + what + " when " + state);
        }
    }
}
