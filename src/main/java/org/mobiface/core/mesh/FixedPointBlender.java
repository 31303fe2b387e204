package org.mobiface.core.mesh;

import java.nio.Buffer;
import java.nio.IntBuffer;

/**
 * Blends a {@link MorphMesh} in 16.16 fixed point with int arithmetic only: the handset path, whose
 * output goes straight into OpenGL ES 1.x {@code GL_FIXED} vertex and normal arrays (plain 16.16 in
 * model units; no scale for the renderer to apply).
 *
 * <p>Computes equation 3 ({@code R = M0 + Σ w_i·(M_i − M0)}, see {@link FloatBlender} for the
 * relative-target identity it relies on) as
 *
 * <pre>    A[v] = B[v] + Σ_active round(W_i · D_i[v] / 65536),    R[v] = round(A[v] / 2^s)</pre>
 *
 * B is the base in 16.16 widened exactly by s extra fractional bits (so a vertex no active target
 * moves comes out as exactly the 16.16 base, frame after frame), D the sparse deltas converted with
 * 16+s fractional bits, both once, at construction; W_i is the weight in 16.16, each product is the
 * 64-bit product rounded (halves up, as {@link FixedPoint#mul}; a handset does it with one 32×32→64
 * multiply), computed exactly in 32-bit ints here ({@link #product}). The output array itself
 * accumulates A where some target's runs reach (elsewhere it is a copy of the 16.16 base), and the
 * last active target's pass shifts it down to 16.16 as it adds. The guard bits s (0..8, {@link
 * #guardBits()}) are the most the model's worst case leaves room for: a head in metres gets 8.
 * Without them every active target would add up to half a step of rounding (25 targets at weight 1
 * on a 10 cm head missed the 10^−4-of-the-diagonal mark).
 *
 * <p>Precision, in steps of 2^−16 model units, per coordinate against the exact result:
 *
 * <pre>    0.5 + 0.5 + 2^−s · Σ_active (1 + |w_i|) / 2 + Σ_active |d_i| / 2</pre>
 *
 * (base rounding; final rounding; product and delta rounding at the finer step; the 16.16 weight's
 * rounding of at most 2^−17 times the delta d_i in model units). A weight of exactly 1 multiplies
 * exactly.
 *
 * <p>Range. The constructor rejects a model whose worst case (|base| + Σ|delta| on a coordinate,
 * i.e. every weight at ±1) does not fit 16.16, so no weight in [−1,1] can overflow. Weights are
 * clamped to [−1,1] to keep that guarantee (the float blender does not clamp; the two differ only
 * outside the paper's range). Weights below 2^−16 in magnitude are skipped and an optional cap
 * keeps only the largest (see {@link ActiveTargets}).
 *
 * <p>Normals are not renormalised (enable GL_NORMALIZE). The hot path allocates nothing and checks
 * no arguments. Not thread-safe: an instance keeps per-call scratch state; use one per thread.
 */
public final class FixedPointBlender {
    private static final int MAX_GUARD_BITS = 8;

    private final int positionBits;
    private final int normalBits;
    private final int[] basePositions;
    private final int[] baseNormals;
    private final int[] widePositions;
    private final int[] wideNormals;
    private final int[] runStart;
    private final int[] runOffset;
    private final int[] runLength;
    private final int[][] positionDeltas;
    private final int[][] normalDeltas;
    private final int[] positionLargest;
    private final int[] normalLargest;
    private final ActiveTargets active;
    private final RunCover cover;
    private int[] scratchPositions;
    private int[] scratchNormals;

    /** A blender visiting every target with a non-negligible weight. */
    public FixedPointBlender(MorphMesh mesh) {
        this(mesh, Integer.MAX_VALUE);
    }

