package org.mobiface.android;

import android.opengl.GLES20;
import java.nio.Buffer;
import java.nio.ByteBuffer;
import java.nio.FloatBuffer;
import org.mobiface.core.mesh.FloatBlender;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.FaceShaders;
import org.mobiface.core.render.LightRig;

/**
 * The OpenGL ES 2.0 path on the phone, as the desktop's {@code Es2Renderer} draws it: the core's
 * {@link FaceShaders} (per-pixel Blinn-Phong by {@link LightRig}), float vertex arrays from the
 * core's {@link FloatBlender}, the frame order of {@link FaceFrameRenderer}. Chosen when the device
 * profile says {@code gl = es2}, as the desktop chooses.
 *
 * <p>Not thread-safe: the GL thread only; {@link #draw} allocates nothing.
 */
final class Es20FaceRenderer extends FaceFrameRenderer {
    private static final int A_POSITION = 0;
    private static final int A_NORMAL = 1;
    private static final int A_TEXCOORD = 2;

    private final FloatBlender blender;
    private final float[] fullWeights;
    private final float[] positions;
    private final float[] normals;
    private final FloatBuffer vertexData;
    private final GlCalls calls = new Gles20Calls();
    private int program;
    private int uModelView;
    private int uProjection;
    private int uNormalMatrix;
    private int uTexture;
    private int uDiffuse;
    private int uSpecular;
    private int uShininess;
    private int uAmbient;
    private int uLightDir;
    private int uHalfVector;
    private int uLightDiffuse;
    private int uLightSpecular;
    private int uTwoSided;

    Es20FaceRenderer(MorphMesh model) {
        super("ES2", model);
        this.blender = new FloatBlender(model);
        this.fullWeights = new float[model.targets().size()];
        this.positions = new float[vertexComponents];
        this.normals = new float[vertexComponents];
        this.vertexData = vertexBytes().asFloatBuffer();
    }

    @Override
    String pipeline() {
        return "GLES2 shaders (GLSL ES 1.00), per-pixel lighting, float vertices";
    }

    @Override
    GlCalls calls() {
        return calls;
    }

    @Override
    void initPipeline() {
        int vs = compile(GLES20.GL_VERTEX_SHADER, FaceShaders.VERTEX);
        int fs = compile(GLES20.GL_FRAGMENT_SHADER, FaceShaders.FRAGMENT);
        program = GLES20.glCreateProgram();
        GLES20.glAttachShader(program, vs);
        GLES20.glAttachShader(program, fs);
        GLES20.glBindAttribLocation(program, A_POSITION, "aPosition");
        GLES20.glBindAttribLocation(program, A_NORMAL, "aNormal");
        GLES20.glBindAttribLocation(program, A_TEXCOORD, "aTexCoord");
        GLES20.glLinkProgram(program);
        int[] ok = new int[1];
        GLES20.glGetProgramiv(program, GLES20.GL_LINK_STATUS, ok, 0);
        if (ok[0] == 0) {
            throw new IllegalStateException(
                    "shader link failed: " + GLES20.glGetProgramInfoLog(program));
        }
        GLES20.glDeleteShader(vs);
        GLES20.glDeleteShader(fs);
        uModelView = GLES20.glGetUniformLocation(program, "uModelView");
        uProjection = GLES20.glGetUniformLocation(program, "uProjection");
        uNormalMatrix = GLES20.glGetUniformLocation(program, "uNormalMatrix");
        uTexture = GLES20.glGetUniformLocation(program, "uTexture");
        uDiffuse = GLES20.glGetUniformLocation(program, "uDiffuse");
        uSpecular = GLES20.glGetUniformLocation(program, "uSpecular");
        uShininess = GLES20.glGetUniformLocation(program, "uShininess");
        uAmbient = GLES20.glGetUniformLocation(program, "uAmbient");
        uLightDir = GLES20.glGetUniformLocation(program, "uLightDir");
        uHalfVector = GLES20.glGetUniformLocation(program, "uHalfVector");
        uLightDiffuse = GLES20.glGetUniformLocation(program, "uLightDiffuse");
        uLightSpecular = GLES20.glGetUniformLocation(program, "uLightSpecular");
        uTwoSided = GLES20.glGetUniformLocation(program, "uTwoSided");
    }

    private static int compile(int type, String source) {
        int s = GLES20.glCreateShader(type);
        GLES20.glShaderSource(s, source);
        GLES20.glCompileShader(s);
        int[] ok = new int[1];
        GLES20.glGetShaderiv(s, GLES20.GL_COMPILE_STATUS, ok, 0);
        if (ok[0] == 0) {
            throw new IllegalStateException(
                    "shader compile failed: " + GLES20.glGetShaderInfoLog(s));
        }
        return s;
    }

    @Override
    Buffer texCoords(float[] uv, ByteBuffer room) {
        FloatBuffer f = room.asFloatBuffer();
        f.put(uv);
        ((Buffer) f).flip();
        return f;
    }

