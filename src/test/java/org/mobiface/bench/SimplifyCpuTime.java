package org.mobiface.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.head.HeadLevels;
import org.mobiface.core.mesh.MorphMesh;

/**
 * The default head's master to one level, morph-aware ({@link HeadLevels#simplify}), timed in
 * thread CPU time rather than wall time, so that other jobs on a shared machine count less: runs it
 * {@code runs} times and prints the median of the second half (after the JIT has warmed up). Run it
 * with two class paths back to back (an older build's classes first for "before"), as BENCHMARKS.md
 * does.
 *
 * <p>Usage (test scope): {@code SimplifyCpuTime [triangles] [runs] [PART,PART... | -] [interior | -
 * ] [fit | swap | fit,swap]} (default 922, 12, no placement, no interior error, no fit or swap):
 * the third argument is the parts to place ({@code simplify --place}), the fourth {@code interior}
 * for {@code simplify --interior}, the fifth {@code fit} for {@code simplify --fit} ({@link
 * HeadLevels#fitted}) and {@code swap} for {@code simplify --swap} (after the fit, as the command
 * does), timed with the simplification.
 */
public final class SimplifyCpuTime {
    private SimplifyCpuTime() {}

    public static void main(String[] args) {
        int triangles = args.length > 0 ? Integer.parseInt(args[0]) : 922;
        int runs = args.length > 1 ? Integer.parseInt(args[1]) : 12;
        String[] placed =
                args.length > 2 && !args[2].equals("-") ? args[2].split(",") : new String[0];
        boolean interior = args.length > 3 && args[3].equals("interior");
        List<String> after = args.length > 4 ? List.of(args[4].split(",")) : List.of();
        boolean fit = after.contains("fit");
        boolean swap = after.contains("swap");
        MorphMesh master = DefaultHead.generate();
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        double[] ms = new double[runs];
        for (int i = 0; i < runs; i++) {
            long t = mx.getCurrentThreadCpuTime();
            var r = HeadLevels.simplify(master, triangles, true, interior, placed);
            if (fit) {
                r = HeadLevels.fitted(master, r, true);
            }
            if (swap) {
                r.swap(master, true);
            }
            ms[i] = (mx.getCurrentThreadCpuTime() - t) / 1e6;
        }
        double[] warm = Arrays.copyOfRange(ms, runs / 2, runs);
        Arrays.sort(warm);
        System.out.printf(
                Locale.ROOT,
                "master (%d targets) -> %d: median %.1f ms CPU of the last %d runs%n",
                master.targets().size(),
                triangles,
                warm[warm.length / 2],
                warm.length);
    }
}
