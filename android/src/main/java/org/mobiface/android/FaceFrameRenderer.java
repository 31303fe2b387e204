package org.mobiface.android;

import java.nio.Buffer;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.Objects;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.TextureImage;
import org.mobiface.core.render.DrawList;
import org.mobiface.core.render.FaceCamera;
import org.mobiface.core.render.Framing;
import org.mobiface.core.render.LightRig;
import org.mobiface.core.render.TexturePixels;

/**
 * What the app's ES 1.1 and ES 2.0 renderers do the same way, in the order the desktop's JOGL
 * renderers do it (their {@code AbstractFaceRenderer}), so that a pose is drawn the same way on
 * both hosts: one dynamic VBO for the blended positions then normals, static VBOs for texture
 * coordinates and the core's {@link DrawList} indices, the textures the core's {@link
 * TexturePixels} prepares plus a white one, and per frame: blend, upload, clear, then the parts in
 * draw-list order with their culling, texture and material. The lights, camera and draw list are
 * the core's ({@link LightRig}, {@link FaceCamera} framing the face as the desktop's render and say
 * do by default, {@link DrawList}); a subclass supplies the vertex format, the pointers and the
 * shading.
 *
 * <p>Not thread-safe: GLSurfaceView's GL thread only. {@link #draw} allocates nothing.
 */
abstract class FaceFrameRenderer {
    final MorphMesh model;
    final DrawList drawList;
    final FaceCamera camera;

    /** Floats (or 16.16 ints) of the positions, and of the normals after them in the VBO. */
    final int vertexComponents;

    private final float[][] diffuse;
    private final float[][] specular;
    private final float[] shininess;
    final float[] projection = new float[16];
    final float[] view = new float[16];
    final float[] normalMatrix = new float[9];
    private final String initCheck;
    private final int[] buffers = new int[3]; // dynamic vertices, static texcoords, indices
    private int[] textures = new int[0];

