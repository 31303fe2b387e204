package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;
import org.mobiface.emulator.DeviceProfile;

/** Which level of the default head a device renders, and --lod. */
class FaceModelsTest {
    @Test
    void theN95PicksALowLevelAndTheEs2PhoneTheMaster() throws Exception {
        List<String> warnings = new ArrayList<>();
        FaceModels.Levels n95 =
                FaceModels.levels(null, DeviceProfile.find("nokia-n95"), null, warnings);
        assertEquals(List.of(18612, 922, 552, 304, 193, 137), n95.names());
        assertEquals(922, n95.names().get(n95.chosen()));
        assertTrue(n95.chosenMesh().base().triangleCount() <= 1000);
        FaceModels.Levels es2 =
                FaceModels.levels(null, DeviceProfile.find("generic-es2"), null, warnings);
        assertEquals(0, es2.chosen());
        assertEquals(List.of(), warnings);
    }

    @Test
    void lodPicksALevelByItsTriangleCount() throws Exception {
        List<String> warnings = new ArrayList<>();
        FaceModels.Levels l =
                FaceModels.levels(null, DeviceProfile.find("nokia-n95"), 922, warnings);
        assertEquals(1, l.chosen());
        assertEquals(6, l.meshes().size());
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () ->
                                FaceModels.levels(
                                        null, DeviceProfile.find("desktop"), 500, warnings));
        assertTrue(e.getMessage().contains("922, 552, 304, 193, 137"), e.getMessage());
        assertTrue(e.getMessage().contains("--lod"), e.getMessage());
    }

    /** The committed assets are current: a fresh level hashes as MANIFEST.sha256 says. */
    @Test
    void aFreshLevelMatchesTheManifest() throws Exception {
        java.nio.file.Path manifest = Main.home().resolve("assets/MANIFEST.sha256");
        String name = FaceModels.levelFile(193);
        String line =
                java.nio.file.Files.readAllLines(manifest).stream()
                        .filter(l -> l.endsWith("  " + name))
                        .findFirst()
                        .orElseThrow();
        java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream();
        org.mobiface.core.format.BinaryModelFormat.write(FaceModels.simplifiedLevel(193), out);
        assertEquals(line.substring(0, 64), AssetsCommand.sha256(out.toByteArray()));
    }

    @Test
    void theShippedLevelsAreTheSimplifiersOutput() throws Exception {
        List<String> warnings = new ArrayList<>();
        for (int n : new int[] {304, 137}) {
            assertEquals(
                    FaceModels.simplifiedLevel(n).base().triangleCount(),
                    FaceModels.level(n, warnings).base().triangleCount());
        }
    }
}
