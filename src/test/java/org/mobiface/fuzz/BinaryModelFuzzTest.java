package org.mobiface.fuzz;

import java.io.ByteArrayInputStream;
import org.mobiface.core.format.BinaryModelFormat;

/** The compact binary model format ({@code .mfm}, docs/binary-format.md) on any bytes. */
class BinaryModelFuzzTest {
    @ReaderFuzzTest
    void mfm(byte[] input) throws Exception {
        ReaderContract.holds(
                () -> BinaryModelFormat.read("fuzz.mfm", new ByteArrayInputStream(input)));
    }
}
