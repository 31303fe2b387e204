package org.mobiface.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.head.HeadLevels;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.PoseDistances;
import org.openjdk.jmh.results.RunResult;

/**
 * The comparison of issue 15: our simplifier and meshoptimizer's on the default head's master, to
 * each of the paper's levels, time (JMH, {@link SimplifierComparisonBenchmark}) and worst-pose
 * two-sided Hausdorff distance as a percentage of the master's bounding-box diagonal (the neutral
 * and every target at weight 1, 20,000 samples per side and pose, {@link PoseDistances} exactly as
 * {@code mobiface simplify --report} measures; ours with the eyes tucked as the shipped levels
 * are). Errors are deterministic, so they are measured once, after the timings, in the same
 * process.
 *
 * <p>Usage (test scope): {@code SimplifierComparison [--errors-only] [--samples N] [-p name=v,..]}.
 */
public final class SimplifierComparison {
    private SimplifierComparison() {}

    public static void main(String[] args) throws Exception {
        boolean errorsOnly = false;
        int samples = 20000;
        Map<String, String[]> params = new TreeMap<>();
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--errors-only":
                    errorsOnly = true;
                    break;
                case "--samples":
                    samples = Integer.parseInt(args[++i]);
                    break;
                case "-p":
                    String[] kv = args[++i].split("=", 2);
                    params.put(kv[0], kv[1].split(","));
                    break;
                default:
                    throw new IllegalArgumentException("unknown argument " + args[i]);
            }
        }
        Map<String, Double> millis = new TreeMap<>();
        if (!errorsOnly) {
            Collection<RunResult> results =
                    Benchmarks.run(
                            Arrays.asList(SimplifierComparisonBenchmark.class.getSimpleName()),
                            params);
            System.out.print(Benchmarks.ratioTable(results));
            for (RunResult r : results) {
                millis.put(
                        r.getParams().getParam("tool") + "@" + r.getParams().getParam("level"),
                        r.getPrimaryResult().getScore());
            }
        }
        int[] levels = ints(params.get("level"), HeadLevels.PAPER_LEVELS);
        List<String> tools =
                params.containsKey("tool")
                        ? Arrays.asList(params.get("tool"))
                        : Arrays.asList(
                                "ours",
                                "ours-blind",
                                OffTheShelfSimplifiers.MESHOPT,
                                OffTheShelfSimplifiers.MESHOPT_MORPH,
                                OffTheShelfSimplifiers.MESHOPT_PERMISSIVE);
        MorphMesh master = DefaultHead.generate();
        StringBuilder table = new StringBuilder();
        table.append(
                String.format(
                        Locale.ROOT,
                        "%nworst-pose Hausdorff, %% of diagonal (%d samples)%n",
                        samples));
        table.append(
                "| level | tool | triangles | worst pose | worst % | ms | ours / best off-the-shelf |\n");
        table.append("|---|---|---|---|---|---|---|\n");
        try (OffTheShelfSimplifiers off = new OffTheShelfSimplifiers(master)) {
            for (int n : levels) {
                Map<String, double[]> err = new LinkedHashMap<>();
                Map<String, String> worstPose = new LinkedHashMap<>();
                Map<String, Integer> tris = new LinkedHashMap<>();
                for (String tool : tools) {
                    MorphMesh level;
                    if (tool.startsWith("ours")) {
                        level =
                                HeadLevels.tuckEyes(
                                        HeadLevels.simplify(master, n, tool.equals("ours")).mesh());
                    } else {
                        level = off.level(off.simplify(tool, n));
                    }
                    PoseDistances.Pose worst = worstPose(master, level, samples);
                    err.put(tool, new double[] {worst.hausdorffPercent()});
                    worstPose.put(tool, worst.name());
                    tris.put(tool, level.base().triangleCount());
                }
                double best = Double.POSITIVE_INFINITY;
                for (String tool : tools) {
                    if (!tool.startsWith("ours")) {
                        best = Math.min(best, err.get(tool)[0]);
                    }
                }
                for (String tool : tools) {
                    Double ms = millis.get(tool + "@" + n);
                    table.append(
                            String.format(
                                    Locale.ROOT,
                                    "| %d | %s | %d | %s | %.3f | %s | %s |%n",
                                    n,
                                    tool,
                                    tris.get(tool),
                                    worstPose.get(tool),
                                    err.get(tool)[0],
                                    ms == null ? "" : String.format(Locale.ROOT, "%.3f", ms),
                                    tool.startsWith("ours") && best < Double.POSITIVE_INFINITY
                                            ? String.format(
                                                    Locale.ROOT, "%.2f", err.get(tool)[0] / best)
                                            : ""));
                }
            }
        }
        System.out.print(table);
    }

    /**
     * The pose in which {@code level} is farthest from {@code master} ({@link
     * PoseDistances#measure}, seed 1, the first of equally far ones): every row of issue 15's
     * tables is measured by this, so they compare.
     */
    public static PoseDistances.Pose worstPose(MorphMesh master, MorphMesh level, int samples) {
        List<PoseDistances.Pose> poses = PoseDistances.measure(master, level, samples, 1);
        PoseDistances.Pose worst = poses.get(0);
        for (PoseDistances.Pose p : poses) {
            if (p.hausdorffPercent() > worst.hausdorffPercent()) {
                worst = p;
            }
        }
        return worst;
    }

    private static int[] ints(String[] given, int[] otherwise) {
        if (given == null) {
            return otherwise;
        }
        List<Integer> l = new ArrayList<>();
        for (String s : given) {
            l.add(Integer.parseInt(s));
        }
        int[] out = new int[l.size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = l.get(i);
        }
        return out;
    }
}
