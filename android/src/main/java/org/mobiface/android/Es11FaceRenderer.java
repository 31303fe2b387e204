package org.mobiface.android;

import java.nio.Buffer;
import java.nio.ByteBuffer;
import java.nio.IntBuffer;
import javax.microedition.khronos.opengles.GL10;
import javax.microedition.khronos.opengles.GL11;
import org.mobiface.core.mesh.FixedPointBlender;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.FaceCamera;
import org.mobiface.core.render.LightRig;

/**
 * The paper's path on the phone: OpenGL ES 1.1 through GLSurfaceView's {@link GL11}, as the
 * desktop's {@code Es1Renderer} draws it. Every vertex array is 16.16 fixed point ({@code
 * GL_FIXED}) straight from the core's {@link FixedPointBlender}: blended positions and normals go
 * into one dynamic VBO per frame, texture coordinates (16.16 too) and indices are static VBOs.
 * Fixed-function lighting with the core's {@link LightRig} (two lights placed with an identity
 * model-view, scene ambient, {@code glMaterial} per part, {@code GL_NORMALIZE} because blended
 * normals are not unit length), the texture modulating the lit colour.
 *
 * <p>Not thread-safe: the GL thread only; {@link #draw} allocates nothing.
 */
final class Es11FaceRenderer extends FaceFrameRenderer {
    /** Each light's own ambient term: none (the scene ambient is LightRig's). */
    private static final float[] NO_AMBIENT = {0f, 0f, 0f, 1f};

    private final FixedPointBlender blender;
    private final float[] fullWeights;
    private final int[] positions;
    private final int[] normals;
    private final IntBuffer vertexData;
    private final float[] light = new float[4];
    private final Calls calls = new Calls();
    private GL11 gl;
    private boolean lightsOn;

    Es11FaceRenderer(MorphMesh model) {
        super("ES1", model);
        this.blender = new FixedPointBlender(model);
        this.fullWeights = new float[model.targets().size()];
        this.positions = new int[vertexComponents];
        this.normals = new int[vertexComponents];
        this.vertexData = vertexBytes().asIntBuffer();
    }

    /** The context of the calls that follow (GLSurfaceView hands it to every callback). */
    void use(GL10 context) {
        this.gl = (GL11) context;
    }

    @Override
    String pipeline() {
        return "GLES1.1 fixed function, per-vertex lighting, GL_FIXED 16.16 vertices";
    }

    @Override
    GlCalls calls() {
        return calls;
    }

    @Override
    void initPipeline() {
        lightsOn = false;
    }

    @Override
    Buffer texCoords(float[] uv, ByteBuffer room) {
        IntBuffer uvData = room.asIntBuffer();
        for (float f : uv) {
            uvData.put(Math.round(f * 65536f));
        }
        ((Buffer) uvData).flip();
        return uvData;
    }

    @Override
    Buffer blend(float[] weights) {
        // The blender reads one weight per target; fewer given count as 0.
        int n = Math.min(weights.length, fullWeights.length);
        System.arraycopy(weights, 0, fullWeights, 0, n);
        for (int i = n; i < fullWeights.length; i++) {
            fullWeights[i] = 0f;
        }
        blender.blend(fullWeights, positions, normals);
        ((Buffer) vertexData).clear();
        vertexData.put(positions).put(normals);
        ((Buffer) vertexData).flip();
        return vertexData;
    }

    @Override
    void beginParts() {
        gl.glShadeModel(GL10.GL_SMOOTH);
        // As on the desktop: the view's translation on the projection stack, the rotation alone
        // in the model-view, so both hosts load the same matrices.
        FaceCamera.moveTranslationToProjection(projection, view);
        gl.glMatrixMode(GL10.GL_PROJECTION);
        gl.glLoadMatrixf(projection, 0);
        gl.glMatrixMode(GL10.GL_MODELVIEW);
        gl.glLoadIdentity();
        lights();
        gl.glLoadMatrixf(view, 0);
        gl.glEnable(GL10.GL_NORMALIZE);
        gl.glEnable(GL10.GL_TEXTURE_2D);
        gl.glActiveTexture(GL10.GL_TEXTURE0);
        gl.glTexEnvi(GL10.GL_TEXTURE_ENV, GL10.GL_TEXTURE_ENV_MODE, GL10.GL_MODULATE);
    }

    @Override
    void pointVertices(int normalsOffset) {
        gl.glEnableClientState(GL10.GL_VERTEX_ARRAY);
        gl.glVertexPointer(3, GL10.GL_FIXED, 0, 0);
        gl.glEnableClientState(GL10.GL_NORMAL_ARRAY);
        gl.glNormalPointer(GL10.GL_FIXED, 0, normalsOffset);
    }

    @Override
    void pointTexCoords() {
        gl.glEnableClientState(GL10.GL_TEXTURE_COORD_ARRAY);
        gl.glTexCoordPointer(2, GL10.GL_FIXED, 0, 0);
    }

