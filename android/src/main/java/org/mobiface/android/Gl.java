package org.mobiface.android;

import javax.microedition.khronos.opengles.GL10;
import javax.microedition.khronos.opengles.GL11;

/** The GL constants {@link FaceFrameRenderer} uses, by the names ES 1.1 and 2.0 share. */
final class Gl {
    private Gl() {}

    static final int ARRAY_BUFFER = GL11.GL_ARRAY_BUFFER;
    static final int ELEMENT_ARRAY_BUFFER = GL11.GL_ELEMENT_ARRAY_BUFFER;
    static final int DYNAMIC_DRAW = GL11.GL_DYNAMIC_DRAW;
    static final int STATIC_DRAW = GL11.GL_STATIC_DRAW;
    static final int COLOR_BUFFER_BIT = GL10.GL_COLOR_BUFFER_BIT;
    static final int DEPTH_BUFFER_BIT = GL10.GL_DEPTH_BUFFER_BIT;
    static final int DEPTH_TEST = GL10.GL_DEPTH_TEST;
    static final int LEQUAL = GL10.GL_LEQUAL;
    static final int CCW = GL10.GL_CCW;
    static final int BACK = GL10.GL_BACK;
    static final int CULL_FACE = GL10.GL_CULL_FACE;
    static final int TEXTURE_2D = GL10.GL_TEXTURE_2D;
    static final int TEXTURE0 = GL10.GL_TEXTURE0;
    static final int TRIANGLES = GL10.GL_TRIANGLES;
    static final int UNSIGNED_SHORT = GL10.GL_UNSIGNED_SHORT;
    static final int UNSIGNED_BYTE = GL10.GL_UNSIGNED_BYTE;
    static final int FLOAT = GL10.GL_FLOAT;
    static final int FIXED = GL10.GL_FIXED;
    static final int UNPACK_ALIGNMENT = GL10.GL_UNPACK_ALIGNMENT;
    static final int TEXTURE_MIN_FILTER = GL10.GL_TEXTURE_MIN_FILTER;
    static final int TEXTURE_MAG_FILTER = GL10.GL_TEXTURE_MAG_FILTER;
    static final int TEXTURE_WRAP_S = GL10.GL_TEXTURE_WRAP_S;
    static final int TEXTURE_WRAP_T = GL10.GL_TEXTURE_WRAP_T;
    static final int LINEAR = GL10.GL_LINEAR;
    static final int CLAMP_TO_EDGE = GL10.GL_CLAMP_TO_EDGE;
    static final int RGBA = GL10.GL_RGBA;
}
