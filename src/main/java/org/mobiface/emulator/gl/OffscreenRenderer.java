package org.mobiface.emulator.gl;

import com.jogamp.math.util.PMVMatrix4f;
import com.jogamp.opengl.GL;
import com.jogamp.opengl.GLAutoDrawable;
import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLContext;
import com.jogamp.opengl.GLDrawableFactory;
import com.jogamp.opengl.GLEventListener;
import com.jogamp.opengl.GLOffscreenAutoDrawable;
import com.jogamp.opengl.GLProfile;
import com.jogamp.opengl.util.glsl.fixedfunc.FixedFuncUtil;
import com.jogamp.opengl.util.glsl.fixedfunc.ShaderSelectionMode;
import java.awt.image.BufferedImage;
import java.awt.image.DataBufferInt;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.IntBuffer;
import java.util.Objects;
import org.mobiface.core.app.FrameTimings;
import org.mobiface.core.app.FrameTimings.Stage;
import org.mobiface.core.mesh.FixedPointBlender;
import org.mobiface.core.mesh.FloatBlender;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.FaceCamera;
import org.mobiface.core.render.Framing;

/**
 * Renders a face model without a window: a JOGL offscreen auto drawable (an FBO) on the real OpenGL
 * ES profile the {@link GlApi} asks for, one frame per {@link #render} call, read back with {@code
 * glReadPixels} into a {@link BufferedImage} (flipped, GL's rows run bottom-up).
 *
 * <p>Profiles: {@link GlApi#ES2} takes GLES2 (Mesa maps it to an ES 3.2 context), or desktop GL
 * with ES2 compatibility. {@link GlApi#ES1} takes native GLES1 (ES-CM 1.1) where the driver has it;
 * elsewhere it falls back to JOGL's fixed-function emulation over a GL2ES2 context, because a
 * desktop GL2 fixed-function context would not accept the {@code GL_FIXED} arrays. {@link
 * #glInfo()} says which one runs.
 *
 * <p>Multisampling: 4 samples are requested; the FBO resolves them when the frame is swapped. Where
 * the profile cannot multisample, the drawable is made without and the frame is aliased; {@link
 * GlInfo#samples()} tells (Mesa gives 4 on GLES1 and GLES2 alike).
 *
 * <p>Not thread-safe: create, render and close on one thread. {@link #close()} releases the GL
 * objects and the drawable.
 */
public final class OffscreenRenderer implements AutoCloseable {
    /** Multisample count requested. */
    public static final int SAMPLES = 4;

    private final FaceRenderer renderer;
    private final GLOffscreenAutoDrawable drawable;
    private final boolean emulate;
    private final int width;
    private final int height;
    private final ByteBuffer pixels;

    /** {@link #pixels} as ints, each pixel's bytes R, G, B, A little-endian: 0xAABBGGRR. */
    private final IntBuffer pixelInts;

    private float[] weights = new float[0];
    private FrameTimings timings;
    private long readbackStart;
    private RuntimeException failure;
    private GlInfo info;
    private boolean closed;

    private OffscreenRenderer(
            FaceRenderer renderer,
            GLOffscreenAutoDrawable drawable,
            boolean emulate,
            int width,
            int height) {
        this.renderer = renderer;
        this.drawable = drawable;
        this.emulate = emulate;
        this.width = width;
        this.height = height;
        this.pixels = ByteBuffer.allocateDirect(width * height * 4);
        this.pixelInts = pixels.duplicate().order(ByteOrder.LITTLE_ENDIAN).asIntBuffer();
    }

    /**
     * A renderer of the model on the given pipeline, blending as the pipeline's handsets did: 16.16
     * fixed point for ES 1.x, float for ES 2.0.
     */
    public static OffscreenRenderer open(
            MorphMesh model, GlApi api, int width, int height, double yawDegrees) {
        return open(model, api, width, height, yawDegrees, api != GlApi.ES2);
    }

    /**
     * A renderer of the model on the given pipeline with the chosen blending arithmetic (a device
     * profile's {@code blend} key): the core's {@link FixedPointBlender} or {@link FloatBlender},
     * converted to what the pipeline takes where the two differ.
     */
    public static OffscreenRenderer open(
            MorphMesh model,
            GlApi api,
            int width,
            int height,
            double yawDegrees,
            boolean fixedPoint) {
        return open(model, api, width, height, yawDegrees, fixedPoint, Framing.HEAD);
    }

