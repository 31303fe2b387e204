package org.mobiface.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.FutureTask;
import java.util.function.Supplier;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.app.LevelChoice;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.head.HeadLevels;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.emulator.DeviceProfile;
import org.mobiface.export.AtomicFiles;
import org.mobiface.export.ModelFiles;
import org.mobiface.export.MouthPoints;

/**
 * Which face model a command uses: a file the user names, or the default head. The default head is
 * generated in code (deterministic, well under a second) and cached for the process.
 */
final class FaceModels {
    private static MorphMesh defaultHead;
    private static MorphMesh untexturedHead;

    private FaceModels() {}

    /** True for "no model given" or the word {@code default}. */
    static boolean isDefault(String model) {
        return model == null || model.equals("default");
    }

    /** The default head's full-resolution master. */
    static synchronized MorphMesh defaultHead() {
        if (defaultHead == null) {
            defaultHead = DefaultHead.generate();
        }
        return defaultHead;
    }

    /**
     * The default head for measuring, never drawing (the timeline's mouth metrics): the cached head
     * when a command already made it, else {@link DefaultHead#generateUntextured()} (the same
     * arrays without the textures, half the work), made once.
     */
    static MorphMesh defaultHeadGeometry() {
        synchronized (FaceModels.class) {
            if (defaultHead != null) {
                return defaultHead;
            }
            if (untexturedHead == null) {
                untexturedHead = DefaultHead.generateUntextured();
            }
            return untexturedHead;
        }
    }

    /**
     * The default head's mouth points ({@link MouthPoints}): what the timeline measures the mouth
     * on. Made from the head once per build and kept beside the jar ({@code
     * target/mouth-points.bin} for the launcher, like its class-data archive), keyed by the jar's
     * size and time, so later processes read a few hundred bytes instead of generating the head.
     * Run from classes (the tests), or where the jar's folder is not writable, the points are made
     * in the process each time; a cache that cannot be read or written is never an error.
     */
    static MorphMesh defaultMouthPoints() {
        Path jar = runningJar();
        Path cache = jar == null ? null : jar.resolveSibling("mouth-points.bin");
        String key = null;
        if (cache != null) {
            try {
                key =
                        jar.getFileName()
                                + " "
                                + Files.size(jar)
                                + " "
                                + Files.getLastModifiedTime(jar).toMillis();
                if (Files.isRegularFile(cache)) {
                    try (java.io.InputStream in = Files.newInputStream(cache)) {
                        MorphMesh m = MouthPoints.read(in, key);
                        if (m != null) {
                            return m;
                        }
                    }
                }
            } catch (IOException e) {
                key = null; // no cache this time
            }
        }
        MorphMesh points = MouthPoints.of(defaultHeadGeometry());
        if (key != null && Files.isWritable(cache.getParent())) {
            String k = key;
            try {
                AtomicFiles.write(cache, o -> MouthPoints.write(points, k, o));
            } catch (IOException e) {
                // A cache that cannot be written is no cache: the next process makes them again.
            }
        }
        return points;
    }

    /** The jar these classes run from, or null (classes on the class path). */
    private static Path runningJar() {
        try {
            java.security.CodeSource src = FaceModels.class.getProtectionDomain().getCodeSource();
            if (src == null) {
                return null;
            }
            Path p = Paths.get(src.getLocation().toURI());
            return Files.isRegularFile(p) && p.toString().endsWith(".jar") ? p : null;
        } catch (java.net.URISyntaxException | RuntimeException e) {
            return null;
        }
    }

    /**
     * Starts {@link #defaultMouthPoints()} on a daemon thread, so a command reads or makes them
     * while its main thread speaks (FreeTTS's allocation and synthesis take about as long); {@code
     * get()} waits for it and rethrows what it threw.
     */
    static Supplier<MorphMesh> defaultMouthPointsInBackground() {
        FutureTask<MorphMesh> task = new FutureTask<>(FaceModels::defaultMouthPoints);
        Thread t = new Thread(task, "mobiface-mouth-points");
        t.setDaemon(true);
        t.start();
        return () -> {
            try {
                return task.get();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("interrupted while making the mouth points", e);
            } catch (ExecutionException e) {
                Throwable c = e.getCause();
                if (c instanceof RuntimeException r) {
                    throw r;
                }
                if (c instanceof Error err) {
                    throw err;
                }
                throw new IllegalStateException(c);
            }
        };
    }

