package org.mobiface.emulator.gl;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2ES1;
import com.jogamp.opengl.GL2ES2;
import com.jogamp.opengl.GLAutoDrawable;
import com.jogamp.opengl.GLEventListener;
import com.jogamp.opengl.GLOffscreenAutoDrawable;
import com.jogamp.opengl.GLProfile;
import com.jogamp.opengl.fixedfunc.GLLightingFunc;
import com.jogamp.opengl.fixedfunc.GLMatrixFunc;
import com.jogamp.opengl.fixedfunc.GLPointerFunc;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.FloatBuffer;
import java.nio.ShortBuffer;
import java.util.Objects;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.render.DrawList;
import org.mobiface.core.render.FaceCamera;

/**
 * The baseline of the render benchmark: the least JOGL needs to put a mesh on an offscreen frame. A
 * plain {@link GLEventListener} on the same kind of drawable as {@link OffscreenRenderer} (same
 * profile, size, 4x MSAA), drawing one mesh's static VBO (float positions and normals, uploaded
 * once) with a single {@code glDrawElements}, back faces culled, one light, no texture, no
 * materials per part, no blending and no weights; then the multisample resolve and {@code
 * glReadPixels}, as any offscreen frame needs. What {@link OffscreenRenderer} costs above this is
 * the render loop's overhead.
 *
 * <p>On native GLES1 it uses fixed function; on any other profile a two-line shader.
 *
 * <p>Not thread-safe: create, draw and close on one thread.
 */
public final class BareMeshDraw implements AutoCloseable {
    private static final String VERTEX_SHADER =
            """
            #version 100
            attribute vec3 aPosition;
            attribute vec3 aNormal;
            uniform mat4 uMvp;
            uniform mat3 uNormalMatrix;
            varying float vLight;
            void main() {
                vLight = 0.2 + 0.8 * max(dot(uNormalMatrix * aNormal, vec3(0.0, 0.0, 1.0)), 0.0);
                gl_Position = uMvp * vec4(aPosition, 1.0);
            }
            """;

    private static final String FRAGMENT_SHADER =
            """
            #version 100
            precision mediump float;
            varying float vLight;
            void main() {
                gl_FragColor = vec4(vec3(vLight), 1.0);
            }
            """;

    private final GLOffscreenAutoDrawable drawable;
    private final int width;
    private final int height;
    private final ByteBuffer pixels;
    private RuntimeException failure;
    private boolean closed;

    private BareMeshDraw(GLOffscreenAutoDrawable drawable, int width, int height) {
        this.drawable = drawable;
        this.width = width;
        this.height = height;
        this.pixels = ByteBuffer.allocateDirect(width * height * 4);
    }

    /**
     * Opens the drawable on the profile {@link OffscreenRenderer} would take for the API and
     * uploads the mesh.
     *
     * @throws GlUnavailableException without a display or a usable profile
     */
    public static BareMeshDraw open(Mesh mesh, GlApi api, int width, int height) {
        return open(mesh, new FaceCamera(mesh.bounds(), 0), api, width, height);
    }

    /**
     * As above, through the given camera: the render benchmark passes the loop's own, so that both
     * sides of its ratio put the mesh on the same pixels.
     *
     * @throws GlUnavailableException without a display or a usable profile
     */
    public static BareMeshDraw open(
            Mesh mesh, FaceCamera camera, GlApi api, int width, int height) {
        Objects.requireNonNull(mesh, "mesh");
        Objects.requireNonNull(camera, "camera");
        OffscreenRenderer.checkSize(width, height);
        GLProfile profile = OffscreenRenderer.profileFor(api, new boolean[1]);
        GLOffscreenAutoDrawable d =
                OffscreenRenderer.offscreenDrawable(profile, api, width, height);
        BareMeshDraw b = new BareMeshDraw(d, width, height);
        d.setAutoSwapBufferMode(false);
        d.addGLEventListener(
                b.new Listener(mesh, camera, profile.getName().equals(GLProfile.GLES1)));
        try {
            b.drawFrame(); // runs init, then one frame
        } catch (RuntimeException e) {
            b.close();
            throw e;
        }
        return b;
    }

    /** One frame: clear, draw the mesh, resolve, read back. */
    public void drawFrame() {
        OpenDrawables.awaitExitIfExiting();
        if (closed) {
            throw new IllegalStateException("closed");
        }
        failure = null;
        drawable.display();
        if (failure != null) {
            throw failure;
        }
    }

    @Override
    public void close() {
        if (!closed) {
            closed = true;
            OpenDrawables.destroy(drawable);
        }
    }

    private final class Listener implements GLEventListener {
        private final Mesh mesh;
        private final boolean fixedFunction;
        private final int[] buffers = new int[2];
        private final float[] projection = new float[16];
        private final float[] view = new float[16];
        private final float[] normalMatrix = new float[9];
        private final float[] mvp = new float[16];
        private final FaceCamera camera;
        private int indexCount;
        private int vertexFloats;
        private int program;
        private int uMvp;
        private int uNormalMatrix;

        Listener(Mesh mesh, FaceCamera camera, boolean fixedFunction) {
            this.mesh = mesh;
            this.fixedFunction = fixedFunction;
            this.camera = camera;
        }

