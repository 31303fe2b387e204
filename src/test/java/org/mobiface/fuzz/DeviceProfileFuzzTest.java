package org.mobiface.fuzz;

import java.io.ByteArrayInputStream;
import org.mobiface.emulator.DeviceProfile;

/** Device profiles ({@code emulator/*.properties}) on any bytes. */
class DeviceProfileFuzzTest {
    @ReaderFuzzTest
    void profile(byte[] input) throws Exception {
        ReaderContract.holds(
                () ->
                        DeviceProfile.parse(
                                "fuzz.properties", "fuzz", new ByteArrayInputStream(input)));
    }
}
