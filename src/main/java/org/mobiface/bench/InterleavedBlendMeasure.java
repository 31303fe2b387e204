package org.mobiface.bench;

import java.io.IOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * {@link BlendBenchmark}'s methods timed interleaved, for a machine other jobs share: JMH measures
 * each benchmark for seconds and one after another, so a change in the machine's load between the
 * baseline and a blend moves their ratio (on the project's 2 cores shared by several builds, JMH's
 * error bars reach ±100 % and ratios move by a factor of two between runs). Here every sample is a
 * short batch of calls (about 0.3 ms), the methods take turns batch by batch, and each method's
 * figure is a low quantile of its batch times: a batch the scheduler interrupted is slower, never
 * faster, so the low quantile is the machine's uncontended speed, and the ratios to {@code
 * streamBaseline} come from batches taken moments apart.
 *
 * <p>The same state ({@link BlendBenchmark#setUp()}) and the same methods as the JMH benchmark; the
 * warm-up runs every method until the JIT has compiled it. Not thread-safe.
 */
public final class InterleavedBlendMeasure {
    /** The benchmark methods, the baseline first. */
    public static final String[] METHODS = {
        "streamBaseline", "floatBlend", "fixedBlend", "fixedBlendIntoDirectBuffer"
    };

    /** One (model, active) configuration: microseconds per call, in {@link #METHODS} order. */
    public static final class Row {
        public final String model;
        public final String active;
        public final double[] micros;

        Row(String model, String active, double[] micros) {
            this.model = model;
            this.active = active;
            this.micros = micros;
        }

        /** The method's time over the baseline's. */
        public double ratio(int method) {
            return micros[method] / micros[0];
        }
    }

    private InterleavedBlendMeasure() {}

    /**
     * Prints the table for both built-in models; {@code args}: samples (default 400). With this jar
     * after another build's on the class path ({@code java -cp main.jar:this.jar
     * org.mobiface.bench.InterleavedBlendMeasure}) it measures that build's blenders, for a
     * before-and-after with the same procedure.
     */
    public static void main(String[] args) throws IOException {
        int samples = args.length > 0 ? Integer.parseInt(args[0]) : 400;
        System.out.print(
                table(
                        measure(
                                Arrays.asList("default-head", "default-head-922"),
                                Arrays.asList("1", "3", "all"),
                                samples,
                                0.1),
                        samples));
    }

    /** The rows as a Markdown table, with a line saying how they were measured. */
    public static String table(List<Row> rows, int samples) {
        StringBuilder sb = new StringBuilder();
        sb.append(
                "| model | active | baseline µs | float µs | ÷ baseline | fixed µs | ÷ baseline"
                        + " | fixed → direct µs | ÷ baseline |\n");
        sb.append("|---|---|---|---|---|---|---|---|---|\n");
        for (Row r : rows) {
            sb.append(
                    String.format(
                            Locale.ROOT,
                            "| %s | %s | %.3f | %.3f | %.2f | %.3f | %.2f | %.3f | %.2f |%n",
                            r.model,
                            r.active,
                            r.micros[0],
                            r.micros[1],
                            r.ratio(1),
                            r.micros[2],
                            r.ratio(2),
                            r.micros[3],
                            r.ratio(3)));
        }
        sb.append(
                String.format(
                        Locale.ROOT,
                        "%n%d interleaved batches of about 0.3 ms per method and configuration;"
                                + " the 10th percentile of each method's time per call.%n",
                        samples));
        return sb.toString();
    }

    /**
     * @param quantile the quantile of batch times reported (0.1: the fastest tenth)
     */
    public static List<Row> measure(
            List<String> models, List<String> actives, int samples, double quantile)
            throws IOException {
        List<Row> rows = new ArrayList<>();
        for (String model : models) {
            for (String active : actives) {
                BlendBenchmark b = new BlendBenchmark();
                b.model = model;
                b.active = active;
                b.setUp();
                rows.add(new Row(model, active, measure(b, samples, quantile)));
            }
        }
        return rows;
    }

    private static double[] measure(BlendBenchmark b, int samples, double quantile) {
        int n = METHODS.length;
        // Warm-up: about 0.4 s per method, long enough for C2 to compile each.
        int[] batch = new int[n];
        for (int m = 0; m < n; m++) {
            long t0 = System.nanoTime();
            int calls = 0;
            while (System.nanoTime() - t0 < 400_000_000L) {
                call(b, m);
                calls++;
            }
            double perCall = 400_000.0 / calls; // µs
            batch[m] = Math.max(1, (int) Math.ceil(300.0 / perCall));
        }
        double[][] times = new double[n][samples];
        for (int s = 0; s < samples; s++) {
            for (int j = 0; j < n; j++) {
                int m = (s + j) % n; // rotate who goes first
                long t0 = System.nanoTime();
                for (int c = 0; c < batch[m]; c++) {
                    call(b, m);
                }
                times[m][s] = (System.nanoTime() - t0) / 1e3 / batch[m];
            }
        }
        double[] result = new double[n];
        for (int m = 0; m < n; m++) {
            double[] t = times[m];
            Arrays.sort(t);
            result[m] = t[Math.min(t.length - 1, (int) (quantile * t.length))];
        }
        return result;
    }

    private static void call(BlendBenchmark b, int method) {
        switch (method) {
            case 0:
                b.streamBaseline();
                break;
            case 1:
                b.floatBlend();
                break;
            case 2:
                b.fixedBlend();
                break;
            default:
                b.fixedBlendIntoDirectBuffer();
                break;
        }
    }
}