    /** A model from a path, or the default head for null/"default". */
    static MorphMesh read(String model, List<String> warnings) throws IOException {
        if (isDefault(model)) {
            return defaultHead();
        }
        return ModelFiles.read(Paths.get(model), warnings);
    }

    /**
     * The model a device renders: the user's file as it is, or the default head at the level of
     * detail that fits the device's budgets ({@code lod} picks a level by triangle count).
     */
    static MorphMesh load(String model, DeviceProfile device, Integer lod, List<String> warnings)
            throws IOException {
        return levels(model, device, lod, warnings).chosenMesh();
    }

    /**
     * The levels a device can cycle through (finest first) and the one it starts at. For the
     * default head: the master and the shipped levels (assets/lod/, else simplified in memory); the
     * start is {@code lod} (a level's nominal triangle count, e.g. 922, or the master's count),
     * else the largest level whose triangles and memory bytes both fit the device's budgets, else
     * the smallest level with a warning. A user's file is one level.
     */
    static Levels levels(String model, DeviceProfile device, Integer lod, List<String> warnings)
            throws IOException {
        if (!isDefault(model)) {
            if (lod != null) {
                warnings.add(
                        "--lod applies to the default head only; using " + model + " as it is");
            }
            return Levels.of(ModelFiles.read(Paths.get(model), warnings));
        }
        MorphMesh master = defaultHead();
        List<MorphMesh> meshes = new ArrayList<>();
        List<Integer> names = new ArrayList<>();
        meshes.add(master);
        names.add(master.base().triangleCount());
        for (int n : HeadLevels.PAPER_LEVELS) {
            meshes.add(level(n, warnings));
            names.add(n);
        }
        if (lod != null) {
            int k = names.indexOf(lod);
            if (k < 0) {
                StringBuilder list = new StringBuilder();
                for (int i = 0; i < names.size(); i++) {
                    list.append(i == 0 ? "" : ", ").append(names.get(i));
                    if (i == 0) {
                        list.append(" (the master)");
                    }
                }
                throw InvalidInputException.inField(
                        "command line",
                        "--lod",
                        "the default head's levels are " + list + "; got " + lod);
            }
            return new Levels(meshes, names, k);
        }
        int k = LevelChoice.largestWithin(meshes, device.triangleBudget(), device.memoryBudget());
        if (k >= 0) {
            return new Levels(meshes, names, k);
        }
        int last = meshes.size() - 1;
        warnings.add(
                "no level of the default head fits the "
                        + device.id()
                        + " budgets ("
                        + device.triangleBudget()
                        + " triangles, "
                        + device.memoryBudget()
                        + " bytes); using the smallest, "
                        + names.get(last)
                        + " triangles");
        return new Levels(meshes, names, last);
    }

    /** The path of a shipped level inside assets/. */
    static String levelFile(int triangles) {
        return "lod/" + AssetsCommand.MASTER + "-" + triangles + ModelFiles.BINARY_EXTENSION;
    }

    private static final Map<Integer, MorphMesh> LEVELS = new TreeMap<>();

    /** A shipped level read from assets/, or the same level simplified here when it is missing. */
    static synchronized MorphMesh level(int triangles, List<String> warnings) throws IOException {
        MorphMesh m = LEVELS.get(triangles);
        if (m != null) {
            return m;
        }
        Path file = Main.home().resolve("assets").resolve(levelFile(triangles));
        if (Files.isRegularFile(file)) {
            m = ModelFiles.read(file, warnings);
        } else {
            m = simplifiedLevel(triangles);
        }
        LEVELS.put(triangles, m);
        return m;
    }

    /** A level of the default head simplified in memory (what assets/lod/ ships). */
    static MorphMesh simplifiedLevel(int triangles) {
        return HeadLevels.level(defaultHead(), triangles);
    }

    /** Levels finest first, their nominal triangle counts, and the one to start at. */
    record Levels(List<MorphMesh> meshes, List<Integer> names, int chosen) {
        static Levels of(MorphMesh one) {
            return new Levels(List.of(one), List.of(one.base().triangleCount()), 0);
        }

        MorphMesh chosenMesh() {
            return meshes.get(chosen);
        }
    }
}