    /**
     * @param maxActiveTargets at most this many targets per call, the largest weights first
     * @throws IllegalArgumentException if the model's worst case does not fit 16.16
     */
    public FixedPointBlender(MorphMesh mesh, int maxActiveTargets) {
        SparseTargets sparse = new SparseTargets(mesh.targets());
        this.positionBits = guardBits(worstCase(mesh, sparse, true), "position");
        this.normalBits = guardBits(worstCase(mesh, sparse, false), "normal");
        float ps = Math.scalb(1f, 16 + positionBits);
        float ns = Math.scalb(1f, 16 + normalBits);
        this.basePositions = toFixed(mesh.base().positionsView(), 65536f);
        this.baseNormals = toFixed(mesh.base().normalsView(), 65536f);
        // product(w, 0) is exactly 0, so bridging the short gaps changes no bit.
        SparseTargets.Runs runs = sparse.bridged(SparseTargets.BRIDGED_GAP);
        this.runStart = runs.start;
        this.runOffset = runs.offset;
        this.runLength = runs.length;
        this.positionDeltas = sparse.atOutput(toFixed(sparse.positionDeltas, ps));
        this.normalDeltas = sparse.atOutput(toFixed(sparse.normalDeltas, ns));
        this.positionLargest = largest(positionDeltas);
        this.normalLargest = largest(normalDeltas);
        this.active = new ActiveTargets(sparse.targetCount(), maxActiveTargets);
        this.cover = new RunCover(runs, basePositions.length);
        this.widePositions = widened(basePositions, positionBits, cover);
        this.wideNormals = widened(baseNormals, normalBits, cover);
    }

    /**
     * The extra fractional bits s positions are accumulated with (0..8) before rounding to 16.16.
     */
    public int guardBits() {
        return positionBits;
    }

    /** The guard bits normals are accumulated with (0..8). */
    int normalGuardBits() {
        return normalBits;
    }

    public int vertexCount() {
        return basePositions.length / 3;
    }

    /**
     * Writes R for the given weights into int arrays.
     *
     * @param weights one per target (the array may be longer), clamped to [−1,1]
     * @param outPositions receives 16.16 x,y,z per vertex (plain 16.16: the s guard bits are
     *     shifted out before this returns)
     * @param outNormals receives 16.16 x,y,z per vertex, not renormalised; null to skip
     */
    public void blend(float[] weights, int[] outPositions, int[] outNormals) {
        active.select(weights);
        blend(
                positionDeltas,
                positionLargest,
                basePositions,
                widePositions,
                positionBits,
                outPositions);
        if (outNormals != null) {
            blend(normalDeltas, normalLargest, baseNormals, wideNormals, normalBits, outNormals);
        }
    }

    /**
     * Writes R into buffers (heap or direct, e.g. those handed to {@code glVertexPointer}), 3 ×
     * vertexCount ints each from the buffer's position; the positions are left unchanged. Blends
     * into int[] scratch and bulk-copies (a memcpy for direct buffers, far faster than element
     * access); the first call allocates that scratch, later calls allocate nothing.
     *
     * @param outNormals null to skip normals
     */
    public void blend(float[] weights, IntBuffer outPositions, IntBuffer outNormals) {
        if (scratchPositions == null) {
            scratchPositions = new int[basePositions.length];
            scratchNormals = new int[baseNormals.length];
        }
        blend(weights, scratchPositions, outNormals == null ? null : scratchNormals);
        putAt(outPositions, scratchPositions);
        if (outNormals != null) {
            putAt(outNormals, scratchNormals);
        }
    }

    private static void putAt(IntBuffer out, int[] values) {
        int p0 = out.position();
        out.put(values);
        // Buffer.position(int), not IntBuffer's covariant override: the core targets Java 8 APIs.
        ((Buffer) out).position(p0);
    }

    /**
     * One array's R: A = B + Σ round(W·D / 65536), R = round(A / 2^bits). The output starts as a
     * copy of {@code wide}: the 16.16 base where no target's run reaches, so it needs no shift, and
     * B plus half a step where one does (see {@link #widened}); the active targets' passes add to
     * it there. The sum is in int arithmetic, which wraps modulo 2^32, and its value fits an int,
     * so the passes may come in any order and give the same bits: the one whose runs cover the most
     * components goes last and drops the guard bits as it adds (the third pass over the whole
     * output that this replaces cost 0.2 to 0.3 of the copy floor on the master with one target
     * active), and only the rest of the touched components ({@link RunCover}) are shifted down
     * after it.
     */
    private void blend(int[][] deltas, int[] largest, int[] base, int[] wide, int bits, int[] out) {
        int last = -1;
        for (int a = 0; a < active.count; a++) {
            if (last < 0 || cover.covered(active.index[a]) > cover.covered(active.index[last])) {
                last = a;
            }
        }
        if (last < 0) {
            System.arraycopy(base, 0, out, 0, base.length);
            return;
        }
        RunCover c = cover;
        System.arraycopy(wide, 0, out, 0, wide.length);
        for (int a = 0; a < active.count; a++) {
            if (a != last) {
                add(a, deltas, largest, out, 0);
            }
        }
        add(last, deltas, largest, out, bits);
        if (bits > 0) {
            int t = active.index[last];
            for (int k = c.shiftedFrom[t]; k < c.shiftedFrom[t + 1]; k++) {
                for (int i = c.shiftedStart[k], e = c.shiftedEnd[k]; i < e; i++) {
                    out[i] >>= bits;
                }
            }
        }
    }

