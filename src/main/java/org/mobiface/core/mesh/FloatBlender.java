package org.mobiface.core.mesh;

/**
 * Blends a {@link MorphMesh} in float: the desktop and ES 2.0 path.
 *
 * <p>Computes the paper's equation 3 for positions and normals,
 *
 * <pre>    R = M0 + Σ_i w_i · (M_i − M0)</pre>
 *
 * over the sparse relative targets: the output starts as a copy of the base M0 and each active
 * target adds {@code w·delta} to the vertices it moves; vertices no active target moves stay
 * exactly at the base. Engines that keep absolute targets write the same thing as {@code
 * base·(1−Σw) + Σ w·target}; the identity {@code base·(1−Σw) + Σw·target = base + Σw·(target−base)}
 * is why relative targets need no weight normalisation and cost nothing for untouched vertices.
 *
 * <p>Weights: indexed like {@link MorphMesh#targets()}; the paper keeps them (and their sum) in
 * [0,1], this class does not clamp them. Weights with magnitude below 2^−16 are skipped, and an
 * optional cap keeps only the largest few (see {@link ActiveTargets}).
 *
 * <p>Normals are <em>not</em> renormalised: a blend of unit normals is slightly shorter than 1 and
 * the renderer normalises (GL_NORMALIZE on ES 1.x, {@code normalize()} in the ES 2.0 shader), which
 * is cheaper there than a square root per vertex here.
 *
 * <p>The hot path ({@link #blend}) allocates nothing and checks no arguments. Not thread-safe: an
 * instance keeps per-call scratch state; use one per thread.
 */
public final class FloatBlender {
    private final float[] basePositions;
    private final float[] baseNormals;
    private final SparseTargets targets;
    private final float[][] positionDeltas;
    private final float[][] normalDeltas;
    private final SparseTargets.Runs exactRuns;
    private final SparseTargets.Runs bridgedRuns;
    private final ActiveTargets active;

    /** A blender visiting every target with a non-negligible weight. */
    public FloatBlender(MorphMesh mesh) {
        this(mesh, Integer.MAX_VALUE);
    }

    /**
     * @param maxActiveTargets at most this many targets are blended per call, the largest weights
     *     first
     */
    public FloatBlender(MorphMesh mesh, int maxActiveTargets) {
        this(mesh, maxActiveTargets, null);
    }

    private FloatBlender(MorphMesh mesh, int maxActiveTargets, int[] onlyVertices) {
        this.basePositions = mesh.base().positions();
        this.baseNormals = mesh.base().normals();
        this.targets = new SparseTargets(mesh.targets(), onlyVertices);
        this.positionDeltas = targets.atOutput(targets.positionDeltas);
        this.normalDeltas = targets.atOutput(targets.normalDeltas);
        this.exactRuns = targets.runs();
        // A few measured vertices gain nothing from bridging (and their gaps are wide).
        this.bridgedRuns =
                onlyVertices != null
                        ? exactRuns
                        : targets.bridged(SparseTargets.BRIDGED_GAP, basePositions, baseNormals);
        this.active = new ActiveTargets(targets.targetCount(), maxActiveTargets);
    }

    /**
     * A blender that moves only the given vertices; every other vertex of the output stays at the
     * base. The same sums, in the same order and with the same 2^−16 skip, as the full blend gives
     * for those vertices, at a few multiply-adds per target: for measuring a handful of points (the
     * lip points of the mouth metrics) on every frame.
     *
     * @param vertices the vertex indices to blend, any order
     */
    public static FloatBlender ofVertices(MorphMesh mesh, int[] vertices) {
        return new FloatBlender(mesh, Integer.MAX_VALUE, vertices);
    }

    public int vertexCount() {
        return basePositions.length / 3;
    }

    /**
     * Writes R for the given weights.
     *
     * @param weights one per target (the array may be longer)
     * @param outPositions receives x,y,z per vertex (at least 3 × vertexCount floats)
     * @param outNormals receives x,y,z per vertex, not renormalised; null to skip normals
     */
    public void blend(float[] weights, float[] outPositions, float[] outNormals) {
        active.select(weights);
        System.arraycopy(basePositions, 0, outPositions, 0, basePositions.length);
        addDeltas(positionDeltas, outPositions);
        if (outNormals != null) {
            System.arraycopy(baseNormals, 0, outNormals, 0, baseNormals.length);
            addDeltas(normalDeltas, outNormals);
        }
    }

    /**
     * The sparse sum, run by run; one index for output and deltas, short gaps bridged (see
     * SparseTargets#bridged: the same bits), the exact runs for a weight that is not finite.
     */
    private void addDeltas(float[][] deltas, float[] out) {
        for (int a = 0; a < active.count; a++) {
            int t = active.index[a];
            float w = active.weight[a];
            float[] d = deltas[t];
            SparseTargets.Runs runs = Float.isFinite(w) ? bridgedRuns : exactRuns;
            int[] runStart = runs.start;
            int[] runOffset = runs.offset;
            int[] runLength = runs.length;
            for (int r = runStart[t], end = runStart[t + 1]; r < end; r++) {
                for (int i = runOffset[r], e = i + runLength[r]; i < e; i++) {
                    out[i] += w * d[i];
                }
            }
        }
    }
}
