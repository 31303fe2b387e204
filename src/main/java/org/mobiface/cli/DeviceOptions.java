package org.mobiface.cli;

import org.mobiface.core.InvalidInputException;
import org.mobiface.core.render.Framing;
import org.mobiface.emulator.DeviceProfile;
import org.mobiface.emulator.gl.GlApi;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * The options of commands that render: device profile, GL path, screen size, model and roles
 * ({@link ModelOptions}), LOD.
 */
final class DeviceOptions {
    @Option(
            names = "--device",
            paramLabel = "NAME|FILE",
            defaultValue = "nokia-n95",
            description =
                    "Device profile: nokia-n95 (default, the paper's handset), generic-es2,"
                            + " desktop, or a .properties file (emulator/).")
    String device;

    @Option(
            names = "--gl",
            paramLabel = "PATH",
            description = "es1, es2 or es1-emulated; overrides the profile's GL path.")
    String gl;

    @Option(
            names = "--size",
            paramLabel = "WxH",
            description = "Screen size in pixels; overrides the profile's.")
    String size;

    @Mixin ModelOptions models;

    @Option(
            names = "--lod",
            paramLabel = "N",
            description =
                    "Level of detail of the default head by triangle count: 922, 552, 304, 193, 137"
                            + " or the master's (default: the largest that fits the device's budgets).")
    Integer lod;

    @Option(
            names = "--framing",
            paramLabel = "WHAT",
            defaultValue = "face",
            description =
                    "What the camera fits on screen: face (default: brows to chin at least half the"
                            + " height, the whole head in view), head (the model's box, the"
                            + " framing before 'face') or full (the box of every target too).")
    String framing;

    /** The --framing choice. */
    Framing framing() {
        return Framing.fromName(framing);
    }

    /** The profile with the --gl and --size overrides applied. */
    DeviceProfile profile() {
        DeviceProfile p = DeviceProfile.find(device);
        if (size != null) {
            String[] wh = size.split("x");
            try {
                if (wh.length != 2) {
                    throw new NumberFormatException();
                }
                int w = Integer.parseInt(wh[0]);
                int h = Integer.parseInt(wh[1]);
                if (w < 16 || h < 16 || w > 4096 || h > 4096 || w % 2 != 0 || h % 2 != 0) {
                    throw InvalidInputException.inField(
                            "command line",
                            "--size",
                            "expected even sizes from 16 to 4096, got " + size);
                }
                p = p.withScreen(w, h);
            } catch (NumberFormatException e) {
                throw InvalidInputException.inField(
                        "command line", "--size", "expected WxH such as 480x800, got " + size);
            }
        }
        return p;
    }

    /** The GL path: --gl, else the profile's. */
    GlApi glApi(DeviceProfile p) {
        if (gl != null) {
            return GlApi.parse(gl);
        }
        return p.gl() == DeviceProfile.GlPath.ES1 ? GlApi.ES1 : GlApi.ES2;
    }
}
