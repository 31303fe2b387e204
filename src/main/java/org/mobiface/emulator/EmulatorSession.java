package org.mobiface.emulator;

import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.function.Consumer;
import org.mobiface.core.app.FrameTimings;
import org.mobiface.core.app.FrameTimings.Stage;
import org.mobiface.core.app.MidletHost;
import org.mobiface.core.app.RenderLoop;
import org.mobiface.core.app.RiggedScene;
import org.mobiface.core.app.TalkingHeadMidlet;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.Framing;
import org.mobiface.core.rig.RoleMapping;
import org.mobiface.emulator.gl.GlApi;
import org.mobiface.emulator.gl.GlInfo;
import org.mobiface.emulator.gl.OffscreenRenderer;

/**
 * One run of the emulator: the phone window, a render thread that owns the GL context, the paced
 * render loop, the MIDlet host, and the keys. The render thread renders each frame OFFSCREEN with
 * an {@link OffscreenRenderer} (the device's framebuffer, exactly what {@code mobiface render}
 * writes to a video) and hands the pixels to the {@link EmulatorWindow}, which only shows them
 * inside the skin: the window never draws the face itself.
 *
 * <p>Keys (AWT key codes, from the window): space replays, 1 to 6 preview anger, disgust, joy,
 * fear, surprise, sadness, W toggles the wireframe, L cycles the levels of detail, H toggles the
 * HUD, P pauses and resumes (the MIDlet lifecycle), Esc quits. Key handling only sets flags or
 * calls the thread-safe MIDlet; GL state changes wait for the render thread's next frame.
 *
 * <p>{@link #run()} blocks the calling thread until the user quits or, with {@code exitWhenDone},
 * the talking head has nothing left to say. One session runs once. Thread-safe as described.
 */
public final class EmulatorSession {
    /** How long a HUD note ("one level", "paused") stays, in nanoseconds. */
    private static final long NOTE_NANOS = 2_000_000_000L;

    /** How often the HUD text is rebuilt (it allocates a string), in nanoseconds. */
    private static final long HUD_NANOS = 500_000_000L;

    /**
     * What to run.
     *
     * @param device the handset: screen size, fps cap, blend arithmetic, skin
     * @param api the GL pipeline (the profile's, or the {@code --gl} override)
     * @param title the window title
     * @param exitWhenDone end the session when the head is done speaking and input has ended
     * @param framing what the camera fits on screen
     */
    public record Settings(
            DeviceProfile device, GlApi api, String title, boolean exitWhenDone, Framing framing) {
        public Settings {
            Objects.requireNonNull(device, "device");
            Objects.requireNonNull(api, "api");
            Objects.requireNonNull(title, "title");
            Objects.requireNonNull(framing, "framing");
        }

        /** Settings with the default {@link Framing#FACE}. */
        public Settings(DeviceProfile device, GlApi api, String title, boolean exitWhenDone) {
            this(device, api, title, exitWhenDone, Framing.FACE);
        }
    }

    /**
     * What a session did, for the one-line summary.
     *
     * @param framesDrawn frames rendered and shown
     * @param framesDropped frames the loop skipped because it ran late
     * @param meanFps frames drawn per second of the loop's run
     * @param glPath e.g. {@code es1 (GLES1, native ES), fixed blend}
     * @param glInfo what the driver reported
     */
    public record Summary(
            long framesDrawn, long framesDropped, double meanFps, String glPath, GlInfo glInfo) {}

    private final Settings settings;
    private final RiggedScene scene;
    private final TalkingHeadMidlet head;
    private final MidletHost host;
    private final Consumer<GlInfo> onGlReady;
    private final boolean fixedBlend;

    private volatile boolean quit;
    private volatile boolean wireframeWanted;
    private volatile boolean hudOn;
    private volatile String note;
    private volatile long noteUntil;
    private volatile RenderLoop loop;
    private volatile boolean hudDirty;
    private boolean ran;

    // Render thread only.
    private EmulatorWindow window;
    private OffscreenRenderer renderer;
    private boolean wireframe;
    private int triangles;
    private final BufferedImage[] images = new BufferedImage[3];
    private int nextImage;
    private long hudAt;
    private long hudFrames;
    private double fps;
    private GlInfo info;
    private Runnable firstFrameShown;

    /**
     * @param levels the model at each level of detail, finest first (at least one)
     * @param head the talking head; the session's host drives its lifecycle
     * @param onGlReady told what the driver runs, once, on the render thread
     * @param warnings one-line warnings (targets the model lacks), at most one per level
     */
    public EmulatorSession(
            Settings settings,
            List<MorphMesh> levels,
            TalkingHeadMidlet head,
            Consumer<GlInfo> onGlReady,
            Consumer<String> warnings) {
        this(settings, levels, 0, head, onGlReady, warnings);
    }

