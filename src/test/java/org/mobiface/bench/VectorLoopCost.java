package org.mobiface.bench;

import java.util.Locale;
import java.util.Random;

/**
 * What a vector loop's set-up costs on this JVM: the fixed-point blender's two-multiply pass
 * ({@code out[i] = (out[i] + m·(d >> 16) + ((m·(d & 0xffff) + 2^15) >>> 16)) >> s}) over the same
 * 944 components of 36 delta arrays, cut into 1, 2, 4 and 8 loops. C2 splits a vectorised loop into
 * a scalar pre-loop (to align), the vector main loop and a scalar post-loop (the remainder), so
 * every loop pays a set-up whatever its length (about 10 ns here, 2026): the floor under a blend
 * whose targets move a few hundred components each (BENCHMARKS.md, issue 15, third session). Prints
 * the fastest of 3000 batches (ten times the 36 passes each) per cut, three rounds.
 *
 * <p>Usage (test scope): {@code VectorLoopCost}.
 */
public final class VectorLoopCost {
    private static final int COMPONENTS = 944;
    private static final int TARGETS = 36;

    private VectorLoopCost() {}

    private static int split(int m, int d) {
        return m * (d >> 16) + ((m * (d & 0xffff) + 0x8000) >>> 16);
    }

    private static void pass(int m, int[] d, int[] out, int bits, int from, int to) {
        for (int i = from; i < to; i++) {
            out[i] = (out[i] + split(m, d[i])) >> bits;
        }
    }

    public static void main(String[] args) {
        int[] out = new int[COMPONENTS];
        int[][] d = new int[TARGETS][COMPONENTS];
        Random rnd = new Random(1);
        for (int[] x : d) {
            for (int i = 0; i < COMPONENTS; i++) {
                x[i] = rnd.nextInt(1 << 25) - (1 << 24);
            }
        }
        int[][] cuts = {
            {0, 944},
            {0, 600, 944},
            {0, 300, 600, 800, 944},
            {0, 150, 300, 450, 600, 700, 800, 900, 944}
        };
        for (int round = 0; round < 3; round++) {
            StringBuilder line = new StringBuilder("round " + (round + 1) + ":");
            for (int[] c : cuts) {
                long best = Long.MAX_VALUE;
                for (int rep = 0; rep < 3000; rep++) {
                    long t0 = System.nanoTime();
                    for (int repeat = 0; repeat < 10; repeat++) {
                        for (int t = 0; t < TARGETS; t++) {
                            for (int k = 0; k + 1 < c.length; k++) {
                                pass(1820, d[t], out, 0, c[k], c[k + 1]);
                            }
                        }
                    }
                    best = Math.min(best, (System.nanoTime() - t0) / 10);
                }
                line.append(
                        String.format(
                                Locale.ROOT, " %d loops %.2f µs;", c.length - 1, best / 1000.0));
            }
            System.out.println(line + " per " + TARGETS + " passes of " + COMPONENTS);
        }
    }
}
