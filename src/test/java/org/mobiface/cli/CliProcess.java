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
public final class CliProcess {
    public final int exitCode;
    public final byte[] stdout;
    public final String stderr;

    private CliProcess(int exitCode, byte[] stdout, String stderr) {
        this.exitCode = exitCode;
        this.stdout = stdout;
        this.stderr = stderr;
    }

    public String out() {
        return new String(stdout, StandardCharsets.UTF_8);
    }

    /** The non-empty lines of stderr. */
    public List<String> errLines() {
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
        return launch(
                List.of(),
                Main.class,
                List.of("-Djava.awt.headless=true"),
                workDir,
                stdin,
                env,
                args);
    }

    /**
     * As a user without root's power to write anywhere: when the tests run as root (CI,
     * containers), the child runs without the capabilities that bypass file permissions ({@code
     * setpriv} from util-linux), so that a read-only folder is read-only to it too.
     */
    static CliProcess runUnprivileged(Path workDir, String... args)
            throws IOException, InterruptedException {
        List<String> prefix =
                "root".equals(System.getProperty("user.name"))
                        ? List.of("setpriv", "--bounding-set=-dac_override,-dac_read_search")
                        : List.of();
        return launch(
                prefix,
                Main.class,
                List.of("-Djava.awt.headless=true"),
                workDir,
                null,
                Map.of(),
                args);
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
        return launch(List.of(), main, jvmOptions, Path.of("."), stdin, env, args);
    }

    /**
     * Any main class of the test classpath in a JVM of its own (e.g. one fuzz test, which Jazzer
     * wants alone in its JVM), in {@code workDir}, with environment changes as for {@link
     * #run(Path, byte[], Map, String...)} and a time limit after which it counts as hung.
     */
    public static CliProcess java(
            Class<?> main,
            List<String> jvmOptions,
            Path workDir,
            Map<String, String> env,
            long timeoutSeconds,
            String... args)
            throws IOException, InterruptedException {
        return launch(List.of(), main, jvmOptions, workDir, null, env, timeoutSeconds, args);
    }

    private static CliProcess launch(
            List<String> prefix,
            Class<?> main,
            List<String> jvmOptions,
            Path workDir,
            byte[] stdin,
            Map<String, String> env,
            String... args)
            throws IOException, InterruptedException {
        // Generous: a loaded 2-core machine takes minutes where an idle one takes seconds.
        return launch(prefix, main, jvmOptions, workDir, stdin, env, 300, args);
    }

    private static CliProcess launch(
            List<String> prefix,
            Class<?> main,
            List<String> jvmOptions,
            Path workDir,
            byte[] stdin,
            Map<String, String> env,
            long timeoutSeconds,
            String... args)
            throws IOException, InterruptedException {
        List<String> cmd = new ArrayList<>(prefix);
        cmd.addAll(javaCommand(main, jvmOptions, args));
        return start(cmd, workDir, stdin, env, main.getSimpleName() + " " + String.join(" ", args))
                .await(timeoutSeconds);
    }

    /**
     * Starts a main class in a JVM that may open windows, as {@link #runWindowed} does, and returns
     * at once: the test waits for a line on stderr, then stops it as a supervisor would.
     */
    static Running startWindowed(Class<?> main, List<String> jvmOptions, String... args)
            throws IOException {
        return start(
                javaCommand(main, jvmOptions, args),
                Path.of("."),
                null,
                Map.of(),
                main.getSimpleName());
    }

    /**
     * Starts {@code mobiface ARGS} and returns it running (a server, say), stdout readable from the
     * process, stderr discarded; the caller must destroy it.
     */
    static Process start(Path workDir, String... args) throws IOException {
        return new ProcessBuilder(javaCommand(Main.class, List.of(), args))
                .directory(workDir.toFile())
                .redirectError(ProcessBuilder.Redirect.DISCARD)
                .redirectInput(new File("/dev/null"))
                .start();
    }

    /** {@code java [-Xmx1g] OPTIONS -cp <the test classpath> MAIN ARGS}. */
    private static List<String> javaCommand(
            Class<?> main, List<String> jvmOptions, String... args) {
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        if (jvmOptions.stream().noneMatch(o -> o.startsWith("-Xmx"))) {
            cmd.add("-Xmx1g");
        }
        cmd.addAll(jvmOptions);
        cmd.add("-cp");
        cmd.add(System.getProperty("java.class.path"));
        cmd.add(main.getName());
        cmd.addAll(Arrays.asList(args));
        return cmd;
    }

    private static Running start(
            List<String> cmd, Path workDir, byte[] stdin, Map<String, String> env, String name)
            throws IOException {
        Path out = Files.createTempFile("mobiface-out", ".bin");
        Path err = Files.createTempFile("mobiface-err", ".txt");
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
        Process p;
        try {
            p = pb.start();
            if (stdin != null) {
                try (var in = p.getOutputStream()) {
                    in.write(stdin);
                }
            }
        } catch (IOException e) {
            Files.deleteIfExists(out);
            Files.deleteIfExists(err);
            throw e;
        }
        return new Running(p, out, err, name);
    }

    /** A child JVM still running; its output files go when it is awaited or terminated. */
    static final class Running {
        private final Process process;
        private final Path out;
        private final Path err;
        private final String name;

        private Running(Process process, Path out, Path err, String name) {
            this.process = process;
            this.out = out;
            this.err = err;
            this.name = name;
        }

        /** Waits until stderr contains {@code text}; false if the time runs out or it exits. */
        boolean awaitStderr(String text, long seconds) throws IOException, InterruptedException {
            long end = System.nanoTime() + seconds * 1_000_000_000L;
            while (System.nanoTime() < end) {
                if (Files.readString(err, StandardCharsets.UTF_8).contains(text)) {
                    return true;
                }
                if (!process.isAlive()) {
                    return Files.readString(err, StandardCharsets.UTF_8).contains(text);
                }
                Thread.sleep(50);
            }
            return false;
        }

        /** Sends SIGTERM (what {@link Process#destroy()} sends on Unix) and waits for the exit. */
        CliProcess terminate(long seconds) throws IOException, InterruptedException {
            process.destroy();
            return await(seconds);
        }

        /** Waits for the exit; a child still running after {@code seconds} counts as hung. */
        CliProcess await(long seconds) throws IOException, InterruptedException {
            try {
                if (!process.waitFor(seconds, TimeUnit.SECONDS)) {
                    process.destroyForcibly();
                    throw new AssertionError(name + " hung");
                }
                return new CliProcess(
                        process.exitValue(),
                        Files.readAllBytes(out),
                        Files.readString(err, StandardCharsets.UTF_8));
            } finally {
                Files.deleteIfExists(out);
                Files.deleteIfExists(err);
            }
        }
    }
}