    /**
     * As above, starting at level {@code startLevel} (an index into {@code levels}); L cycles on
     * from there and wraps to the finest.
     */
    public EmulatorSession(
            Settings settings,
            List<MorphMesh> levels,
            int startLevel,
            TalkingHeadMidlet head,
            Consumer<GlInfo> onGlReady,
            Consumer<String> warnings) {
        this.settings = settings;
        this.scene = new RiggedScene(head, levels, startLevel, this::switchLevel, warnings);
        this.head = head;
        this.host = new MidletHost(head);
        this.onGlReady = onGlReady;
        this.fixedBlend = settings.device().blending() == DeviceProfile.Blending.FIXED;
    }

    /**
     * How the model's targets play the animation's roles (the user's {@code --roles} file). Call
     * before {@link #run}. The camera frames each level as {@link Settings#framing()} says.
     */
    public void bindWith(RoleMapping roles) {
        scene.bindWith(roles);
    }

    /** The host of the talking head (its lifecycle: P pauses through it). */
    public MidletHost host() {
        return host;
    }

    /**
     * Opens the window, renders until quit (Esc, closing the window, {@link #quit()}) or, with
     * {@code exitWhenDone}, until the head is done; then closes everything.
     *
     * @throws org.mobiface.emulator.gl.GlUnavailableException if the GL profile cannot be had
     */
    public Summary run() throws InterruptedException {
        synchronized (this) {
            if (ran) {
                throw new IllegalStateException("a session runs once");
            }
            ran = true;
        }
        DeviceProfile d = settings.device();
        window =
                new EmulatorWindow(
                        settings.title(),
                        Skin.find(d.skin()),
                        d.screenWidth(),
                        d.screenHeight(),
                        this::onKey);
        for (int i = 0; i < images.length; i++) {
            images[i] =
                    new BufferedImage(
                            d.screenWidth(), d.screenHeight(), BufferedImage.TYPE_INT_RGB);
        }
        if (firstFrameShown != null) {
            window.whenFirstFrameShown(firstFrameShown);
        }
        window.open();
        Throwable[] failure = new Throwable[1];
        long[] loopNanos = new long[1];
        Thread render =
                new Thread(
                        () -> {
                            try {
                                renderUntilDone(loopNanos);
                            } catch (Throwable t) {
                                failure[0] = t;
                            } finally {
                                host.destroy();
                                if (renderer != null) {
                                    renderer.close();
                                }
                            }
                        },
                        "mobiface-render");
        render.start();
        try {
            render.join();
        } catch (InterruptedException e) {
            quit();
            render.join();
            throw e;
        } finally {
            window.close();
        }
        if (failure[0] instanceof RuntimeException r) {
            throw r;
        }
        if (failure[0] instanceof Error e) {
            throw e;
        }
        RenderLoop l = loop;
        long frames = l == null ? 0 : l.framesDrawn();
        double seconds = loopNanos[0] / 1e9;
        return new Summary(
                frames,
                l == null ? 0 : l.framesDropped(),
                seconds > 0 ? frames / seconds : 0,
                glPath(),
                info);
    }

    /**
     * Runs {@code r} once, on the AWT thread, when the window has shown its first frame. Call
     * before {@link #run()}.
     */
    public void whenFirstFrameShown(Runnable r) {
        firstFrameShown = r;
    }

    /** Ends the session after the current frame. Any thread. */
    public void quit() {
        quit = true;
        RenderLoop l = loop;
        if (l != null) {
            l.stop();
        }
    }

    private void renderUntilDone(long[] loopNanos) throws InterruptedException {
        scene.applyLevel();
        info = renderer.glInfo();
        onGlReady.accept(info);
        // The head starts speaking once GL is ready, so the first words are not spoken to a
        // black screen while the context is made.
        host.start();
        RenderLoop l =
                new RenderLoop(head.clock(), scene, this::renderFrame, settings.device().fpsCap());
        loop = l;
        long t0 = System.nanoTime();
        hudAt = t0;
        note("space replay  1-6 emotions\nW wire  L level  H hud  P pause  Esc");
        try {
            l.run(() -> !quit && !(settings.exitWhenDone() && head.isDone()));
        } finally {
            loopNanos[0] = System.nanoTime() - t0;
        }
    }