    /**
     * Active target a's pass: {@code out[i] = (out[i] + round(W·D[i] / 65536)) >> bits} over its
     * runs (one index for every array, short gaps bridged, see SparseTargets), in int arithmetic
     * only, each loop the 64-bit rounding exactly in a form C2 vectorises: ±D for a weight of ±1,
     * the plain int product where the target's largest delta lets W·D + 2^15 fit an int ({@link
     * #narrow}), else {@link #split} (the weight's sign taken out of the loop).
     */
    private void add(int a, int[][] deltas, int[] largest, int[] out, int bits) {
        int t = active.index[a];
        int w = weight(active.weight[a]);
        int[] d = deltas[t];
        int from = runStart[t];
        int to = runStart[t + 1];
        if (w == FixedPoint.ONE || w == -FixedPoint.ONE) {
            addWhole(w > 0, d, out, bits, from, to);
        } else if (narrow(w, largest[t])) {
            addNarrow(w, d, out, bits, from, to);
        } else if (w >= 0) {
            addSplit(w, d, out, bits, from, to);
        } else {
            addSplitNegated(-w, d, out, bits, from, to);
        }
    }

    /** Weight ±1: (±2^16·d + 2^15) >> 16 is ±d exactly, no multiply. */
    private void addWhole(boolean plus, int[] d, int[] out, int bits, int fromRun, int toRun) {
        int sign = plus ? 0 : -1;
        for (int r = fromRun; r < toRun; r++) {
            for (int i = runOffset[r], e = i + runLength[r]; i < e; i++) {
                out[i] = (out[i] + ((d[i] ^ sign) - sign)) >> bits;
            }
        }
    }

    private void addNarrow(int w, int[] d, int[] out, int bits, int fromRun, int toRun) {
        for (int r = fromRun; r < toRun; r++) {
            for (int i = runOffset[r], e = i + runLength[r]; i < e; i++) {
                out[i] = (out[i] + ((w * d[i] + 0x8000) >> 16)) >> bits;
            }
        }
    }

    private void addSplit(int m, int[] d, int[] out, int bits, int fromRun, int toRun) {
        for (int r = fromRun; r < toRun; r++) {
            for (int i = runOffset[r], e = i + runLength[r]; i < e; i++) {
                out[i] = (out[i] + split(m, d[i])) >> bits;
            }
        }
    }

    /** w·d = (−w)·(−d): {@link #addSplit} for a negative weight −m. */
    private void addSplitNegated(int m, int[] d, int[] out, int bits, int fromRun, int toRun) {
        for (int r = fromRun; r < toRun; r++) {
            for (int i = runOffset[r], e = i + runLength[r]; i < e; i++) {
                out[i] = (out[i] + split(m, -d[i])) >> bits;
            }
        }
    }

    /**
     * Whether {@code (w·d + 0x8000) >> 16} in int arithmetic is the 64-bit rounding for every |d| ≤
     * largest: when |w·d| + 2^15 stays within the int range nothing wraps. At weight 1/36 (every
     * target of the default head active) this holds for all its position deltas.
     */
    static boolean narrow(int w, int largest) {
        return Math.abs(w) * (long) largest <= Integer.MAX_VALUE - 0x8000;
    }

    /**
     * {@code (int) ((w·(long) d + 0x8000) >> 16)}, the 16.16 product rounded halves up, for |w| ≤
     * 2^16 and |d| < 2^30, with 32-bit ints only: {@link #split} of w and d, or of −w and −d for a
     * negative w (the same product).
     */
    static int product(int w, int d) {
        return w >= 0 ? split(w, d) : split(-w, -d);
    }

