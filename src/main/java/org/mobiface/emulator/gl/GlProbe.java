package org.mobiface.emulator.gl;

import com.jogamp.nativewindow.AbstractGraphicsDevice;
import com.jogamp.nativewindow.NativeWindowFactory;
import com.jogamp.opengl.GLProfile;

/**
 * JOGL's one-time probe of the GL profiles, made to survive an X server that resets.
 *
 * <p>Xvfb, and any X server started without {@code -noreset}, resets itself each time its last
 * client disconnects, and hangs up on connections made while it resets. JOGL's probe opens and
 * closes display connections, and Mesa's EGL opens three more of its own for the X11 platform
 * (trying DRI3, then DRI2, then software). On an otherwise idle virtual display one of them can
 * land in a reset: {@code eglInitialize} fails with "xcb_connect failed", and JOGL maps no ES
 * profile for the rest of the JVM. The ES1 path then ran on desktop GL with JOGL's emulated fixed
 * function instead of native GLES1. Measured with plain {@code xvfb-run} on this machine's two
 * cores under four busy loops: 13 of 80 JVMs lost every ES profile (2 of them desktop GL too).
 *
 * <p>When the first probe finds no ES profile on X11, {@link #ensure()} holds one display
 * connection open for the rest of the JVM (a server does not reset while a client stays), shuts
 * JOGL's probe down and probes again. In the same measurement 21 of 80 first probes lost the ES
 * profiles and all 21 second probes found them, drawing on native GLES1. The launcher and CI start
 * Xvfb with {@code -noreset} as well, which removes the cause there.
 */
final class GlProbe {

    /** The calls the decision makes, so that a test can drive it without a display. */
    interface Jogl {
        void initSingleton();

        void shutdown();

        /** No ES profile was found, on a platform whose X server can reset. */
        boolean lostEsProfiles();

        /** Opens one display connection to keep for the JVM's life; false if it cannot. */
        boolean holdDisplay();
    }

    private static final Jogl REAL = new RealJogl();
    private static boolean probed;

    private GlProbe() {}

    /** Runs JOGL's probe once per JVM (again once if an X server reset lost the ES profiles). */
    static synchronized void ensure() {
        if (!probed) {
            probe(REAL);
            probed = true;
        }
    }

    /**
     * The probe's decision.
     *
     * @return whether it probed a second time
     */
    static boolean probe(Jogl jogl) {
        jogl.initSingleton();
        if (!jogl.lostEsProfiles() || !jogl.holdDisplay()) {
            return false;
        }
        jogl.shutdown();
        jogl.initSingleton();
        return true;
    }

    private static final class RealJogl implements Jogl {
        /** Never closed: it is what keeps the server from resetting under JOGL. */
        private AbstractGraphicsDevice held;

        @Override
        public void initSingleton() {
            GLProfile.initSingleton();
        }

        @Override
        public void shutdown() {
            GLProfile.shutdown();
        }

        @Override
        public boolean lostEsProfiles() {
            return NativeWindowFactory.TYPE_X11.equals(
                            NativeWindowFactory.getNativeWindowType(true))
                    && !GLProfile.isAvailable(GLProfile.GLES1)
                    && !GLProfile.isAvailable(GLProfile.GLES2);
        }

        @Override
        public boolean holdDisplay() {
            // The connection can itself meet a reset in progress; a reset takes milliseconds.
            for (int attempt = 0; attempt < 20; attempt++) {
                try {
                    AbstractGraphicsDevice device = NativeWindowFactory.createDevice(null, true);
                    device.open();
                    held = device;
                    return true;
                } catch (RuntimeException e) {
                    try {
                        Thread.sleep(50);
                    } catch (InterruptedException interrupted) {
                        Thread.currentThread().interrupt();
                        return false;
                    }
                }
            }
            return false;
        }
    }
}
