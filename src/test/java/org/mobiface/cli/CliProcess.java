package org.mobiface.cli;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;

/**
 * Runs {@code mobiface} as a user does: a fresh JVM on the test classpath, real exit code, real
 * stdout and stderr, in a working folder, with a time limit so that a hang fails the test.
 */
final class CliProcess {
    final int exitCode;
    final byte[] stdout;
    final String stderr;

    private CliProcess(int exitCode, byte[] stdout, String stderr) {
        this.exitCode = exitCode;
        this.stdout = stdout;
        this.stderr = stderr;
    }

    String out() {
        return new String(stdout, StandardCharsets.UTF_8);
    }

    /** The non-empty lines of stderr. */
    List<String> errLines() {
        List<String> lines = new ArrayList<>();
        for (String l : stderr.split("\n")) {
            if (!l.trim().isEmpty()) {
                lines.add(l);
            }
        }
        return lines;
    }

    static CliProcess run(Path workDir, String... args) throws IOException, InterruptedException {
        return run(workDir, null, args);
    }

    static CliProcess run(Path workDir, byte[] stdin, String... args)
            throws IOException, InterruptedException {
        return run(workDir, stdin, Map.of(), args);
    }

    /**
     * With the test's environment changed: each entry sets a variable, or removes it when its value
     * is null (e.g. {@code MOBIFACE_FFMPEG=/nonexistent}, or a PATH without ffmpeg).
     */
    static CliProcess run(Path workDir, byte[] stdin, Map<String, String> env, String... args)
            throws IOException, InterruptedException {
        return launch(Main.class, List.of("-Djava.awt.headless=true"), workDir, stdin, env, args);
    }

    /**
     * A main class in a JVM that may open windows (not headless), in the test's working folder,
     * with the named environment variables removed (e.g. DISPLAY, to test "no display").
     */
    static CliProcess runWindowed(
            Class<?> main,
            List<String> jvmOptions,
            List<String> unsetEnv,
            byte[] stdin,
            String... args)
            throws IOException, InterruptedException {
        Map<String, String> env = new HashMap<>();
        unsetEnv.forEach(k -> env.put(k, null));
        return launch(main, jvmOptions, Path.of("."), stdin, env, args);
    }

    private static CliProcess launch(
            Class<?> main,
            List<String> jvmOptions,
            Path workDir,
            byte[] stdin,
            Map<String, String> env,
            String... args)
            throws IOException, InterruptedException {
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.add("-Xmx1g");
        cmd.addAll(jvmOptions);
        cmd.add("-cp");
        cmd.add(System.getProperty("java.class.path"));
        cmd.add(main.getName());
        cmd.addAll(Arrays.asList(args));
        Path out = Files.createTempFile("mobiface-out", ".bin");
        Path err = Files.createTempFile("mobiface-err", ".txt");
        try {
            ProcessBuilder pb =
                    new ProcessBuilder(cmd)
                            .directory(workDir.toFile())
                            .redirectOutput(out.toFile())
                            .redirectError(err.toFile());
            env.forEach(
                    (k, v) -> {
                        if (v == null) {
                            pb.environment().remove(k);
                        } else {
                            pb.environment().put(k, v);
                        }
                    });
            if (stdin == null) {
                pb.redirectInput(new File("/dev/null"));
            }
            Process p = pb.start();
            if (stdin != null) {
                try (var in = p.getOutputStream()) {
                    in.write(stdin);
                }
            }
            // Only a real hang: the face framing covers about twice the pixels it did, and on a
            // shared, loaded machine llvmpipe renders the master's 118 frames in minutes.
            if (!p.waitFor(300, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                throw new AssertionError(
                        main.getSimpleName() + " " + String.join(" ", args) + " hung");
            }
            return new CliProcess(
                    p.exitValue(),
                    Files.readAllBytes(out),
                    Files.readString(err, StandardCharsets.UTF_8));
        } finally {
            Files.deleteIfExists(out);
            Files.deleteIfExists(err);
        }
    }
}
