package org.mobiface.emulator.gl;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2ES1;
import com.jogamp.opengl.fixedfunc.GLLightingFunc;
import com.jogamp.opengl.fixedfunc.GLMatrixFunc;
import com.jogamp.opengl.fixedfunc.GLPointerFunc;
import java.nio.Buffer;
import java.nio.ByteBuffer;
import java.nio.IntBuffer;
import java.util.Objects;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.FaceCamera;
import org.mobiface.core.render.LightRig;

/**
 * The OpenGL ES 1.x path of the paper's handset, coded against JOGL's GL2ES1: fixed-function
 * lighting ({@code GL_LIGHTING}, the two lights of {@link LightRig}, {@code glMaterial} from each
 * part's {@link Material}, {@code GL_NORMALIZE} because blended normals are not unit length), the
 * texture modulated by the lit colour ({@code GL_TEXTURE_2D}, {@code GL_MODULATE}), depth test,
 * back-face culling for closed parts and two-sided lighting for open ones.
 *
 * <p>Every vertex array is 16.16 fixed point ({@code GL_FIXED}), as an FPU-less handset feeds it:
 * the blended positions and normals go into one dynamic VBO each frame with {@code
 * glBufferSubData}, texture coordinates and indices are static VBOs. Lighting is per vertex, so
 * highlights are softer than the ES 2.0 path's on coarse meshes. The buffers, the frame's order and
 * the wireframe are {@link AbstractFaceRenderer}'s, shared with {@link Es2Renderer}.
 *
 * <p>Not thread-safe: use from the thread that holds the context.
 */
public final class Es1Renderer extends AbstractFaceRenderer<GL2ES1> implements FaceRenderer {
    /** Each light's own ambient term: none (the scene ambient is LightRig's). */
    private static final float[] NO_AMBIENT = {0f, 0f, 0f, 1f};

    private final FixedPoseBlend blend;
    private final int[] positions;
    private final int[] normals;
    private final IntBuffer vertexData;
    private final float[] light = new float[4];
    private boolean lightsOn;

    /** With the core's blender for this pipeline, frontal camera. */
    public Es1Renderer(MorphMesh model) {
        this(model, PoseBlends.fixedBlend(model, true), new FaceCamera(model.base().bounds(), 0));
    }

    public Es1Renderer(MorphMesh model, FixedPoseBlend blend, FaceCamera camera) {
        super("ES1", model, camera);
        this.blend = Objects.requireNonNull(blend, "blend");
        this.positions = new int[vertexComponents];
        this.normals = new int[vertexComponents];
        this.vertexData = vertexBytes().asIntBuffer();
    }

    @Override
    public String pipeline() {
        return "GLES1 fixed function, per-vertex lighting, GL_FIXED 16.16 vertices";
    }

    @Override
    GL2ES1 narrow(GL gl) {
        return gl.getGL2ES1();
    }

    @Override
    void initPipeline(GL2ES1 gl) {
        lightsOn = false;
    }

    @Override
    Buffer texCoords(float[] uv, ByteBuffer room) {
        IntBuffer uvData = room.asIntBuffer();
        for (float f : uv) {
            uvData.put(Math.round(f * 65536f));
        }
        return uvData.flip();
    }

    @Override
    Buffer blend(float[] weights) {
        blend.blend(weights, positions, normals);
        vertexData.clear();
        return vertexData.put(positions).put(normals).flip();
    }