    /**
     * As above, with the camera framing the model as {@code framing} says (the CLI's {@code
     * --framing}; {@link Framing#FACE} is what render, say, model sheet and bench use by default).
     */
    public static OffscreenRenderer open(
            MorphMesh model,
            GlApi api,
            int width,
            int height,
            double yawDegrees,
            boolean fixedPoint,
            Framing framing) {
        FaceCamera camera = FaceCamera.of(model, framing, yawDegrees);
        FaceRenderer r =
                api == GlApi.ES2
                        ? new Es2Renderer(model, PoseBlends.floatBlend(model, fixedPoint), camera)
                        : new Es1Renderer(model, PoseBlends.fixedBlend(model, fixedPoint), camera);
        return open(r, api, width, height);
    }

    /**
     * A renderer around a {@link FaceRenderer} built by the caller (with its own blender).
     *
     * @throws GlUnavailableException if OpenGL or the profile is missing (e.g. no DISPLAY)
     * @throws IllegalArgumentException if the renderer does not fit the API, or a size is not
     *     1..4096
     */
    public static OffscreenRenderer open(FaceRenderer renderer, GlApi api, int width, int height) {
        Objects.requireNonNull(renderer, "renderer");
        checkSize(width, height);
        if ((api == GlApi.ES2) != (renderer instanceof Es2Renderer)) {
            throw new IllegalArgumentException(
                    api.id()
                            + " needs "
                            + (api == GlApi.ES2 ? "an Es2Renderer" : "an Es1Renderer"));
        }
        boolean[] emulated = new boolean[1];
        GLProfile profile = profileFor(api, emulated);
        boolean emulate = emulated[0];
        GLOffscreenAutoDrawable drawable = offscreenDrawable(profile, api, width, height);
        OffscreenRenderer r = new OffscreenRenderer(renderer, drawable, emulate, width, height);
        drawable.setAutoSwapBufferMode(false);
        drawable.addGLEventListener(r.new Frame());
        try {
            r.display(); // runs init(): uploads and builds, so the first render is a normal frame
        } catch (RuntimeException e) {
            r.close();
            throw e;
        }
        return r;
    }

    /** A frame size both offscreen drawables take: 1..4096 each way. */
    static void checkSize(int width, int height) {
        if (width < 1 || height < 1 || width > 4096 || height > 4096) {
            throw new IllegalArgumentException("size " + width + "x" + height + " not 1..4096");
        }
    }