    /**
     * {@link #product} for 0 ≤ m ≤ 2^16: split d = h·2^16 + l (l the low half, unsigned; h = d >>
     * 16 carries the sign); then ⌊(m·d + 2^15) / 2^16⌋ = m·h + ⌊(m·l + 2^15) / 2^16⌋, since an
     * integer multiple of the divisor comes out of a floor whole. m·l + 2^15 is at most 2^16·(2^16
     * − 1) + 2^15 < 2^32 and never negative, so the unsigned shift {@code >>>} gets it exactly
     * although it may not fit a signed int, and the rest is exact modulo 2^32: the result is the
     * 64-bit one for every int d whose product fits an int (with |d| < 2^30 it is below 2^30). Two
     * multiplies, where a signed weight would need the low half cut into bytes (three). A 32×32→64
     * multiply is what a handset's ARM does in one instruction; the JIT on this JVM cannot
     * vectorise the long one, but it does this.
     */
    static int split(int m, int d) {
        return m * (d >> 16) + ((m * (d & 0xffff) + 0x8000) >>> 16);
    }

    /** The most guard bits (≤ 8) that keep the worst case within 2^30, leaving a factor 2. */
    private static int guardBits(double worst, String what) {
        if (!(worst * 65536.0 <= Integer.MAX_VALUE - 1.0)) {
            throw new IllegalArgumentException(
                    "model too large for 16.16: worst-case "
                            + what
                            + " coordinate "
                            + worst
                            + " (all weights at 1) exceeds 32767");
        }
        int s = MAX_GUARD_BITS;
        while (s > 0 && worst * Math.scalb(1.0, 16 + s) > (double) (1 << 30)) {
            s--;
        }
        return s;
    }

    /** Per target, the largest |D| of its deltas. */
    private static int[] largest(int[][] deltas) {
        int[] out = new int[deltas.length];
        for (int t = 0; t < deltas.length; t++) {
            for (int d : deltas[t]) {
                out[t] = Math.max(out[t], Math.abs(d));
            }
        }
        return out;
    }

    /** The weight in 16.16, clamped to [−1,1] so the constructor's range check holds. */
    private static int weight(float w) {
        return FixedPoint.toFixed(Math.max(-1f, Math.min(1f, w)));
    }

    /** Max over coordinates of |base| + Σ_targets |delta|: R's magnitude bound for |w| ≤ 1. */
    private static double worstCase(MorphMesh mesh, SparseTargets sparse, boolean positions) {
        float[] base = positions ? mesh.base().positionsView() : mesh.base().normalsView();
        float[] deltas = positions ? sparse.positionDeltas : sparse.normalDeltas;
        double[] sum = new double[base.length];
        for (int i = 0; i < base.length; i++) {
            sum[i] = Math.abs((double) base[i]);
        }
        for (int j = 0; j < sparse.vertex3.length; j++) {
            for (int c = 0; c < 3; c++) {
                sum[sparse.vertex3[j] + c] += Math.abs((double) deltas[3 * j + c]);
            }
        }
        double worst = 0;
        for (double s : sum) {
            if (Double.isNaN(s) || Double.isInfinite(s)) {
                return Double.POSITIVE_INFINITY; // a NaN model fits nowhere
            }
            worst = Math.max(worst, s);
        }
        return worst;
    }

    /**
     * Where some target's runs reach, the 16.16 base widened exactly by the guard bits plus half of
     * their step: A starts there, so R = A >> bits rounds halves up, and a component no active
     * target moves comes out as exactly the 16.16 base. Elsewhere the 16.16 base itself.
     */
    private static int[] widened(int[] base, int bits, RunCover cover) {
        int half = bits == 0 ? 0 : 1 << (bits - 1);
        int[] out = base.clone();
        for (int k = 0; k < cover.touchedStart.length; k++) {
            for (int i = cover.touchedStart[k]; i < cover.touchedEnd[k]; i++) {
                out[i] = (base[i] << bits) + half;
            }
        }
        return out;
    }

    private static int[] toFixed(float[] values, float scale) {
        int[] out = new int[values.length];
        for (int i = 0; i < values.length; i++) {
            out[i] = Math.round(values[i] * scale);
        }
        return out;
    }
}
