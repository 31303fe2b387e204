package org.mobiface.emulator.gl;

import com.jogamp.opengl.GL;
import java.nio.Buffer;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.Objects;
import org.mobiface.core.app.FrameTimings;
import org.mobiface.core.app.FrameTimings.Stage;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.DrawList;
import org.mobiface.core.render.FaceCamera;
import org.mobiface.core.render.LightRig;

/**
 * What {@link Es1Renderer} and {@link Es2Renderer} do the same way, over the part of GL the two ES
 * intersections share: the buffer objects (one dynamic VBO for the blended positions then normals,
 * static VBOs for texture coordinates and the {@link DrawList}'s indices, the wireframe's edge list
 * made on first use), the textures, the frame's order (blend, upload, clear, parts in draw-list
 * order with their culling, texture and material) and the measuring mode of {@link FrameTimings}. A
 * subclass supplies only what differs: how it blends into its vertex format, how it points GL at
 * the arrays, and how it lights and shades (fixed-function state, or a shader's uniforms).
 *
 * <p>The public methods implement {@link FaceRenderer} for both subclasses, which list the
 * interface themselves so that it stays sealed to exactly the two of them.
 *
 * <p>Not thread-safe: use from the thread that holds the context.
 *
 * @param <G> the GL intersection the subclass is coded against ({@code GL2ES1} or {@code GL2ES2})
 */
abstract sealed class AbstractFaceRenderer<G extends GL> permits Es1Renderer, Es2Renderer {
    /** Colour of the wireframe's lines (RGBA; the ES 2.0 shader's vec3 specular reads RGB). */
    private static final float[] WIRE_COLOUR = {0.55f, 1f, 0.6f, 1f};

    private static final float WIRE_SHININESS = 8f;

    private static final DrawList.Range[] NO_RANGES = new DrawList.Range[0];

    final MorphMesh model;
    final DrawList drawList;

    /** Floats (or 16.16 ints) of the positions, and of the normals after them in the VBO. */
    final int vertexComponents;

    /** Per draw-list range: RGBA diffuse (also the ambient reflectance, as LightRig has it). */
    private final float[][] diffuse;

    /**
     * Per range: RGBA specular; glMaterial takes four components, the shader's vec3 the first 3.
     */
    private final float[][] specular;

    private final float[] shininess;
    final float[] projection = new float[16];
    final float[] view = new float[16];
    final float[] normalMatrix = new float[9];
    private final String initCheck;
    private FaceCamera camera;

    private final int[] buffers = new int[3]; // dynamic vertices, static texcoords, indices
    private final int[] lineBuffer = new int[1]; // wireframe edges, made on first use
    private int lineCount;
    private boolean wireframe;
    private int[] textures = new int[0];

    /**
     * @param api "ES1" or "ES2", for the GL error check after {@link #init}
     */
    AbstractFaceRenderer(String api, MorphMesh model, FaceCamera camera) {
        this.initCheck = api + " renderer init";
        this.model = Objects.requireNonNull(model, "model");
        this.camera = Objects.requireNonNull(camera, "camera");
        this.drawList = new DrawList(model.base());
        this.vertexComponents = model.base().vertexCount() * 3;
        DrawList.Range[] ranges = drawList.ranges();
        diffuse = new float[ranges.length][];
        specular = new float[ranges.length][];
        shininess = new float[ranges.length];
        for (int i = 0; i < ranges.length; i++) {
            Material m = ranges[i].material();
            diffuse[i] = m.diffuse();
            float[] s = m.specular();
            specular[i] = new float[] {s[0], s[1], s[2], 1f};
            // pow(h, 0) is 1 everywhere, as in fixed function; keep the exponent in GL's range.
            shininess[i] = Math.max(0f, Math.min(128f, m.shininess()));
        }
    }

    /** Room for the dynamic VBO's data: positions then normals, 4 bytes a component. */
    final ByteBuffer vertexBytes() {
        return nativeBytes(vertexComponents * 2 * 4);
    }

    private static ByteBuffer nativeBytes(int count) {
        return ByteBuffer.allocateDirect(count).order(ByteOrder.nativeOrder());
    }

    /** The GL the subclass is coded against, from the host's. */
    abstract G narrow(GL gl);

    /** Builds the pipeline's own GL objects and resets its per-context state; first in init. */
    abstract void initPipeline(G gl);

    /**
     * The static texture coordinates in the pipeline's format, written into {@code room} (direct,
     * native order, 4 bytes per component, at least 4 bytes), flipped for upload.
     */
    abstract Buffer texCoords(float[] uv, ByteBuffer room);

    /**
     * Blends the pose into the vertex data, positions then normals, 4 bytes a component, flipped
     * for upload. Per frame: allocates nothing.
     */
    abstract Buffer blend(float[] weights);

    /**
     * After the viewport is cleared: the transforms of {@link #projection}, {@link #view} and
     * {@link #normalMatrix}, the lights, the texture unit.
     */
    abstract void beginParts(G gl);

    /** With the dynamic VBO bound: positions at offset 0, normals at {@code normalsOffset}. */
    abstract void pointVertices(G gl, long normalsOffset);

    /** With the texture-coordinate VBO bound. */
    abstract void pointTexCoords(G gl);

    /**
     * The lighting of the next draw call: two-sided for open parts and lines, and the material (the
     * ambient reflectance is the diffuse colour).
     */
    abstract void shade(G gl, boolean twoSided, float[] diffuse, float[] specular, float shininess);

    /** After the draw calls: undoes {@link #pointVertices} and {@link #pointTexCoords}. */
    abstract void endParts(G gl);

    /** Deletes what {@link #initPipeline} made. */
    abstract void disposePipeline(G gl);

