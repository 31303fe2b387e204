package org.mobiface.android;

import java.lang.reflect.Proxy;
import java.nio.Buffer;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.microedition.khronos.opengles.GL11;

/**
 * A recording fake of GLSurfaceView's {@code GL10}/{@code GL11}: every call is written down in the
 * format of the desktop's {@code Es1CallSequenceTest} (name and arguments: integers as they are,
 * floats to 4 decimals, float arrays in full, int arrays as their length, buffers as their
 * remaining elements); names are handed out from 1 per kind, as Mesa does; {@code glGetError} says
 * no error. Nothing is drawn.
 */
final class RecordingGl {
    final List<String> calls = new ArrayList<>();
    final GL11 gl;
    private int nextBuffer = 1;
    private int nextTexture = 1;

    RecordingGl() {
        gl =
                (GL11)
                        Proxy.newProxyInstance(
                                GL11.class.getClassLoader(),
                                new Class<?>[] {GL11.class},
                                (p, method, args) -> {
                                    String name = method.getName();
                                    if (!name.startsWith("gl")) {
                                        return method.getName().equals("toString")
                                                ? "RecordingGl"
                                                : null;
                                    }
                                    calls.add(describe(name, args));
                                    if (name.equals("glGenBuffers")) {
                                        fill(
                                                (int[]) args[1],
                                                (Integer) args[2],
                                                (Integer) args[0],
                                                true);
                                    } else if (name.equals("glGenTextures")) {
                                        fill(
                                                (int[]) args[1],
                                                (Integer) args[2],
                                                (Integer) args[0],
                                                false);
                                    }
                                    Class<?> r = method.getReturnType();
                                    if (r == int.class) {
                                        return 0;
                                    }
                                    if (r == boolean.class) {
                                        return false;
                                    }
                                    return null;
                                });
    }

    private void fill(int[] ids, int offset, int n, boolean buffers) {
        for (int i = 0; i < n; i++) {
            ids[offset + i] = buffers ? nextBuffer++ : nextTexture++;
        }
    }

    /** The calls named {@code name}. */
    List<String> named(String name) {
        List<String> out = new ArrayList<>();
        for (String c : calls) {
            if (c.startsWith(name + "(")) {
                out.add(c);
            }
        }
        return out;
    }

    static String describe(String name, Object[] args) {
        StringBuilder b = new StringBuilder(name).append('(');
        for (int i = 0; args != null && i < args.length; i++) {
            b.append(i == 0 ? "" : ", ");
            Object a = args[i];
            if (a instanceof Float) {
                b.append(String.format(Locale.ROOT, "%.4f", (Float) a));
            } else if (a instanceof float[]) {
                float[] fs = (float[]) a;
                b.append('[');
                for (int k = 0; k < fs.length; k++) {
                    b.append(k == 0 ? "" : " ").append(String.format(Locale.ROOT, "%.4f", fs[k]));
                }
                b.append(']');
            } else if (a instanceof int[]) {
                b.append("int[").append(((int[]) a).length).append(']');
            } else if (a instanceof Buffer) {
                b.append("buffer:").append(((Buffer) a).remaining());
            } else {
                b.append(a);
            }
        }
        return b.append(')').toString();
    }
}
