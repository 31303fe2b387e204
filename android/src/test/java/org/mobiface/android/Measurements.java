package org.mobiface.android;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.nio.file.StandardCopyOption;

/**
 * Figures the tests measure on the way (never assert), for BENCHMARKS.md: one properties-style file
 * per measurement under the build's {@code android/measurements/}, written atomically.
 */
final class Measurements {
    private Measurements() {}

    static void write(String name, String text) throws IOException {
        Path dir = Paths.get(System.getProperty("mobiface.measurements", "target/measurements"));
        Files.createDirectories(dir);
        Path tmp = dir.resolve(name + ".tmp");
        Files.write(tmp, text.getBytes(StandardCharsets.UTF_8));
        Files.move(tmp, dir.resolve(name), StandardCopyOption.REPLACE_EXISTING);
        System.out.print(text);
    }
}