    @Override
    Buffer blend(float[] weights) {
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
        GLES20.glUseProgram(program);
        GLES20.glUniformMatrix4fv(uProjection, 1, false, projection, 0);
        GLES20.glUniformMatrix4fv(uModelView, 1, false, view, 0);
        GLES20.glUniformMatrix3fv(uNormalMatrix, 1, false, normalMatrix, 0);
        GLES20.glUniform3fv(uAmbient, 1, LightRig.AMBIENT, 0);
        GLES20.glUniform3fv(uLightDir, LightRig.LIGHTS, LightRig.DIRECTIONS, 0);
        GLES20.glUniform3fv(uHalfVector, LightRig.LIGHTS, LightRig.HALF_VECTORS, 0);
        GLES20.glUniform3fv(uLightDiffuse, LightRig.LIGHTS, LightRig.DIFFUSE, 0);
        GLES20.glUniform3fv(uLightSpecular, LightRig.LIGHTS, LightRig.SPECULAR, 0);
        GLES20.glUniform1i(uTexture, 0);
        GLES20.glActiveTexture(GLES20.GL_TEXTURE0);
    }

    @Override
    void pointVertices(int normalsOffset) {
        GLES20.glEnableVertexAttribArray(A_POSITION);
        GLES20.glVertexAttribPointer(A_POSITION, 3, GLES20.GL_FLOAT, false, 0, 0);
        GLES20.glEnableVertexAttribArray(A_NORMAL);
        GLES20.glVertexAttribPointer(A_NORMAL, 3, GLES20.GL_FLOAT, false, 0, normalsOffset);
    }

    @Override
    void pointTexCoords() {
        GLES20.glEnableVertexAttribArray(A_TEXCOORD);
        GLES20.glVertexAttribPointer(A_TEXCOORD, 2, GLES20.GL_FLOAT, false, 0, 0);
    }

    @Override
    void shade(boolean twoSided, float[] diffuse, float[] specular, float shininess) {
        GLES20.glUniform1i(uTwoSided, twoSided ? 1 : 0);
        GLES20.glUniform4fv(uDiffuse, 1, diffuse, 0);
        GLES20.glUniform3fv(uSpecular, 1, specular, 0);
        GLES20.glUniform1f(uShininess, shininess);
    }

    @Override
    void endParts() {
        GLES20.glDisableVertexAttribArray(A_POSITION);
        GLES20.glDisableVertexAttribArray(A_NORMAL);
        GLES20.glDisableVertexAttribArray(A_TEXCOORD);
        GLES20.glUseProgram(0);
    }

    @Override
    void dispose() {
        super.dispose();
        if (program != 0) {
            GLES20.glDeleteProgram(program);
            program = 0;
        }
    }

    /** The shared calls on GLES20's static bindings (the current EGL context). */
    private static final class Gles20Calls implements GlCalls {
        @Override
        public void glGenBuffers(int n, int[] ids, int offset) {
            GLES20.glGenBuffers(n, ids, offset);
        }

        @Override
        public void glDeleteBuffers(int n, int[] ids, int offset) {
            GLES20.glDeleteBuffers(n, ids, offset);
        }

        @Override
        public void glBindBuffer(int target, int id) {
            GLES20.glBindBuffer(target, id);
        }

        @Override
        public void glBufferData(int target, int size, Buffer data, int usage) {
            GLES20.glBufferData(target, size, data, usage);
        }

        @Override
        public void glBufferSubData(int target, int offset, int size, Buffer data) {
            GLES20.glBufferSubData(target, offset, size, data);
        }

        @Override
        public void glGenTextures(int n, int[] ids, int offset) {
            GLES20.glGenTextures(n, ids, offset);
        }

        @Override
        public void glDeleteTextures(int n, int[] ids, int offset) {
            GLES20.glDeleteTextures(n, ids, offset);
        }

        @Override
        public void glBindTexture(int target, int id) {
            GLES20.glBindTexture(target, id);
        }

        @Override
        public void glPixelStorei(int pname, int value) {
            GLES20.glPixelStorei(pname, value);
        }

        @Override
        public void glTexParameteri(int target, int pname, int value) {
            GLES20.glTexParameteri(target, pname, value);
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
            GLES20.glTexImage2D(
                    target, level, internalFormat, width, height, border, format, type, pixels);
        }

        @Override
        public void glViewport(int x, int y, int width, int height) {
            GLES20.glViewport(x, y, width, height);
        }

        @Override
        public void glClearColor(float r, float g, float b, float a) {
            GLES20.glClearColor(r, g, b, a);
        }

        @Override
        public void glClear(int mask) {
            GLES20.glClear(mask);
        }

        @Override
        public void glEnable(int cap) {
            GLES20.glEnable(cap);
        }

        @Override
        public void glDisable(int cap) {
            GLES20.glDisable(cap);
        }

        @Override
        public void glDepthFunc(int func) {
            GLES20.glDepthFunc(func);
        }

        @Override
        public void glFrontFace(int mode) {
            GLES20.glFrontFace(mode);
        }

        @Override
        public void glCullFace(int mode) {
            GLES20.glCullFace(mode);
        }

        @Override
        public void glActiveTexture(int unit) {
            GLES20.glActiveTexture(unit);
        }

        @Override
        public void glDrawElements(int mode, int count, int type, int offset) {
            GLES20.glDrawElements(mode, count, type, offset);
        }

        @Override
        public int glGetError() {
            return GLES20.glGetError();
        }
    }
}
