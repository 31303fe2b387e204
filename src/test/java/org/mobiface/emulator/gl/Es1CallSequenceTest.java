package org.mobiface.emulator.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.jogamp.opengl.GL2ES1;
import com.jogamp.opengl.GLAutoDrawable;
import com.jogamp.opengl.GLEventListener;
import com.jogamp.opengl.GLOffscreenAutoDrawable;
import com.jogamp.opengl.GLProfile;
import java.io.IOException;
import java.io.InputStream;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Proxy;
import java.nio.Buffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.mobiface.core.format.BinaryModelFormat;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.FaceCamera;
import org.mobiface.core.render.Framing;

/**
 * The desktop ES 1.1 renderer's GL calls for the handset level (922 triangles) and one pose: its
 * init and one frame at 240×320, recorded through a proxy in front of a real native GLES1 context
 * (Mesa under Xvfb) and compared with {@code golden/es1-calls-922.txt}. The Android app's ES 1.1
 * renderer is held to the same file by its own test (android/: {@code Es11FaceRendererTest}), so
 * the two hosts issue the same calls, in kind and order, for the same pose.
 *
 * <p>A call is written as its name and arguments: integers as they are, floats to 4 decimals, float
 * arrays in full, int arrays (ids GL writes) as their length, buffers as their remaining elements.
 * Regenerate after an intended renderer change with {@code -Dmobiface.updateGoldens=true}.
 */
class Es1CallSequenceTest {
    static final Path GOLDEN =
            Paths.get("src/test/resources/org/mobiface/emulator/gl/golden/es1-calls-922.txt");

    /** The pose: an open mouth (viseme2) with half a smile. */
    static float[] pose(MorphMesh m) {
        float[] w = new float[m.targets().size()];
        w[m.targetIndex("viseme2")] = 1f;
        w[m.targetIndex("joy")] = 0.5f;
        return w;
    }

    @Test
    void desktopEs1FrameMatchesTheSharedCallSequence() throws Exception {
        MorphMesh model;
        try (InputStream in = Files.newInputStream(Paths.get("assets/lod/default-head-922.mfm"))) {
            model = BinaryModelFormat.read("default-head-922.mfm", in);
        }
        List<String> calls = record(model);
        String text = String.join("\n", calls) + "\n";
        if (Boolean.getBoolean("mobiface.updateGoldens")) {
            Files.write(GOLDEN, text.getBytes(StandardCharsets.UTF_8));
        }
        String golden = new String(Files.readAllBytes(GOLDEN), StandardCharsets.UTF_8);
        assertTrue(calls.contains("frame"), "the recording has its frame");
        assertEquals(golden, text, "the desktop ES1 renderer's calls changed; see the class doc");
    }

    private static List<String> record(MorphMesh model) throws IOException {
        boolean[] emulated = new boolean[1];
        GLProfile profile = OffscreenRenderer.profileFor(GlApi.ES1, emulated);
        assertTrue(!emulated[0], "native GLES1 (Mesa) is what the handset path is compared on");
        GLOffscreenAutoDrawable drawable =
                OffscreenRenderer.offscreenDrawable(profile, GlApi.ES1, 240, 320);
        List<String> calls = new ArrayList<>();
        Es1Renderer renderer =
                new Es1Renderer(
                        model,
                        PoseBlends.fixedBlend(model, true),
                        FaceCamera.of(model, Framing.FACE, 0));
        drawable.addGLEventListener(
                new GLEventListener() {
                    @Override
                    public void init(GLAutoDrawable d) {}

                    @Override
                    public void display(GLAutoDrawable d) {
                        GL2ES1 gl = recording(d.getGL().getGL2ES1(), calls);
                        calls.add("init");
                        renderer.init(gl);
                        calls.add("frame");
                        renderer.draw(gl, pose(model), 240, 320);
                        calls.add("end");
                        renderer.dispose(d.getGL());
                    }

                    @Override
                    public void reshape(GLAutoDrawable d, int x, int y, int w, int h) {}

                    @Override
                    public void dispose(GLAutoDrawable d) {}
                });
        try {
            drawable.display();
        } finally {
            drawable.destroy();
        }
        return calls;
    }

    /** A GL2ES1 that forwards to the real one and writes down every gl* call. */
    static GL2ES1 recording(GL2ES1 real, List<String> calls) {
        Object[] self = new Object[1];
        GL2ES1 proxy =
                (GL2ES1)
                        Proxy.newProxyInstance(
                                GL2ES1.class.getClassLoader(),
                                new Class<?>[] {GL2ES1.class},
                                (p, method, args) -> {
                                    String name = method.getName();
                                    if (name.equals("getGL2ES1") || name.equals("getGL")) {
                                        return self[0];
                                    }
                                    if (name.startsWith("gl")) {
                                        calls.add(describe(name, args));
                                    }
                                    try {
                                        return method.invoke(real, args);
                                    } catch (InvocationTargetException e) {
                                        throw e.getCause();
                                    }
                                });
        self[0] = proxy;
        return proxy;
    }

    /** One call as the golden file writes it (the Android test formats the same way). */
    static String describe(String name, Object[] args) {
        StringBuilder b = new StringBuilder(name).append('(');
        for (int i = 0; args != null && i < args.length; i++) {
            b.append(i == 0 ? "" : ", ");
            Object a = args[i];
            if (a instanceof Float f) {
                b.append(String.format(Locale.ROOT, "%.4f", f));
            } else if (a instanceof float[] fs) {
                b.append('[');
                for (int k = 0; k < fs.length; k++) {
                    b.append(k == 0 ? "" : " ").append(String.format(Locale.ROOT, "%.4f", fs[k]));
                }
                b.append(']');
            } else if (a instanceof int[] is) {
                b.append("int[").append(is.length).append(']');
            } else if (a instanceof Buffer buf) {
                b.append("buffer:").append(buf.remaining());
            } else {
                b.append(a); // integers, longs, booleans, null
            }
        }
        return b.append(')').toString();
    }
}
