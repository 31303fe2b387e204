package org.mobiface.emulator.gl;

import com.jogamp.opengl.GL;
import org.mobiface.core.app.FrameTimings;
import org.mobiface.core.render.FaceCamera;

/**
 * Draws one frame of a face model for given morph weights into whatever framebuffer is bound, in
 * the host's context: the host (an offscreen drawable, a window's render loop) owns the context,
 * the loop and the clock, and calls {@link #init} once, {@link #draw} per frame and {@link
 * #dispose} at the end, all with the context current. The two implementations are siblings over the
 * OpenGL ES intersections: {@link Es1Renderer} (GL2ES1, fixed function, 16.16 fixed-point arrays)
 * and {@link Es2Renderer} (GL2ES2, shaders, float arrays). They share camera, lights, textures and
 * draw list, so the same pose looks the same through both.
 *
 * <p>Not thread-safe: use from the thread that holds the context.
 */
public sealed interface FaceRenderer permits Es1Renderer, Es2Renderer {
    /** Uploads the static data (indices, texture coordinates, textures) and builds GL objects. */
    void init(GL gl);

    /**
     * Blends the pose and draws it, clearing the viewport first. Allocates nothing.
     *
     * @param weights one per target of the model, in target order; missing ones count as 0
     */
    default void draw(GL gl, float[] weights, int width, int height) {
        draw(gl, weights, width, height, null);
    }

    /**
     * As {@link #draw(GL, float[], int, int)}; with {@code timings} (measuring mode) it adds the
     * time of the blend, the upload and the draw calls to their stages, calling {@code glFinish()}
     * after the upload and after the draw calls so that GL's queued work is counted where it was
     * issued. That synchronisation costs a little and breaks the CPU/GPU overlap, so the normal
     * path passes null and never waits.
     */
    void draw(GL gl, float[] weights, int width, int height, FrameTimings timings);

    /** Deletes the GL objects {@link #init} made. */
    void dispose(GL gl);

    /**
     * Draws the triangle edges as lines ({@code GL_LINES} over an edge index list built once, on
     * the first wireframe frame) instead of filled triangles; from the next {@link #draw}.
     */
    void setWireframe(boolean on);

    /** Which camera frames the model; takes effect from the next {@link #draw}. */
    void setCamera(FaceCamera camera);

    /** A short name of the pipeline, e.g. {@code "GLES2 shaders, per-pixel lighting"}. */
    String pipeline();
}
