package org.mobiface.emulator.gl;

import com.jogamp.nativewindow.NativeWindowFactory;
import com.jogamp.opengl.GLAutoDrawable;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.locks.LockSupport;

/**
 * Every GL drawable this JVM has open, so that none outlives it. A drawable holds an EGL display
 * connection; JOGL's own shutdown closes its displays and prints "EGLDisplayUtil: Open EGL Display
 * Connections" for every one still open, and SIGTERM (a supervisor, a window manager) skips the
 * commands' own close. So the first drawable registers a hook inside JOGL's shutdown, ahead of
 * JOGL's (NativeWindowFactory runs custom hooks before its own, the last added first), that
 * destroys every drawable still open. A render thread that reaches for its drawable afterwards
 * waits for the JVM to halt instead of failing with a trace on stderr.
 *
 * <p>Thread-safe. JOGL serialises {@code destroy()} with a {@code display()} in progress (the
 * drawable's lock), so the hook waits for the frame being drawn.
 */
final class OpenDrawables {
    private static final Set<GLAutoDrawable> OPEN = new LinkedHashSet<>();
    private static boolean hooked;
    private static volatile boolean exiting;

    private OpenDrawables() {}

    /** Tracks a drawable just created. */
    static synchronized void add(GLAutoDrawable d) {
        if (!hooked) {
            NativeWindowFactory.addCustomShutdownHook(true, OpenDrawables::destroyAll);
            hooked = true;
        }
        OPEN.add(d);
    }

    /** Destroys a drawable the normal way (its owner's close). */
    static void destroy(GLAutoDrawable d) {
        synchronized (OpenDrawables.class) {
            OPEN.remove(d);
        }
        d.destroy();
    }

    /**
     * Called before each use of a drawable: once the JVM is exiting, parks the calling thread
     * (until the JVM halts) rather than let it touch a destroyed drawable.
     */
    static void awaitExitIfExiting() {
        while (exiting) {
            LockSupport.park();
        }
    }

    private static void destroyAll() {
        exiting = true;
        List<GLAutoDrawable> left;
        synchronized (OpenDrawables.class) {
            left = new ArrayList<>(OPEN);
            OPEN.clear();
        }
        for (GLAutoDrawable d : left) {
            try {
                d.destroy();
            } catch (RuntimeException e) {
                // The JVM is going; a drawable that cannot be destroyed is released with it.
            }
        }
    }
}
