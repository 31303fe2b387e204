package org.mobiface.export;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.util.zip.CRC32;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.mesh.TextureImage;

class ImageTexturesTest {
    @Test
    void pngRoundTripIsLossless() {
        int[] px = {0xFF112233, 0x80FFFFFF, 0x00000000, 0xFFABCDEF, 0xFF000000, 0x7F102030};
        TextureImage t = new TextureImage("t", 3, 2, px);
        TextureImage back = ImageTextures.INSTANCE.decode("t", ImageTextures.INSTANCE.encode(t));
        assertArrayEquals(px, back.pixels());
    }

    @Test
    void garbageIsInvalidInput() {
        assertThrows(
                InvalidInputException.class,
                () -> ImageTextures.INSTANCE.decode("x.png", new byte[] {1, 2, 3}));
        byte[] png = ImageTextures.INSTANCE.encode(new TextureImage("t", 4, 4, new int[16]));
        byte[] cut = java.util.Arrays.copyOf(png, png.length / 2);
        assertThrows(
                InvalidInputException.class, () -> ImageTextures.INSTANCE.decode("cut.png", cut));
    }

    @Test
    void hugeDimensionsAreRefusedBeforeDecoding() throws Exception {
        // A valid PNG header claiming 60000 x 60000 pixels with no image data.
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        DataOutputStream d = new DataOutputStream(out);
        d.write(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
        byte[] ihdr = new byte[17];
        java.nio.ByteBuffer.wrap(ihdr)
                .put("IHDR".getBytes())
                .putInt(60000)
                .putInt(60000)
                .put((byte) 8)
                .put((byte) 6);
        d.writeInt(13);
        d.write(ihdr);
        CRC32 crc = new CRC32();
        crc.update(ihdr);
        d.writeInt((int) crc.getValue());
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () -> ImageTextures.INSTANCE.decode("big.png", out.toByteArray()));
        assertTrue(e.getMessage().contains("exceeds the limit"), e.getMessage());
    }

    private static byte[] riff(int declaredRiff, String chunk, int declaredChunk, int payload) {
        java.nio.ByteBuffer b =
                java.nio.ByteBuffer.allocate(20 + payload).order(java.nio.ByteOrder.LITTLE_ENDIAN);
        b.put("RIFF".getBytes(java.nio.charset.StandardCharsets.ISO_8859_1)).putInt(declaredRiff);
        b.put("WEBP".getBytes(java.nio.charset.StandardCharsets.ISO_8859_1));
        b.put(chunk.getBytes(java.nio.charset.StandardCharsets.ISO_8859_1)).putInt(declaredChunk);
        return b.array();
    }

    @Test
    void aWebpWhoseRiffHeaderPromisesMoreThanTheFileHoldsIsTruncated() {
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () -> ImageTextures.INSTANCE.decode("t.webp", riff(500, "VP8 ", 4, 4)));
        assertTrue(e.getMessage().contains("truncated WebP"), e.getMessage());
        assertTrue(e.getMessage().contains("508 bytes, the file has 24"), e.getMessage());
    }

    @Test
    void aWebpChunkLargerThanItsFileIsRefusedBeforeTheReaderAllocatesIt() {
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () ->
                                ImageTextures.INSTANCE.decode(
                                        "t.webp", riff(16, "VP8 ", 0x78f998f6, 4)));
        assertTrue(
                e.getMessage().contains("chunk 'VP8 ' at byte 12 declares 2029623542 bytes"),
                e.getMessage());
    }

    /**
     * Bytes past the RIFF size are not part of the file: the reader must not decode a chunk there
     * (found by a one-hour fuzzing run: a 12-byte RIFF, then a lossy VP8 chunk of 12288x5122 pixels
     * that was never counted as lossy, ran a 256 MB heap out).
     */
    @Test
    void aChunkPastTheRiffSizeIsNotDecoded() {
        byte[] file = riff(4, "VP8 ", 4, 4);
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () -> ImageTextures.INSTANCE.decode("t.webp", file));
        assertTrue(
                e.getMessage()
                        .contains(
                                "no image chunk (VP8, VP8L or VP8X) within the 12 bytes its RIFF"
                                        + " header declares"),
                e.getMessage());
        // A well-formed container followed by bytes it does not declare: only its own are read.
        ImageTextures.WebpContainer c =
                ImageTextures.checkWebpContainer("t.webp", riff(16, "VP8 ", 4, 8));
        assertEquals(24, c.length());
        assertTrue(c.lossy());
        assertEquals(28, riff(16, "VP8 ", 4, 8).length);
    }
}