    /**
     * After a frame's draw calls, with the context current: swapping resolves the multisampled FBO
     * and binds the resolved one for reading; then its RGBA bytes, bottom row first, into {@code
     * pixels}.
     */
    static void resolveAndRead(GLAutoDrawable d, GL gl, int width, int height, ByteBuffer pixels) {
        d.swapBuffers();
        gl.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1);
        pixels.clear();
        gl.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, pixels);
    }

    /**
     * An FBO drawable of the size on the profile, with 4x multisampling where the profile can, else
     * without; depth 24 bits, alpha 8.
     */
    static GLOffscreenAutoDrawable offscreenDrawable(
            GLProfile profile, GlApi api, int width, int height) {
        GLOffscreenAutoDrawable drawable = null;
        for (int samples : new int[] {SAMPLES, 0}) {
            GLCapabilities caps = new GLCapabilities(profile);
            caps.setOnscreen(false);
            caps.setFBO(true);
            caps.setDepthBits(24);
            caps.setAlphaBits(8);
            caps.setSampleBuffers(samples > 0);
            caps.setNumSamples(Math.max(1, samples));
            try {
                drawable =
                        GLDrawableFactory.getFactory(profile)
                                .createOffscreenAutoDrawable(null, caps, null, width, height);
                OpenDrawables.add(drawable);
                break;
            } catch (RuntimeException e) {
                if (samples == 0) {
                    throw unavailable(api, e);
                }
            }
        }
        return drawable;
    }

    /**
     * The profile an API runs on: native GLES1 for ES1 where there is one, else the shader profile
     * (GLES2, or desktop GL2ES2); {@code emulate[0]} says whether ES1 goes through JOGL's
     * fixed-function emulation.
     *
     * @throws GlUnavailableException without a display or a usable profile
     */
    static GLProfile profileFor(GlApi api, boolean[] emulate) {
        if (noDisplay()) {
            // Checked before JOGL starts: its failed initialisation prints stack traces itself.
            throw new GlUnavailableException(
                    "OpenGL unavailable for "
                            + api.id()
                            + ": no DISPLAY set; run under xvfb-run -a or on a desktop",
                    null);
        }
        try {
            GlProbe.ensure();
            if (api == GlApi.ES1 && GLProfile.isAvailable(GLProfile.GLES1)) {
                emulate[0] = false;
                return GLProfile.get(GLProfile.GLES1);
            }
            emulate[0] = api != GlApi.ES2;
            return shaderProfile();
        } catch (GlUnavailableException e) {
            throw e;
        } catch (RuntimeException | Error e) {
            throw unavailable(api, e);
        }
    }

    /**
     * Starts JOGL's one-time probe of the GL profiles (about half a second) on a thread of its own
     * and returns at once, so that it runs while the caller reads its model, parses its script or
     * speaks; the first {@code open} then waits for it instead of starting it. Failures surface
     * from {@code open}, as without it. Nothing happens without a display.
     */
    public static void prepare() {
        GlProbe.startInBackground();
    }

    /** On Linux and the BSDs, JOGL needs an X11 (or XWayland) display to create any context. */
    static boolean noDisplay() {
        String os = System.getProperty("os.name", "").toLowerCase(java.util.Locale.ROOT);
        boolean x11 = os.contains("linux") || os.contains("bsd") || os.contains("sunos");
        String display = System.getenv("DISPLAY");
        return x11 && (display == null || display.isEmpty());
    }

    private static GLProfile shaderProfile() {
        if (GLProfile.isAvailable(GLProfile.GLES2)) {
            return GLProfile.get(GLProfile.GLES2);
        }
        if (GLProfile.isAvailable(GLProfile.GL2ES2)) {
            return GLProfile.getGL2ES2();
        }
        throw new GlUnavailableException(
                "OpenGL unavailable: no GLES2 or GL2ES2 profile"
                        + " (is there a display? DISPLAY="
                        + System.getenv("DISPLAY")
                        + "; run under xvfb-run -a"
                        + (GlProbe.desktopSkipped()
                                ? "; desktop GL was not probed, as EGL and GLES are installed:"
                                        + " -Dmobiface.gl.desktop=true probes it"
                                : "")
                        + ")",
                null);
    }

    private static GlUnavailableException unavailable(GlApi api, Throwable cause) {
        String display = System.getenv("DISPLAY");
        String why =
                display == null || display.isEmpty()
                        ? "no DISPLAY set; run under xvfb-run -a or on a desktop"
                        : firstLine(cause);
        return new GlUnavailableException("OpenGL unavailable for " + api.id() + ": " + why, cause);
    }

    private static String firstLine(Throwable t) {
        String m = String.valueOf(t.getMessage());
        int nl = m.indexOf('\n');
        return nl < 0 ? m : m.substring(0, nl);
    }

    /** What runs: driver strings, profile, native ES or emulated, samples. */
    public GlInfo glInfo() {
        return info;
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    /** Draws the next frames as a wireframe (triangle edges as lines), or filled again. */
    public void setWireframe(boolean on) {
        renderer.setWireframe(on);
    }

    /** Sets the camera for the next frames. */
    public void setCamera(FaceCamera camera) {
        renderer.setCamera(camera);
    }

    /** Renders the pose into a new opaque ARGB image. */
    public BufferedImage render(float[] weights) {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_ARGB);
        render(weights, image);
        return image;
    }

    /**
     * Renders the pose into the caller's image, which must be {@code TYPE_INT_ARGB} or {@code
     * TYPE_INT_RGB} of this renderer's size. Allocates nothing.
     */
    public void render(float[] weights, BufferedImage into) {
        render(weights, into, null);
    }

    /**
     * As {@link #render(float[], BufferedImage)}; with {@code timings} (measuring mode) it adds the
     * frame's blend, upload, draw and read-back times (the renderer calls {@code glFinish()}
     * between its stages so that each is counted where it was issued; the read-back includes the
     * multisample resolve, {@code glReadPixels} and the flip into the image). The caller adds its
     * weights time and calls {@link FrameTimings#frameDone()}. Null: the normal, unsynchronised
     * path.
     */
    public void render(float[] weights, BufferedImage into, FrameTimings timings) {
        if (into.getWidth() != width
                || into.getHeight() != height
                || (into.getType() != BufferedImage.TYPE_INT_ARGB
                        && into.getType() != BufferedImage.TYPE_INT_RGB)) {
            throw new IllegalArgumentException(
                    "need a " + width + "x" + height + " TYPE_INT_ARGB or TYPE_INT_RGB image");
        }
        this.weights = Objects.requireNonNull(weights, "weights");
        this.timings = timings;
        try {
            display();
        } finally {
            this.timings = null;
        }
        int[] out = ((DataBufferInt) into.getRaster().getDataBuffer()).getData();
        for (int y = 0; y < height; y++) {
            int dst = y * width;
            // GL row 0 is the bottom one; one bulk copy a row, then RGBA bytes to opaque ARGB.
            pixelInts.get((height - 1 - y) * width, out, dst, width);
            for (int x = dst; x < dst + width; x++) {
                int abgr = out[x]; // the bytes R, G, B, A read as a little-endian int
                out[x] = 0xFF000000 | (abgr & 0xFF) << 16 | abgr & 0xFF00 | (abgr >>> 16) & 0xFF;
            }
        }
        if (timings != null) {
            timings.add(Stage.READBACK, System.nanoTime() - readbackStart);
        }
    }

    private void display() {
        OpenDrawables.awaitExitIfExiting();
        if (closed) {
            throw new IllegalStateException("renderer closed");
        }
        failure = null;
        drawable.display();
        if (failure != null) {
            RuntimeException f = failure;
            failure = null;
            throw f;
        }
    }

    @Override
    public void close() {
        if (!closed) {
            closed = true;
            OpenDrawables.destroy(drawable); // runs dispose() with the context current
        }
    }

    /** The drawable's listener: everything GL happens here, with the context current. */
    private final class Frame implements GLEventListener {
        private GL gl;

        @Override
        public void init(GLAutoDrawable d) {
            try {
                // The emulation wraps the context's GL for the renderer only: wrapFixedFuncEmul
                // installs its wrapper in the context, and we put the real GL back, which the FBO
                // swap (the multisample resolve blit) needs.
                GL real = d.getGL();
                gl =
                        emulate
                                ? FixedFuncUtil.wrapFixedFuncEmul(
                                        real, ShaderSelectionMode.AUTO, (PMVMatrix4f) null)
                                : real;
                d.getContext().setGL(real);
                renderer.init(gl);
                GLContext ctx = d.getContext();
                info =
                        new GlInfo(
                                gl.glGetString(GL.GL_VENDOR),
                                gl.glGetString(GL.GL_RENDERER),
                                gl.glGetString(GL.GL_VERSION),
                                real.getGLProfile().getName(),
                                ctx.isGLES(),
                                emulate,
                                d.getChosenGLCapabilities().getSampleBuffers()
                                        ? d.getChosenGLCapabilities().getNumSamples()
                                        : 0,
                                renderer.pipeline());
            } catch (RuntimeException e) {
                failure = e;
            }
        }

        @Override
        public void display(GLAutoDrawable d) {
            if (failure != null || info == null) {
                return; // init failed; display() rethrows
            }
            try {
                renderer.draw(gl, weights, width, height, timings);
                if (timings != null) {
                    readbackStart = System.nanoTime();
                }
                resolveAndRead(d, gl, width, height, pixels);
                GlErrors.check(gl, "frame");
            } catch (RuntimeException e) {
                failure = e;
            }
        }

        @Override
        public void dispose(GLAutoDrawable d) {
            if (info != null) {
                renderer.dispose(gl);
            }
        }

        @Override
        public void reshape(GLAutoDrawable d, int x, int y, int w, int h) {}
    }
}
