package org.mobiface.emulator.gl;

import com.jogamp.opengl.GL;
import java.nio.ByteBuffer;
import org.mobiface.core.mesh.TextureImage;
import org.mobiface.core.render.TexturePixels;

/**
 * Texture upload shared by both renderers, through the {@link GL} calls ES 1.1 and 2.0 have in
 * common, of the pixels {@link TexturePixels} prepares (power-of-two sides, bottom row first,
 * RGBA). Filtering is {@code GL_LINEAR} without mipmaps in both paths, so their frames match; a
 * face seen at handset sizes rarely minifies its texture far.
 *
 * <p>Stateless; call with a current context.
 */
final class TextureUpload {
    private TextureUpload() {}

    /** Uploads each texture, then a 1×1 white one last for parts without a texture. */
    static int[] upload(GL gl, TextureImage[] images) {
        int[] ids = new int[images.length + 1];
        gl.glGenTextures(ids.length, ids, 0);
        gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1);
        for (int i = 0; i < images.length; i++) {
            TextureImage img = images[i];
            int w = TexturePixels.powerOfTwoAtMost(img.width());
            int h = TexturePixels.powerOfTwoAtMost(img.height());
            load(gl, ids[i], w, h, TexturePixels.rgbaBottomUp(img, w, h));
        }
        ByteBuffer white = ByteBuffer.allocateDirect(4);
        white.put((byte) -1).put((byte) -1).put((byte) -1).put((byte) -1).flip();
        load(gl, ids[images.length], 1, 1, white);
        return ids;
    }

    private static void load(GL gl, int id, int w, int h, ByteBuffer rgba) {
        gl.glBindTexture(GL.GL_TEXTURE_2D, id);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE);
        gl.glTexImage2D(
                GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, w, h, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, rgba);
    }
}
