package org.mobiface.bench;

import java.io.IOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * {@code mobiface bench startup}'s procedure: whole-process wall times of commands, each against
 * FreeTTS's own cold start ({@link FreeTTSColdStart}: a fresh JVM that allocates kevin16 and speaks
 * the same words) measured in the same run. The processes take turns, one run of each per round, so
 * a change in the machine's load hits all of them alike; the figures are medians over the rounds. A
 * first, unmeasured round lets the launcher do its first-use work (building the jar, making the
 * class-data archive); its times are reported apart.
 *
 * <p>Not thread-safe; one measurement at a time.
 */
public final class StartupMeasure {
    /** Seconds per round of each command, the baseline first. */
    public static final class Result {
        public final List<String> names;
        public final double[] firstRun;
        public final double[][] runs;

        Result(List<String> names, double[] firstRun, double[][] runs) {
            this.names = names;
            this.firstRun = firstRun;
            this.runs = runs;
        }

        public double median(int command) {
            return PipelineMeasure.median(runs[command]);
        }

        /** The command's median over the baseline's. */
        public double ratio(int command) {
            return median(command) / median(0);
        }
    }

    private StartupMeasure() {}

    /**
     * @param names a label per command, the baseline's first
     * @param commands the processes to time, {@link FreeTTSColdStart}'s first
     */
    public static Result measure(List<String> names, List<List<String>> commands, int rounds)
            throws IOException, InterruptedException {
        int n = commands.size();
        double[] first = new double[n];
        for (int c = 0; c < n; c++) {
            first[c] = seconds(commands.get(c));
        }
        double[][] runs = new double[n][rounds];
        for (int r = 0; r < rounds; r++) {
            for (int j = 0; j < n; j++) {
                int c = (r + j) % n; // rotate who goes first
                runs[c][r] = seconds(commands.get(c));
            }
        }
        return new Result(new ArrayList<>(names), first, runs);
    }

    /** The baseline process: this JVM's java on the jar's class path, the words as arguments. */
    public static List<String> freettsColdStart(String java, String jar, String spokenText) {
        List<String> cmd =
                new ArrayList<>(Arrays.asList(java, "-cp", jar, FreeTTSColdStart.class.getName()));
        cmd.addAll(Arrays.asList(spokenText.trim().split("\\s+")));
        return cmd;
    }

    /** Wall time of one run of the process, its output discarded; it must exit with 0. */
    static double seconds(List<String> cmd) throws IOException, InterruptedException {
        long t0 = System.nanoTime();
        Process p =
                new ProcessBuilder(cmd)
                        .redirectOutput(ProcessBuilder.Redirect.DISCARD)
                        .redirectError(ProcessBuilder.Redirect.INHERIT)
                        .start();
        if (!p.waitFor(5, TimeUnit.MINUTES)) {
            p.destroyForcibly();
            throw new IllegalStateException("timed out: " + String.join(" ", cmd));
        }
        if (p.exitValue() != 0) {
            throw new IllegalStateException(
                    "exit " + p.exitValue() + " from " + String.join(" ", cmd));
        }
        return (System.nanoTime() - t0) / 1e9;
    }
}
