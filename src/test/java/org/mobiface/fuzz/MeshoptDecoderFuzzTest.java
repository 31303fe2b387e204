package org.mobiface.fuzz;

import java.util.Arrays;
import org.mobiface.core.meshopt.MeshoptDecoder;
import org.mobiface.core.meshopt.MeshoptStream;

/**
 * The EXT_meshopt_compression decoder on any bytes. The first five bytes choose what a glTF
 * bufferView would say (mode, filter, count, byteStride); the rest is the compressed stream.
 */
class MeshoptDecoderFuzzTest {
    private static final String[] MODES = {"ATTRIBUTES", "TRIANGLES", "INDICES"};
    private static final String[] FILTERS = {null, "OCTAHEDRAL", "QUATERNION", "EXPONENTIAL"};

    @ReaderFuzzTest
    void stream(byte[] input) throws Exception {
        if (input.length < 5) {
            return;
        }
        String mode = MODES[(input[0] & 0xFF) % MODES.length];
        String filter = FILTERS[(input[1] & 0xFF) % FILTERS.length];
        int count = 1 + ((input[2] & 0xFF) | (input[3] & 0xFF) << 8); // up to 65,536 elements
        int stride =
                mode.equals("ATTRIBUTES")
                        ? 4 * (1 + (input[4] & 0xFF) % 64)
                        : ((input[4] & 1) == 0 ? 2 : 4);
        byte[] stream = Arrays.copyOfRange(input, 5, input.length);
        ReaderContract.holds(
                () ->
                        MeshoptDecoder.decode(
                                mode,
                                filter,
                                count,
                                stride,
                                new MeshoptStream(
                                        stream,
                                        0,
                                        stream.length,
                                        "fuzz.glb",
                                        "/bufferViews/0/extensions/EXT_meshopt_compression")));
    }
}
