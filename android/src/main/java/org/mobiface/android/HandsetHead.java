package org.mobiface.android;

import java.io.IOException;
import java.io.InputStream;
import org.mobiface.core.app.LevelChoice;
import org.mobiface.core.format.BinaryModelFormat;
import org.mobiface.core.head.HeadLevels;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.emulator.DeviceProfile;

/**
 * The default head at the level a device's budgets pick, read from the APK's assets ({@code
 * lod/default-head-N.mfm}): the largest of the paper's levels whose triangles and model memory (the
 * compact binary format's bytes) are both within the profile's budgets, as the desktop picks it;
 * the smallest when none fits. For the handset profile that is the 922-triangle level. Stateless.
 */
final class HandsetHead {
    private HandsetHead() {}

    /** Where the levels live among the assets. */
    static String asset(int triangles) {
        return "lod/default-head-" + triangles + ".mfm";
    }

    /** Opens an asset by name (the AssetManager on a phone, files in tests). */
    interface Assets {
        InputStream open(String name) throws IOException;
    }

    /** A level and what it was chosen from. */
    static final class Choice {
        final MorphMesh model;
        final int level;
        final long memoryBytes;

        Choice(MorphMesh model, int level, long memoryBytes) {
            this.model = model;
            this.level = level;
            this.memoryBytes = memoryBytes;
        }
    }

    /** Loads levels largest first until one fits; reads no more than it must. */
    static Choice choose(Assets assets, DeviceProfile device) throws IOException {
        int[] levels = HeadLevels.PAPER_LEVELS; // largest first
        Choice last = null;
        for (int n : levels) {
            MorphMesh m = read(assets, asset(n));
            last = new Choice(m, n, BinaryModelFormat.memoryBytes(m));
            if (LevelChoice.fits(m, device.triangleBudget(), device.memoryBudget())) {
                return last;
            }
        }
        return last;
    }

    private static MorphMesh read(Assets assets, String name) throws IOException {
        try (InputStream in = assets.open(name)) {
            return BinaryModelFormat.read(name, in);
        }
    }
}