    @Override
    void beginParts(GL2ES1 gl) {
        gl.glShadeModel(GLLightingFunc.GL_SMOOTH);

        // The view's translation goes onto the projection stack, the model-view keeps only its
        // rotation: the same clip coordinates and, for directional light without a local viewer,
        // the same lighting; but JOGL's fixed-function emulation, which normalizes the normal as
        // a 4-vector after the inverse-transposed model-view, then keeps normals unit length.
        FaceCamera.moveTranslationToProjection(projection, view);
        gl.glMatrixMode(GLMatrixFunc.GL_PROJECTION);
        gl.glLoadMatrixf(projection, 0);
        gl.glMatrixMode(GLMatrixFunc.GL_MODELVIEW);
        // Lights are placed with an identity model-view, so their directions are view-aligned.
        gl.glLoadIdentity();
        lights(gl);
        gl.glLoadMatrixf(view, 0);

        if (gl.getContext().isGL2ES1()) {
            gl.glEnable(GLLightingFunc.GL_NORMALIZE);
        } // else JOGL's fixed-function emulation, whose shader normalizes and has no switch for it
        gl.glEnable(GL.GL_TEXTURE_2D);
        gl.glActiveTexture(GL.GL_TEXTURE0);
        gl.glTexEnvi(GL2ES1.GL_TEXTURE_ENV, GL2ES1.GL_TEXTURE_ENV_MODE, GL2ES1.GL_MODULATE);
    }

    @Override
    void pointVertices(GL2ES1 gl, long normalsOffset) {
        gl.glEnableClientState(GLPointerFunc.GL_VERTEX_ARRAY);
        gl.glVertexPointer(3, GL.GL_FIXED, 0, 0L);
        gl.glEnableClientState(GLPointerFunc.GL_NORMAL_ARRAY);
        gl.glNormalPointer(GL.GL_FIXED, 0, normalsOffset);
    }

    @Override
    void pointTexCoords(GL2ES1 gl) {
        gl.glEnableClientState(GLPointerFunc.GL_TEXTURE_COORD_ARRAY);
        gl.glTexCoordPointer(2, GL.GL_FIXED, 0, 0L);
    }

    @Override
    void shade(GL2ES1 gl, boolean twoSided, float[] diffuse, float[] specular, float shininess) {
        gl.glLightModelf(GL2ES1.GL_LIGHT_MODEL_TWO_SIDE, twoSided ? 1f : 0f);
        // The ambient reflectance is the diffuse colour, as LightRig's formula has it.
        gl.glMaterialfv(GL.GL_FRONT_AND_BACK, GLLightingFunc.GL_AMBIENT, diffuse, 0);
        gl.glMaterialfv(GL.GL_FRONT_AND_BACK, GLLightingFunc.GL_DIFFUSE, diffuse, 0);
        gl.glMaterialfv(GL.GL_FRONT_AND_BACK, GLLightingFunc.GL_SPECULAR, specular, 0);
        gl.glMaterialf(GL.GL_FRONT_AND_BACK, GLLightingFunc.GL_SHININESS, shininess);
    }

    @Override
    void endParts(GL2ES1 gl) {
        gl.glDisableClientState(GLPointerFunc.GL_VERTEX_ARRAY);
        gl.glDisableClientState(GLPointerFunc.GL_NORMAL_ARRAY);
        gl.glDisableClientState(GLPointerFunc.GL_TEXTURE_COORD_ARRAY);
    }

    @Override
    void disposePipeline(GL2ES1 gl) {} // fixed function: no GL objects of its own

    private void lights(GL2ES1 gl) {
        gl.glEnable(GLLightingFunc.GL_LIGHTING);
        LightRig.ambient(light);
        gl.glLightModelfv(GL2ES1.GL_LIGHT_MODEL_AMBIENT, light, 0);
        for (int i = 0; i < LightRig.LIGHTS; i++) {
            int id = GLLightingFunc.GL_LIGHT0 + i;
            if (!lightsOn) {
                // Once: JOGL's emulation warns on stderr about enabling an enabled light.
                gl.glEnable(id);
            }
            LightRig.position(i, light);
            gl.glLightfv(id, GLLightingFunc.GL_POSITION, light, 0);
            LightRig.diffuse(i, light);
            gl.glLightfv(id, GLLightingFunc.GL_DIFFUSE, light, 0);
            LightRig.specular(i, light);
            gl.glLightfv(id, GLLightingFunc.GL_SPECULAR, light, 0);
            gl.glLightfv(id, GLLightingFunc.GL_AMBIENT, NO_AMBIENT, 0);
        }
        lightsOn = true;
    }
}
