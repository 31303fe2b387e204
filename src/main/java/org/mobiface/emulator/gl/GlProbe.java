package org.mobiface.emulator.gl;

import com.jogamp.nativewindow.AbstractGraphicsDevice;
import com.jogamp.nativewindow.NativeWindowFactory;
import com.jogamp.opengl.GLProfile;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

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
 *
 * <p>Two things keep the probe off the start-up's path. On X11 systems where the dynamic linker
 * finds EGL and GLES 2 (Mesa and NVIDIA's drivers install both), JOGL is told not to probe desktop
 * GL ({@code jogl.disable.opengldesktop}): the renderers run on the ES profiles there, desktop
 * GL2ES2 is only the fallback for a system without them, and probing its versions was a third of
 * the probe (0.19 s of 0.6 s on this machine's Mesa). {@code -Dmobiface.gl.desktop=true} probes it
 * anyway. And {@link #startInBackground()} runs the probe on a thread of its own while the caller
 * reads its model or speaks; {@link #ensure()} then waits for it rather than starting it.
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

    /** The shared libraries JOGL opens for the ES profiles. */
    static final List<String> ES_LIBRARIES = List.of("libEGL.so.1", "libGLESv2.so.2");

    private static boolean probed;
    private static boolean started;
    private static boolean desktopSkipped;

    /**
     * The probe's failure, a RuntimeException or an Error, thrown again to every later caller
     * (JOGL's probe runs only once).
     */
    private static Throwable failed;

    private GlProbe() {}

    /**
     * Runs JOGL's probe once per JVM (again once if an X server reset lost the ES profiles), or
     * waits for the one {@link #startInBackground()} started, and throws what it threw.
     */
    static synchronized void ensure() {
        if (failed instanceof RuntimeException e) {
            throw e;
        }
        if (failed instanceof Error e) {
            throw e;
        }
        if (probed) {
            return;
        }
        try {
            desktopSkipped = skipDesktopWhereEsIsInstalled();
            probe(REAL);
            probed = true;
        } catch (RuntimeException | Error e) {
            failed = e;
            throw e;
        }
    }

    /**
     * Starts the probe on a daemon thread and returns; {@link #ensure()} waits for it. Once per
     * JVM; nothing without a display (the renderer says so when it is opened).
     */
    static void startInBackground() {
        synchronized (GlProbe.class) {
            if (started || probed || OffscreenRenderer.noDisplay()) {
                return;
            }
            started = true;
        }
        Thread t =
                new Thread(
                        () -> {
                            try {
                                ensure();
                            } catch (RuntimeException | Error e) {
                                // Kept: the renderer's own ensure() throws it where it is opened.
                            }
                        },
                        "mobiface-gl-probe");
        t.setDaemon(true);
        t.start();
    }

    /** Whether JOGL was told not to probe desktop GL (for a failure's message). */
    static synchronized boolean desktopSkipped() {
        return desktopSkipped;
    }

    /**
     * Sets {@code jogl.disable.opengldesktop} before JOGL reads it, on X11 systems whose dynamic
     * linker has the ES libraries, unless the user decided ({@code mobiface.gl.desktop}, or the
     * JOGL property itself).
     *
     * @return whether desktop GL will not be probed
     */
    private static boolean skipDesktopWhereEsIsInstalled() {
        if (System.getProperty("jogl.disable.opengldesktop") != null) {
            return true;
        }
        String os = System.getProperty("os.name", "").toLowerCase(Locale.ROOT);
        boolean x11 = os.contains("linux") || os.contains("bsd");
        if (!x11
                || Boolean.getBoolean("mobiface.gl.desktop")
                || !esLibrariesInstalled(
                        Paths.get("/etc/ld.so.cache"), System.getenv("LD_LIBRARY_PATH"))) {
            return false;
        }
        System.setProperty("jogl.disable.opengldesktop", "true");
        return true;
    }

    /**
     * Whether the dynamic linker would find every one of {@link #ES_LIBRARIES}: named in glibc's
     * cache, or a file in one of {@code libraryPath}'s directories or the default ones.
     */
    static boolean esLibrariesInstalled(Path ldCache, String libraryPath) {
        String cache = "";
        try {
            if (Files.isRegularFile(ldCache)) {
                // The cache is binary; the library names are NUL-terminated ASCII inside it.
                cache = new String(Files.readAllBytes(ldCache), StandardCharsets.ISO_8859_1);
            }
        } catch (IOException | UncheckedIOException e) {
            cache = "";
        }
        List<String> dirs = new ArrayList<>();
        if (libraryPath != null) {
            for (String d : libraryPath.split(":")) {
                if (!d.isEmpty()) {
                    dirs.add(d);
                }
            }
        }
        dirs.addAll(List.of("/lib", "/usr/lib", "/lib64", "/usr/lib64", "/usr/local/lib"));
        for (String lib : ES_LIBRARIES) {
            boolean found = cache.contains(lib + '\0');
            for (int i = 0; !found && i < dirs.size(); i++) {
                found = Files.exists(Paths.get(dirs.get(i), lib));
            }
            if (!found) {
                return false;
            }
        }
        return true;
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