    @Override
    void shade(boolean twoSided, float[] diffuse, float[] specular, float shininess) {
        gl.glLightModelf(GL10.GL_LIGHT_MODEL_TWO_SIDE, twoSided ? 1f : 0f);
        gl.glMaterialfv(GL10.GL_FRONT_AND_BACK, GL10.GL_AMBIENT, diffuse, 0);
        gl.glMaterialfv(GL10.GL_FRONT_AND_BACK, GL10.GL_DIFFUSE, diffuse, 0);
        gl.glMaterialfv(GL10.GL_FRONT_AND_BACK, GL10.GL_SPECULAR, specular, 0);
        gl.glMaterialf(GL10.GL_FRONT_AND_BACK, GL10.GL_SHININESS, shininess);
    }

    @Override
    void endParts() {
        gl.glDisableClientState(GL10.GL_VERTEX_ARRAY);
        gl.glDisableClientState(GL10.GL_NORMAL_ARRAY);
        gl.glDisableClientState(GL10.GL_TEXTURE_COORD_ARRAY);
    }

    private void lights() {
        gl.glEnable(GL10.GL_LIGHTING);
        LightRig.ambient(light);
        gl.glLightModelfv(GL10.GL_LIGHT_MODEL_AMBIENT, light, 0);
        for (int i = 0; i < LightRig.LIGHTS; i++) {
            int id = GL10.GL_LIGHT0 + i;
            if (!lightsOn) {
                gl.glEnable(id);
            }
            LightRig.position(i, light);
            gl.glLightfv(id, GL10.GL_POSITION, light, 0);
            LightRig.diffuse(i, light);
            gl.glLightfv(id, GL10.GL_DIFFUSE, light, 0);
            LightRig.specular(i, light);
            gl.glLightfv(id, GL10.GL_SPECULAR, light, 0);
            gl.glLightfv(id, GL10.GL_AMBIENT, NO_AMBIENT, 0);
        }
        lightsOn = true;
    }

    /** The shared calls on the current GL11. */
    private final class Calls implements GlCalls {
        @Override
        public void glGenBuffers(int n, int[] ids, int offset) {
            gl.glGenBuffers(n, ids, offset);
        }

        @Override
        public void glDeleteBuffers(int n, int[] ids, int offset) {
            gl.glDeleteBuffers(n, ids, offset);
        }

        @Override
        public void glBindBuffer(int target, int id) {
            gl.glBindBuffer(target, id);
        }

        @Override
        public void glBufferData(int target, int size, Buffer data, int usage) {
            gl.glBufferData(target, size, data, usage);
        }

        @Override
        public void glBufferSubData(int target, int offset, int size, Buffer data) {
            gl.glBufferSubData(target, offset, size, data);
        }

        @Override
        public void glGenTextures(int n, int[] ids, int offset) {
            gl.glGenTextures(n, ids, offset);
        }

        @Override
        public void glDeleteTextures(int n, int[] ids, int offset) {
            gl.glDeleteTextures(n, ids, offset);
        }

        @Override
        public void glBindTexture(int target, int id) {
            gl.glBindTexture(target, id);
        }

        @Override
        public void glPixelStorei(int pname, int value) {
            gl.glPixelStorei(pname, value);
        }

        @Override
        public void glTexParameteri(int target, int pname, int value) {
            gl.glTexParameteri(target, pname, value);
        }

        @Override
        public void glTexImage2D(
                int target,
                int level,
                int internalFormat,
                int width,
                int height,
                int border,
                int format,
                int type,
                Buffer pixels) {
            gl.glTexImage2D(
                    target, level, internalFormat, width, height, border, format, type, pixels);
        }

        @Override
        public void glViewport(int x, int y, int width, int height) {
            gl.glViewport(x, y, width, height);
        }

        @Override
        public void glClearColor(float r, float g, float b, float a) {
            gl.glClearColor(r, g, b, a);
        }

        @Override
        public void glClear(int mask) {
            gl.glClear(mask);
        }

        @Override
        public void glEnable(int cap) {
            gl.glEnable(cap);
        }

        @Override
        public void glDisable(int cap) {
            gl.glDisable(cap);
        }

        @Override
        public void glDepthFunc(int func) {
            gl.glDepthFunc(func);
        }

        @Override
        public void glFrontFace(int mode) {
            gl.glFrontFace(mode);
        }

        @Override
        public void glCullFace(int mode) {
            gl.glCullFace(mode);
        }

        @Override
        public void glActiveTexture(int unit) {
            gl.glActiveTexture(unit);
        }

        @Override
        public void glDrawElements(int mode, int count, int type, int offset) {
            gl.glDrawElements(mode, count, type, offset);
        }

        @Override
        public int glGetError() {
            return gl.glGetError();
        }
    }
}