        @Override
        public void init(GLAutoDrawable d) {
            try {
                GL gl = d.getGL();
                float[] pos = mesh.positionsView();
                float[] nrm = mesh.normalsView();
                vertexFloats = pos.length;
                FloatBuffer data =
                        ByteBuffer.allocateDirect(pos.length * 8)
                                .order(ByteOrder.nativeOrder())
                                .asFloatBuffer();
                data.put(pos).put(nrm).flip();
                ShortBuffer indices = new DrawList(mesh).indices();
                indexCount = indices.remaining();
                gl.glGenBuffers(2, buffers, 0);
                gl.glBindBuffer(GL.GL_ARRAY_BUFFER, buffers[0]);
                gl.glBufferData(GL.GL_ARRAY_BUFFER, pos.length * 8L, data, GL.GL_STATIC_DRAW);
                gl.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
                gl.glBufferData(
                        GL.GL_ELEMENT_ARRAY_BUFFER, indexCount * 2L, indices, GL.GL_STATIC_DRAW);
                if (!fixedFunction) {
                    GL2ES2 es2 = gl.getGL2ES2();
                    program =
                            ShaderProgram.link(
                                    es2,
                                    "bare draw shader",
                                    VERTEX_SHADER,
                                    FRAGMENT_SHADER,
                                    "aPosition",
                                    "aNormal");
                    uMvp = es2.glGetUniformLocation(program, "uMvp");
                    uNormalMatrix = es2.glGetUniformLocation(program, "uNormalMatrix");
                }
                GlErrors.check(gl, "bare draw init");
            } catch (RuntimeException e) {
                failure = e;
            }
        }

        @Override
        public void display(GLAutoDrawable d) {
            if (failure != null) {
                return;
            }
            try {
                GL gl = d.getGL();
                camera.matrices(width, height, projection, view, normalMatrix);
                gl.glViewport(0, 0, width, height);
                gl.glClearColor(0.3f, 0.35f, 0.45f, 1f);
                gl.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT);
                gl.glEnable(GL.GL_DEPTH_TEST);
                // Back faces culled everywhere: the least raster work that shows the mesh (the
                // renderers cull closed parts only and draw open ones two-sided).
                gl.glFrontFace(GL.GL_CCW);
                gl.glEnable(GL.GL_CULL_FACE);
                gl.glCullFace(GL.GL_BACK);
                gl.glBindBuffer(GL.GL_ARRAY_BUFFER, buffers[0]);
                gl.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
                if (fixedFunction) {
                    drawFixed(gl.getGL2ES1());
                } else {
                    drawShaded(gl.getGL2ES2());
                }
                // The multisample resolve and read-back, as OffscreenRenderer's frames.
                OffscreenRenderer.resolveAndRead(d, gl, width, height, pixels);
                GlErrors.check(gl, "bare draw");
            } catch (RuntimeException e) {
                failure = e;
            }
        }

        private void drawFixed(GL2ES1 gl) {
            gl.glMatrixMode(GLMatrixFunc.GL_PROJECTION);
            gl.glLoadMatrixf(projection, 0);
            gl.glMatrixMode(GLMatrixFunc.GL_MODELVIEW);
            gl.glLoadMatrixf(view, 0);
            gl.glEnable(GLLightingFunc.GL_LIGHTING);
            gl.glEnable(GLLightingFunc.GL_LIGHT0);
            gl.glEnableClientState(GLPointerFunc.GL_VERTEX_ARRAY);
            gl.glVertexPointer(3, GL.GL_FLOAT, 0, 0L);
            gl.glEnableClientState(GLPointerFunc.GL_NORMAL_ARRAY);
            gl.glNormalPointer(GL.GL_FLOAT, 0, vertexFloats * 4L);
            gl.glDrawElements(GL.GL_TRIANGLES, indexCount, GL.GL_UNSIGNED_SHORT, 0L);
            gl.glDisableClientState(GLPointerFunc.GL_VERTEX_ARRAY);
            gl.glDisableClientState(GLPointerFunc.GL_NORMAL_ARRAY);
        }

        private void drawShaded(GL2ES2 gl) {
            for (int c = 0; c < 4; c++) {
                for (int r = 0; r < 4; r++) {
                    float sum = 0;
                    for (int k = 0; k < 4; k++) {
                        sum += projection[k * 4 + r] * view[c * 4 + k];
                    }
                    mvp[c * 4 + r] = sum;
                }
            }
            gl.glUseProgram(program);
            gl.glUniformMatrix4fv(uMvp, 1, false, mvp, 0);
            gl.glUniformMatrix3fv(uNormalMatrix, 1, false, normalMatrix, 0);
            gl.glEnableVertexAttribArray(0);
            gl.glVertexAttribPointer(0, 3, GL.GL_FLOAT, false, 0, 0L);
            gl.glEnableVertexAttribArray(1);
            gl.glVertexAttribPointer(1, 3, GL.GL_FLOAT, false, 0, vertexFloats * 4L);
            gl.glDrawElements(GL.GL_TRIANGLES, indexCount, GL.GL_UNSIGNED_SHORT, 0L);
            gl.glDisableVertexAttribArray(0);
            gl.glDisableVertexAttribArray(1);
            gl.glUseProgram(0);
        }

        @Override
        public void dispose(GLAutoDrawable d) {
            GL gl = d.getGL();
            gl.glDeleteBuffers(2, buffers, 0);
            if (program != 0) {
                gl.getGL2ES2().glDeleteProgram(program);
            }
        }

        @Override
        public void reshape(GLAutoDrawable d, int x, int y, int w, int h) {}
    }
}
