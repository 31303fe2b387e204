package org.mobiface.core.format;

import org.mobiface.core.mesh.TextureImage;

/**
 * Turns image file bytes (PNG, JPEG) into a {@link TextureImage} and back. The core's model readers
 * need textures but must not depend on a desktop imaging API, so the platform supplies this: {@code
 * org.mobiface.export.ImageTextures} (javax.imageio) on the desktop, {@code BitmapFactory} on
 * Android. Implementations must be thread-safe.
 */
public interface TextureCodec {
    /**
     * Decodes an image file.
     *
     * @param name the texture's name, also used in error messages
     * @throws org.mobiface.core.InvalidInputException if the bytes are not a readable image or its
     *     size exceeds {@link ModelLimits#MAX_TEXTURE_PIXELS} (checked before decoding the pixels)
     */
    TextureImage decode(String name, byte[] data);

    /** Encodes an image as PNG (lossless, so a written model reads back unchanged). */
    byte[] encode(TextureImage image);
}
