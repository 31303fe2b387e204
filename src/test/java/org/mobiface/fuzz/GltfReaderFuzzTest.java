package org.mobiface.fuzz;

import java.util.ArrayList;
import org.mobiface.export.ImageTextures;
import org.mobiface.export.gltf.GltfReader;

/**
 * The glTF reader on any bytes, as JSON ({@code .gltf} with embedded buffers and images) and as GLB
 * (the two targets differ in their seeds; the reader tells the two apart by the GLB magic). Images
 * go through the real PNG decoder.
 */
class GltfReaderFuzzTest {
    @ReaderFuzzTest
    void json(byte[] input) throws Exception {
        read(input, "fuzz.gltf");
    }

    @ReaderFuzzTest
    void glb(byte[] input) throws Exception {
        read(input, "fuzz.glb");
    }

    private static void read(byte[] input, String name) throws Exception {
        ReaderContract.holds(
                () ->
                        GltfReader.read(
                                input, name, null, ImageTextures.INSTANCE, new ArrayList<>()));
    }
}