    /** The loop's renderer: renders offscreen, shows. Render thread; no per-frame garbage. */
    private void renderFrame(float[] modelWeights, FrameTimings timings) {
        if (wireframeWanted != wireframe) {
            wireframe = wireframeWanted;
            renderer.setWireframe(wireframe);
        }
        long t0 = System.nanoTime();
        BufferedImage image = images[nextImage];
        nextImage = (nextImage + 1) % images.length;
        // Blend, upload, draw and read back all happen inside render(); they are timed together.
        renderer.render(modelWeights, image);
        timings.add(Stage.DRAW, System.nanoTime() - t0);
        // Three images in turn: the one the window may still be painting is not drawn into until
        // two frames later. A paint delayed longer would show a torn frame; the loop never waits.
        window.show(image);
        long now = System.nanoTime();
        boolean interval = now - hudAt >= HUD_NANOS;
        if (interval) {
            long frames = timings.frames() + 1;
            fps = (frames - hudFrames) / ((now - hudAt) / 1e9);
            hudFrames = frames;
            hudAt = now;
        }
        if (interval || hudDirty) {
            hudDirty = false;
            window.setHud(hudText(now));
        }
    }

    /** The scene's level change: a renderer for the level's model. Render thread. */
    private void switchLevel(int wanted, MorphMesh model) {
        DeviceProfile d = settings.device();
        OffscreenRenderer next =
                OffscreenRenderer.open(
                        model,
                        settings.api(),
                        d.screenWidth(),
                        d.screenHeight(),
                        0,
                        fixedBlend,
                        settings.framing());
        if (renderer != null) {
            renderer.close();
        }
        renderer = next;
        renderer.setWireframe(wireframe);
        triangles = model.base().triangleCount();
    }

    private String glPath() {
        String blend = fixedBlend ? "fixed" : "float";
        if (info == null) {
            return settings.api().id() + ", " + blend + " blend";
        }
        return settings.api().id() + " (" + info.context() + "), " + blend + " blend";
    }

    private String hudText(long now) {
        String n = now < noteUntil ? note : null;
        if (!hudOn) {
            return n;
        }
        String text =
                String.format(
                        Locale.ROOT,
                        "%.1f fps (cap %d)  dropped %d%ntris %d  level %d/%d  blend %s%n%s%s",
                        fps,
                        settings.device().fpsCap(),
                        loop == null ? 0 : loop.framesDropped(),
                        triangles,
                        scene.level() + 1,
                        scene.levelCount(),
                        fixedBlend ? "fixed" : "float",
                        settings.api().id() + (info == null ? "" : " " + info.profile()),
                        host.state() == MidletHost.State.PAUSED ? "  PAUSED" : "");
        return n == null ? text : text + "\n" + n;
    }

    private void note(String text) {
        note = text;
        noteUntil = System.nanoTime() + NOTE_NANOS;
        hudDirty = true;
    }

    /** A key from the window (AWT thread), or from a test. */
    void onKey(int keyCode) {
        switch (keyCode) {
            case KeyEvent.VK_ESCAPE -> quit();
            case KeyEvent.VK_SPACE -> {
                head.replay();
                note("replay");
            }
            case KeyEvent.VK_W -> {
                wireframeWanted = !wireframeWanted;
                note(wireframeWanted ? "wireframe" : "filled");
            }
            case KeyEvent.VK_L -> {
                if (scene.levelCount() == 1) {
                    note("one level");
                } else {
                    scene.requestLevel(scene.wantedLevel() + 1);
                    note("level " + (scene.wantedLevel() + 1) + " of " + scene.levelCount());
                }
            }
            case KeyEvent.VK_H -> {
                hudOn = !hudOn;
                hudDirty = true;
            }
            case KeyEvent.VK_P -> {
                host.togglePause();
                note(host.state() == MidletHost.State.PAUSED ? "paused" : "resumed");
            }
            default -> {
                int k = emotionKey(keyCode);
                if (k >= 0) {
                    head.previewEmotion(TalkingHeadMidlet.PREVIEW_KEYS.get(k));
                    note(TalkingHeadMidlet.PREVIEW_KEYS.get(k).targetName());
                }
            }
        }
    }

    private static int emotionKey(int keyCode) {
        if (keyCode >= KeyEvent.VK_1 && keyCode <= KeyEvent.VK_6) {
            return keyCode - KeyEvent.VK_1;
        }
        if (keyCode >= KeyEvent.VK_NUMPAD1 && keyCode <= KeyEvent.VK_NUMPAD6) {
            return keyCode - KeyEvent.VK_NUMPAD1;
        }
        return -1;
    }
}