    FaceFrameRenderer(String api, MorphMesh model) {
        this.initCheck = api + " renderer init";
        this.model = Objects.requireNonNull(model, "model");
        this.camera = FaceCamera.of(model, Framing.FACE, 0);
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
            shininess[i] = Math.max(0f, Math.min(128f, m.shininess()));
        }
    }

    /** A short name of the pipeline. */
    abstract String pipeline();

    /** The shared calls over the context of this frame. */
    abstract GlCalls calls();

    /** Builds the pipeline's own objects (a shader program); first in {@link #init}. */
    abstract void initPipeline();

    /** The texture coordinates in the pipeline's format, flipped for upload. */
    abstract Buffer texCoords(float[] uv, ByteBuffer room);

    /** Blends the pose into the vertex data, positions then normals, flipped for upload. */
    abstract Buffer blend(float[] weights);

    /** After the clear: transforms, lights, texture unit. */
    abstract void beginParts();

    /** With the dynamic VBO bound: positions at 0, normals at {@code normalsOffset} bytes. */
    abstract void pointVertices(int normalsOffset);

    /** With the texture-coordinate VBO bound. */
    abstract void pointTexCoords();

    /** The lighting of the next draw call: two-sided for open parts, and the material. */
    abstract void shade(boolean twoSided, float[] diffuse, float[] specular, float shininess);

    /** After the draw calls: undoes the pointers. */
    abstract void endParts();

    /** Room for the dynamic VBO's data: positions then normals, 4 bytes a component. */
    final ByteBuffer vertexBytes() {
        return nativeBytes(vertexComponents * 2 * 4);
    }

    static ByteBuffer nativeBytes(int count) {
        return ByteBuffer.allocateDirect(count).order(ByteOrder.nativeOrder());
    }

    /** Uploads the static data and builds GL objects; on a new surface (context) too. */
    final void init() {
        GlCalls gl = calls();
        initPipeline();
        gl.glGenBuffers(3, buffers, 0);
        gl.glBindBuffer(Gl.ARRAY_BUFFER, buffers[0]);
        gl.glBufferData(Gl.ARRAY_BUFFER, vertexComponents * 2 * 4, null, Gl.DYNAMIC_DRAW);
        float[] uv = model.base().texCoordsView();
        Buffer uvData = texCoords(uv, nativeBytes(Math.max(4, uv.length * 4)));
        gl.glBindBuffer(Gl.ARRAY_BUFFER, buffers[1]);
        gl.glBufferData(Gl.ARRAY_BUFFER, uv.length * 4, uvData, Gl.STATIC_DRAW);
        gl.glBindBuffer(Gl.ELEMENT_ARRAY_BUFFER, buffers[2]);
        gl.glBufferData(
                Gl.ELEMENT_ARRAY_BUFFER,
                drawList.indices().remaining() * 2,
                drawList.indices(),
                Gl.STATIC_DRAW);
        gl.glBindBuffer(Gl.ARRAY_BUFFER, 0);
        gl.glBindBuffer(Gl.ELEMENT_ARRAY_BUFFER, 0);
        textures = uploadTextures(gl, drawList.textureImages(model.base()));
        int e = gl.glGetError();
        if (e != 0) {
            throw new IllegalStateException(initCheck + ": GL error 0x" + Integer.toHexString(e));
        }
    }

    /** Blends the pose and draws it, clearing the viewport first. Allocates nothing. */
    final void draw(float[] weights, int width, int height) {
        GlCalls gl = calls();
        Buffer vertexData = blend(weights);
        gl.glBindBuffer(Gl.ARRAY_BUFFER, buffers[0]);
        gl.glBufferSubData(Gl.ARRAY_BUFFER, 0, vertexData.remaining() * 4, vertexData);
        camera.matrices(width, height, projection, view, normalMatrix);

        gl.glViewport(0, 0, width, height);
        float[] bg = LightRig.BACKGROUND;
        gl.glClearColor(bg[0], bg[1], bg[2], bg[3]);
        gl.glClear(Gl.COLOR_BUFFER_BIT | Gl.DEPTH_BUFFER_BIT);
        gl.glEnable(Gl.DEPTH_TEST);
        gl.glDepthFunc(Gl.LEQUAL);
        gl.glFrontFace(Gl.CCW);
        gl.glCullFace(Gl.BACK);
        beginParts();

        gl.glBindBuffer(Gl.ARRAY_BUFFER, buffers[0]);
        pointVertices(vertexComponents * 4);
        gl.glBindBuffer(Gl.ARRAY_BUFFER, buffers[1]);
        pointTexCoords();
        gl.glBindBuffer(Gl.ELEMENT_ARRAY_BUFFER, buffers[2]);

        DrawList.Range[] ranges = drawList.ranges();
        for (int i = 0; i < ranges.length; i++) {
            DrawList.Range r = ranges[i];
            if (r.cull()) {
                gl.glEnable(Gl.CULL_FACE);
            } else {
                gl.glDisable(Gl.CULL_FACE);
            }
            int slot = r.textureSlot() < 0 ? textures.length - 1 : r.textureSlot();
            gl.glBindTexture(Gl.TEXTURE_2D, textures[slot]);
            shade(!r.cull(), diffuse[i], specular[i], shininess[i]);
            gl.glDrawElements(Gl.TRIANGLES, r.count(), Gl.UNSIGNED_SHORT, r.first() * 2);
        }

        endParts();
        gl.glBindBuffer(Gl.ARRAY_BUFFER, 0);
        gl.glBindBuffer(Gl.ELEMENT_ARRAY_BUFFER, 0);
    }

    /** Each texture as {@link TexturePixels} prepares it, then a 1×1 white one last. */
    private static int[] uploadTextures(GlCalls gl, TextureImage[] images) {
        int[] ids = new int[images.length + 1];
        gl.glGenTextures(ids.length, ids, 0);
        gl.glPixelStorei(Gl.UNPACK_ALIGNMENT, 1);
        for (int i = 0; i < images.length; i++) {
            TextureImage img = images[i];
            int w = TexturePixels.powerOfTwoAtMost(img.width());
            int h = TexturePixels.powerOfTwoAtMost(img.height());
            loadTexture(gl, ids[i], w, h, TexturePixels.rgbaBottomUp(img, w, h));
        }
        ByteBuffer white = ByteBuffer.allocateDirect(4);
        white.put((byte) -1).put((byte) -1).put((byte) -1).put((byte) -1);
        ((Buffer) white).flip();
        loadTexture(gl, ids[images.length], 1, 1, white);
        return ids;
    }

    private static void loadTexture(GlCalls gl, int id, int w, int h, ByteBuffer rgba) {
        gl.glBindTexture(Gl.TEXTURE_2D, id);
        gl.glTexParameteri(Gl.TEXTURE_2D, Gl.TEXTURE_MIN_FILTER, Gl.LINEAR);
        gl.glTexParameteri(Gl.TEXTURE_2D, Gl.TEXTURE_MAG_FILTER, Gl.LINEAR);
        gl.glTexParameteri(Gl.TEXTURE_2D, Gl.TEXTURE_WRAP_S, Gl.CLAMP_TO_EDGE);
        gl.glTexParameteri(Gl.TEXTURE_2D, Gl.TEXTURE_WRAP_T, Gl.CLAMP_TO_EDGE);
        gl.glTexImage2D(Gl.TEXTURE_2D, 0, Gl.RGBA, w, h, 0, Gl.RGBA, Gl.UNSIGNED_BYTE, rgba);
    }

    /** Deletes what {@link #init} made (while the context lives). */
    void dispose() {
        GlCalls gl = calls();
        gl.glDeleteBuffers(3, buffers, 0);
        gl.glDeleteTextures(textures.length, textures, 0);
    }
}