    public final void setWireframe(boolean on) {
        wireframe = on;
    }

    public final void setCamera(FaceCamera camera) {
        this.camera = Objects.requireNonNull(camera, "camera");
    }

    public final void init(GL glBase) {
        G gl = narrow(glBase);
        initPipeline(gl);
        lineBuffer[0] = 0; // a new context has none yet
        gl.glGenBuffers(3, buffers, 0);
        gl.glBindBuffer(GL.GL_ARRAY_BUFFER, buffers[0]);
        gl.glBufferData(GL.GL_ARRAY_BUFFER, vertexComponents * 2 * 4L, null, GL.GL_DYNAMIC_DRAW);
        float[] uv = model.base().texCoordsView();
        Buffer uvData = texCoords(uv, nativeBytes(Math.max(4, uv.length * 4)));
        gl.glBindBuffer(GL.GL_ARRAY_BUFFER, buffers[1]);
        gl.glBufferData(GL.GL_ARRAY_BUFFER, uv.length * 4L, uvData, GL.GL_STATIC_DRAW);
        gl.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
        gl.glBufferData(
                GL.GL_ELEMENT_ARRAY_BUFFER,
                drawList.indices().remaining() * 2L,
                drawList.indices(),
                GL.GL_STATIC_DRAW);
        gl.glBindBuffer(GL.GL_ARRAY_BUFFER, 0);
        gl.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, 0);
        textures = TextureUpload.upload(gl, drawList.textureImages(model.base()));
        GlErrors.check(gl, initCheck);
    }

    public final void draw(
            GL glBase, float[] weights, int width, int height, FrameTimings timings) {
        G gl = narrow(glBase);
        long start = timings == null ? 0 : System.nanoTime();
        Buffer vertexData = blend(weights);
        long t0 = 0;
        if (timings != null) {
            t0 = System.nanoTime();
            timings.add(Stage.BLEND, t0 - start);
        }
        // Upload first: the frame's only per-frame data, one glBufferSubData.
        gl.glBindBuffer(GL.GL_ARRAY_BUFFER, buffers[0]);
        gl.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, vertexData.remaining() * 4L, vertexData);
        if (timings != null) {
            gl.glFinish();
            long t = System.nanoTime();
            timings.add(Stage.UPLOAD, t - t0);
            t0 = t;
        }
        camera.matrices(width, height, projection, view, normalMatrix);

        gl.glViewport(0, 0, width, height);
        float[] bg = LightRig.BACKGROUND;
        gl.glClearColor(bg[0], bg[1], bg[2], bg[3]);
        gl.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT);
        gl.glEnable(GL.GL_DEPTH_TEST);
        gl.glDepthFunc(GL.GL_LEQUAL);
        gl.glFrontFace(GL.GL_CCW);
        gl.glCullFace(GL.GL_BACK);
        beginParts(gl);

        gl.glBindBuffer(GL.GL_ARRAY_BUFFER, buffers[0]);
        pointVertices(gl, vertexComponents * 4L);
        gl.glBindBuffer(GL.GL_ARRAY_BUFFER, buffers[1]);
        pointTexCoords(gl);
        gl.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, buffers[2]);

        DrawList.Range[] ranges = drawList.ranges();
        if (wireframe) {
            // Lit lines in one colour on the white texture: the mesh's shape without its skin.
            gl.glDisable(GL.GL_CULL_FACE);
            gl.glBindTexture(GL.GL_TEXTURE_2D, textures[textures.length - 1]);
            shade(gl, true, WIRE_COLOUR, WIRE_COLOUR, WIRE_SHININESS);
            bindLines(gl);
            gl.glDrawElements(GL.GL_LINES, lineCount, GL.GL_UNSIGNED_SHORT, 0L);
            ranges = NO_RANGES;
        }
        for (int i = 0; i < ranges.length; i++) {
            DrawList.Range r = ranges[i];
            if (r.cull()) {
                gl.glEnable(GL.GL_CULL_FACE);
            } else {
                gl.glDisable(GL.GL_CULL_FACE);
            }
            int slot = r.textureSlot() < 0 ? textures.length - 1 : r.textureSlot();
            gl.glBindTexture(GL.GL_TEXTURE_2D, textures[slot]);
            shade(gl, !r.cull(), diffuse[i], specular[i], shininess[i]);
            gl.glDrawElements(GL.GL_TRIANGLES, r.count(), GL.GL_UNSIGNED_SHORT, r.first() * 2L);
        }

        endParts(gl);
        gl.glBindBuffer(GL.GL_ARRAY_BUFFER, 0);
        gl.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, 0);
        if (timings != null) {
            gl.glFinish();
            timings.add(Stage.DRAW, System.nanoTime() - t0);
        }
    }

    /** Uploads the edge list the first time a wireframe frame is drawn; binds it. */
    private void bindLines(GL gl) {
        if (lineBuffer[0] == 0) {
            java.nio.ShortBuffer lines = drawList.lineIndices();
            lineCount = lines.remaining();
            gl.glGenBuffers(1, lineBuffer, 0);
            gl.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, lineBuffer[0]);
            gl.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, lineCount * 2L, lines, GL.GL_STATIC_DRAW);
        }
        gl.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, lineBuffer[0]);
    }

    public final void dispose(GL glBase) {
        G gl = narrow(glBase);
        gl.glDeleteBuffers(3, buffers, 0);
        if (lineBuffer[0] != 0) {
            gl.glDeleteBuffers(1, lineBuffer, 0);
            lineBuffer[0] = 0;
        }
        gl.glDeleteTextures(textures.length, textures, 0);
        disposePipeline(gl);
    }
}
