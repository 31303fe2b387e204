package org.mobiface.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mobiface.core.format.BinaryModelFormat;
import org.mobiface.core.mesh.MorphMesh;

class BenchModelsTest {
    @Test
    void builtInModelsAreTheDefaultHeadAndItsLevelNear1000Triangles() throws IOException {
        MorphMesh big = BenchModels.load("default-head");
        MorphMesh small = BenchModels.load("default-head-922");
        assertTrue(big.base().triangleCount() > 5000, "master");
        assertEquals(922, small.base().triangleCount(), 922 * 0.01);
        assertEquals(big.targets().size(), small.targets().size());
    }

    @Test
    void aPathLoadsABinaryModel(@TempDir Path dir) throws IOException {
        MorphMesh m = BenchModels.load("default-head-922");
        Path file = dir.resolve("head.mfm");
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        BinaryModelFormat.write(m, out);
        Files.write(file, out.toByteArray());
        MorphMesh back = BenchModels.load(file.toString());
        assertEquals(m.base().triangleCount(), back.base().triangleCount());
        assertEquals(m.targets().size(), back.targets().size());
    }

    @Test
    void theAnnotationProcessorGeneratedTheBenchmarkList() throws IOException {
        // The main classes' list (the bench command's jar) and, on the test class path, the test
        // benchmarks' own list (MeshoptBenchmark, ImportBenchmark) both exist: read every one.
        java.util.List<java.net.URL> lists =
                java.util.Collections.list(
                        BenchModelsTest.class
                                .getClassLoader()
                                .getResources("META-INF/BenchmarkList"));
        assertTrue(
                !lists.isEmpty(),
                "META-INF/BenchmarkList missing: JMH's annotation processor did not run");
        long blends = 0;
        for (java.net.URL url : lists) {
            try (InputStream in = url.openStream()) {
                BufferedReader r =
                        new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8));
                blends +=
                        r.lines()
                                .filter(l -> l.contains("org.mobiface.bench.BlendBenchmark"))
                                .count();
            }
        }
        assertEquals(4, blends);
    }

    private static void assertBetween(double lo, double hi, double v) {
        assertTrue(v >= lo && v <= hi, v + " outside " + lo + ".." + hi);
    }
}
