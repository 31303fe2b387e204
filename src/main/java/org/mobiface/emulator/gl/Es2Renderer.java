package org.mobiface.emulator.gl;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2ES2;
import java.nio.Buffer;
import java.nio.ByteBuffer;
import java.nio.FloatBuffer;
import java.util.Objects;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.DrawList;
import org.mobiface.core.render.FaceCamera;
import org.mobiface.core.render.FaceShaders;
import org.mobiface.core.render.LightRig;

/**
 * The OpenGL ES 2.0 path, coded against JOGL's GL2ES2 (so it runs on a GLES2/3 context and on
 * desktop GL): GLSL ES 1.00 shaders with per-pixel Blinn-Phong lighting by {@link LightRig}, the
 * diffuse texture times the diffuse colour, one material per part, depth test, back-face culling
 * for closed parts ({@link DrawList}) and two-sided lighting for the open ones.
 *
 * <p>Vertex data: the blended positions and normals go into one dynamic VBO each frame with {@code
 * glBufferSubData} (positions, then normals); texture coordinates and indices are static VBOs. The
 * buffers, the frame's order and the wireframe are {@link AbstractFaceRenderer}'s, shared with
 * {@link Es1Renderer}.
 *
 * <p>Not thread-safe: use from the thread that holds the context.
 */
public final class Es2Renderer extends AbstractFaceRenderer<GL2ES2> implements FaceRenderer {
    private static final String VERTEX_SHADER = FaceShaders.VERTEX;

    private static final String FRAGMENT_SHADER = FaceShaders.FRAGMENT;

    private static final int A_POSITION = 0;
    private static final int A_NORMAL = 1;
    private static final int A_TEXCOORD = 2;

    private final FloatPoseBlend blend;
    private final float[] positions;
    private final float[] normals;
    private final FloatBuffer vertexData;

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

    /** With the core's blender for this pipeline, frontal camera. */
    public Es2Renderer(MorphMesh model) {
        this(model, PoseBlends.floatBlend(model, false), new FaceCamera(model.base().bounds(), 0));
    }

    public Es2Renderer(MorphMesh model, FloatPoseBlend blend, FaceCamera camera) {
        super("ES2", model, camera);
        this.blend = Objects.requireNonNull(blend, "blend");
        this.positions = new float[vertexComponents];
        this.normals = new float[vertexComponents];
        this.vertexData = vertexBytes().asFloatBuffer();
    }

    @Override
    public String pipeline() {
        return "GLES2 shaders (GLSL ES 1.00), per-pixel lighting, float vertices";
    }

    @Override
    GL2ES2 narrow(GL gl) {
        return gl.getGL2ES2();
    }

    @Override
    void initPipeline(GL2ES2 gl) {
        // Bound in A_POSITION, A_NORMAL, A_TEXCOORD order.
        program =
                ShaderProgram.link(
                        gl,
                        "shader",
                        VERTEX_SHADER,
                        FRAGMENT_SHADER,
                        "aPosition",
                        "aNormal",
                        "aTexCoord");
        uModelView = gl.glGetUniformLocation(program, "uModelView");
        uProjection = gl.glGetUniformLocation(program, "uProjection");
        uNormalMatrix = gl.glGetUniformLocation(program, "uNormalMatrix");
        uTexture = gl.glGetUniformLocation(program, "uTexture");
        uDiffuse = gl.glGetUniformLocation(program, "uDiffuse");
        uSpecular = gl.glGetUniformLocation(program, "uSpecular");
        uShininess = gl.glGetUniformLocation(program, "uShininess");
        uAmbient = gl.glGetUniformLocation(program, "uAmbient");
        uLightDir = gl.glGetUniformLocation(program, "uLightDir");
        uHalfVector = gl.glGetUniformLocation(program, "uHalfVector");
        uLightDiffuse = gl.glGetUniformLocation(program, "uLightDiffuse");
        uLightSpecular = gl.glGetUniformLocation(program, "uLightSpecular");
        uTwoSided = gl.glGetUniformLocation(program, "uTwoSided");
    }

    @Override
    Buffer texCoords(float[] uv, ByteBuffer room) {
        return room.asFloatBuffer().put(uv).flip();
    }

    @Override
    Buffer blend(float[] weights) {
        blend.blend(weights, positions, normals);
        vertexData.clear();
        return vertexData.put(positions).put(normals).flip();
    }

    @Override
    void beginParts(GL2ES2 gl) {
        gl.glUseProgram(program);
        gl.glUniformMatrix4fv(uProjection, 1, false, projection, 0);
        gl.glUniformMatrix4fv(uModelView, 1, false, view, 0);
        gl.glUniformMatrix3fv(uNormalMatrix, 1, false, normalMatrix, 0);
        gl.glUniform3fv(uAmbient, 1, LightRig.AMBIENT, 0);
        gl.glUniform3fv(uLightDir, LightRig.LIGHTS, LightRig.DIRECTIONS, 0);
        gl.glUniform3fv(uHalfVector, LightRig.LIGHTS, LightRig.HALF_VECTORS, 0);
        gl.glUniform3fv(uLightDiffuse, LightRig.LIGHTS, LightRig.DIFFUSE, 0);
        gl.glUniform3fv(uLightSpecular, LightRig.LIGHTS, LightRig.SPECULAR, 0);
        gl.glUniform1i(uTexture, 0);
        gl.glActiveTexture(GL.GL_TEXTURE0);
    }

    @Override
    void pointVertices(GL2ES2 gl, long normalsOffset) {
        gl.glEnableVertexAttribArray(A_POSITION);
        gl.glVertexAttribPointer(A_POSITION, 3, GL.GL_FLOAT, false, 0, 0L);
        gl.glEnableVertexAttribArray(A_NORMAL);
        gl.glVertexAttribPointer(A_NORMAL, 3, GL.GL_FLOAT, false, 0, normalsOffset);
    }

    @Override
    void pointTexCoords(GL2ES2 gl) {
        gl.glEnableVertexAttribArray(A_TEXCOORD);
        gl.glVertexAttribPointer(A_TEXCOORD, 2, GL.GL_FLOAT, false, 0, 0L);
    }

    @Override
    void shade(GL2ES2 gl, boolean twoSided, float[] diffuse, float[] specular, float shininess) {
        gl.glUniform1i(uTwoSided, twoSided ? 1 : 0);
        gl.glUniform4fv(uDiffuse, 1, diffuse, 0);
        gl.glUniform3fv(uSpecular, 1, specular, 0); // RGB of the RGBA
        gl.glUniform1f(uShininess, shininess);
    }

    @Override
    void endParts(GL2ES2 gl) {
        gl.glDisableVertexAttribArray(A_POSITION);
        gl.glDisableVertexAttribArray(A_NORMAL);
        gl.glDisableVertexAttribArray(A_TEXCOORD);
        gl.glUseProgram(0);
    }

    @Override
    void disposePipeline(GL2ES2 gl) {
        if (program != 0) {
            gl.glDeleteProgram(program);
            program = 0;
        }
    }
}
