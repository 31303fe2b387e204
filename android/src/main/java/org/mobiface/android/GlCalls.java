package org.mobiface.android;

import java.nio.Buffer;

/**
 * The OpenGL ES calls that the 1.1 and 2.0 paths share, so that {@link FaceFrameRenderer} issues
 * one frame's buffers, clears, culling, textures and draw calls once for both: over a {@code GL11}
 * instance ({@link Es11FaceRenderer}) or over {@code GLES20}'s static methods ({@link
 * Es20FaceRenderer}). Names and arguments are GL's; offsets into bound buffers are ints, as
 * Android's bindings take them. Not thread-safe: the GL thread only.
 */
interface GlCalls {
    void glGenBuffers(int n, int[] ids, int offset);

    void glDeleteBuffers(int n, int[] ids, int offset);

    void glBindBuffer(int target, int id);

    void glBufferData(int target, int size, Buffer data, int usage);

    void glBufferSubData(int target, int offset, int size, Buffer data);

    void glGenTextures(int n, int[] ids, int offset);

    void glDeleteTextures(int n, int[] ids, int offset);

    void glBindTexture(int target, int id);

    void glPixelStorei(int pname, int value);

    void glTexParameteri(int target, int pname, int value);

    void glTexImage2D(
            int target,
            int level,
            int internalFormat,
            int width,
            int height,
            int border,
            int format,
            int type,
            Buffer pixels);

    void glViewport(int x, int y, int width, int height);

    void glClearColor(float r, float g, float b, float a);

    void glClear(int mask);

    void glEnable(int cap);

    void glDisable(int cap);

    void glDepthFunc(int func);

    void glFrontFace(int mode);

    void glCullFace(int mode);

    void glActiveTexture(int unit);

    void glDrawElements(int mode, int count, int type, int offset);

    int glGetError();
}
