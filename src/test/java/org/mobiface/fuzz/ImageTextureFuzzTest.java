package org.mobiface.fuzz;

import org.mobiface.export.ImageTextures;

/**
 * A model's texture image on any bytes: the decoder the glTF and OBJ readers use for PNG, JPEG and
 * WebP (TwelveMonkeys' pure-Java WebP reader, for EXT_texture_webp), seeded with each.
 */
class ImageTextureFuzzTest {
    @ReaderFuzzTest
    void image(byte[] input) throws Exception {
        ReaderContract.holds(() -> ImageTextures.INSTANCE.decode("fuzz-texture", input));
    }
}
