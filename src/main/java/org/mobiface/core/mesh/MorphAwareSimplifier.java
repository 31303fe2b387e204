package org.mobiface.core.mesh;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collection;
import java.util.List;
import java.util.Objects;
import org.mobiface.core.InvalidInputException;

/**
 * Reduces a morph mesh (neutral + relative targets) to a triangle budget by edge collapse, keeping
 * every target a valid relative target of the reduced mesh.
 *
 * <p>The algorithm, and the papers it follows:
 *
 * <ul>
 *   <li>Quadric error metrics: M. Garland and P. Heckbert, "Surface Simplification Using Quadric
 *       Error Metrics", SIGGRAPH 1997. Each vertex carries the area-weighted sum of the squared
 *       distances to the planes of its triangles; open borders and seams add planes perpendicular
 *       to their triangles through the border edge (the paper's "boundary constraint planes").
 *   <li>Deformation-sensitive decimation: A. Mohr and M. Gleicher, "Deformation Sensitive
 *       Decimation", 2003. The error of a collapse is the sum of the quadric errors in the neutral
 *       pose and in every target pose, so regions that a target moves strongly keep their detail
 *       even where the neutral face is flat.
 *   <li>The pipeline of named stages, the vertex kinds and the "collapse only along a seam or a
 *       border" rule follow meshoptimizer's {@code simplifier.cpp} (A. Kapoulkine).
 * </ul>
 *
 * <p>Placement: every collapse is a <em>half-edge collapse</em>: vertex u is removed and the kept
 * vertex v stays where it is in every pose. Both directions of an edge are candidates, so this is
 * "the best endpoint, evaluated in every pose". We chose endpoints over each pose's optimal point
 * because the kept vertex then keeps its original position, texture coordinate and target deltas
 * bit for bit: seams, part borders and feature points do not move at all, and two vertices that
 * meet exactly in a target (the lip rows of a closed mouth, the lid rows of a blink) still meet
 * exactly. The price is a somewhat larger geometric error than optimal placement at the same count.
 * {@link Options.Builder#optimalPlacement} (off by default) lets the kept vertex of an edge whose
 * two ends no target moves (interior, unlocked, unpartnered) go to the optimum of the quadric
 * summed over the poses instead; its position is then the same in every pose, so the targets'
 * deltas there stay zero. docs/simplification.md has what it did to the default head's levels.
 *
 * <p>Closures: two vertices that are distinct in some pose but coincide (within {@link
 * Options.Builder#contactTolerance}) in another are <em>partners</em>; a partnered vertex is only
 * removed together with its partner, into a partnered pair (a coupled collapse), so the upper and
 * the lower row keep the same vertices and close without a gap. A vertex with more than one partner
 * is locked, with its whole contact group.
 *
 * <p>Validity, checked for every collapse before it is accepted: manifold link condition, no
 * triangle of the new fan degenerate or flipped in ANY pose (also when {@code morphAware(false)}:
 * that option only changes the error that ranks collapses), seams, part borders and open borders
 * only collapse along themselves, locked vertices (user locks, feature points, ends of non-manifold
 * edges, corners where seams meet) are never removed.
 *
 * <p>Errors: unusable input from a user (a degenerate or non-finite triangle, a non-positive target
 * count, a model too large) is an {@link InvalidInputException} with one line naming the part or
 * option; a null argument is a {@link NullPointerException}. Non-manifold edges are not refused:
 * their end vertices are locked and counted in {@link Result#nonManifoldEdgeCount()} (best effort).
 *
 * <p>Sparse poses: a target moves part of the face, and a vertex none of whose triangles it moves
 * has in that pose the neutral's plane quadric, normals and fold checks. The stages work only on
 * the poses that move something ({@link PosePositions#moved}, {@link PoseQuadrics#evaluated},
 * {@link InputNormals#moved}) and take the neutral's doubles for the others, in the same places of
 * the same sums, so the result is bit for bit the one the dense pose loops give.
 *
 * <p>Deterministic (ties broken on vertex indices, no hash order anywhere). Stateless and
 * thread-safe: each call works on its own arrays.
 */
public final class MorphAwareSimplifier {
    /** Prints each accepted collapse to stderr; compiles away when false. */
    static final boolean TRACE = false;

    /** Largest (vertices x poses) we accept; quadrics need 80 bytes per vertex and pose. */
    static final long MAX_VERTEX_POSES = 2_000_000L;

    /** Weight of a border plane relative to the area weight of a triangle plane (per edge²). */
    static final double BORDER_WEIGHT = 4.0;

    /**
     * Weight of a point quadric at each vertex's own neutral position, relative to its area. It
     * breaks the ties of flat regions (all zero-error collapses) in favour of compact clusters and
     * well-shaped triangles instead of index order; small enough not to matter where there is
     * curvature.
     */
    static final double REGULARIZATION = 1e-3;

    /**
     * Weight of the interior error ({@link Options.Builder#interiorError}): a collapse costs this
     * times the area it covers times the error poses times the largest squared distance of the
     * master's points it stands for to the new fan, as if all of that area lay that far off in
     * every pose. Chosen on the default head from 0.3, 1, 3 and 10, each with the tie-breaking
     * {@link #REGULARIZATION} halved and doubled (docs/simplification.md, measured with the term in
     * the neutral pose; the shipped term takes every pose).
     */
    static final double INTERIOR_WEIGHT = 3;

    /**
     * A collapse may turn a triangle's normal by less than about 80 degrees in any pose: dot of old
     * and new normals must exceed this fraction of their lengths (0 would only refuse true flips; a
     * little margin keeps long chains of collapses from folding slowly).
     */
    private static final double FLIP_COS = 0.15;

    /** Triangles with less area than this fraction of diagonal² count as degenerate. */
    static final double DEGENERATE_AREA = 1e-10;

    private static final int LOCK_USER = 1;
    private static final int LOCK_FEATURE_POINT = 2;
    private static final int LOCK_NON_MANIFOLD = 4;
    private static final int LOCK_COMPLEX = 8;
    private static final int LOCK_CONTACT = 16;

    private MorphAwareSimplifier() {}

    /** How to simplify. Immutable; build with {@link #builder()}. */
    public static final class Options {
        private final int targetTriangles;
        private final boolean morphAware;
        private final boolean preserveBoundaries;
        private final int[] lockedVertices;
        private final double contactTolerance;
        private final boolean dropDegenerateTriangles;
        private final String[] dropParts;
        private final String[] weightedParts;
        private final double[] partWeights;
        private final String[] placedParts;
        private final boolean interiorError;
        private final boolean fitPositions;
        private final boolean swapEdges;

        private Options(Builder b) {
            this.targetTriangles = b.targetTriangles;
            this.morphAware = b.morphAware;
            this.preserveBoundaries = b.preserveBoundaries;
            this.lockedVertices = b.lockedVertices.clone();
            this.contactTolerance = b.contactTolerance;
            this.dropDegenerateTriangles = b.dropDegenerateTriangles;
            this.dropParts = b.dropParts.clone();
            this.placedParts = b.placedParts.clone();
            this.interiorError = b.interiorError;
            this.fitPositions = b.fitPositions;
            this.swapEdges = b.swapEdges;
            this.weightedParts = b.weightedParts.toArray(new String[0]);
            this.partWeights = new double[weightedParts.length];
            for (int i = 0; i < partWeights.length; i++) {
                partWeights[i] = b.partWeights.get(i);
            }
        }

        /** The error weight of a part: 1 unless {@link Builder#partWeight} set it. */
        public double partWeight(String part) {
            double w = 1;
            for (int i = 0; i < weightedParts.length; i++) {
                if (weightedParts[i].equals(part)) {
                    w = partWeights[i];
                }
            }
            return w;
        }

        public static Builder builder() {
            return new Builder();
        }

        public int targetTriangles() {
            return targetTriangles;
        }

        public boolean morphAware() {
            return morphAware;
        }

        public boolean preserveBoundaries() {
            return preserveBoundaries;
        }

        /** Names of the parts whose free vertices are placed at the optimum (a copy). */
        public String[] placedParts() {
            return placedParts.clone();
        }

        /** Whether collapses also pay for the master's points they leave off the new surface. */
        public boolean interiorError() {
            return interiorError;
        }

        /** Whether the result's vertices are fitted to the input's surface ({@link LevelFit}). */
        public boolean fitPositions() {
            return fitPositions;
        }

        public boolean swapEdges() {
            return swapEdges;
        }

        /** A copy. */
        public int[] lockedVertices() {
            return lockedVertices.clone();
        }

        public double contactTolerance() {
            return contactTolerance;
        }

        public boolean dropDegenerateTriangles() {
            return dropDegenerateTriangles;
        }

        /** Names of parts left out of the result (a copy). */
        public String[] dropParts() {
            return dropParts.clone();
        }

        /** Builds {@link Options}; values are checked by {@link #simplify}, not here. */
        public static final class Builder {
            private int targetTriangles = -1;
            private boolean morphAware = true;
            private boolean preserveBoundaries = true;
            private int[] lockedVertices = new int[0];
            private double contactTolerance = 1e-4;
            private boolean dropDegenerateTriangles;
            private String[] dropParts = new String[0];
            private String[] placedParts = new String[0];
            private boolean interiorError;
            private boolean fitPositions;
            private boolean swapEdges;
            private final List<String> weightedParts = new ArrayList<>();
            private final List<Double> partWeights = new ArrayList<>();

            private Builder() {}

            /**
             * Multiplies the error of a part's surface by {@code weight} (default 1 for every
             * part): above 1 the part keeps more of its triangles, below 1 fewer. The error is
             * geometric, so a small part (an eyeball) loses its triangles early although it is what
             * a viewer looks at; a weight is how a model says so. Must be finite and above 0.
             */
            public Builder partWeight(String part, double weight) {
                weightedParts.add(part);
                partWeights.add(weight);
                return this;
            }

            /** The triangle budget; the result is within 1 % of it when it can be reached. */
            public Builder targetTriangles(int n) {
                this.targetTriangles = n;
                return this;
            }

            /**
             * True (default): the error sums the neutral and every target pose. False: neutral
             * only, as a classic simplifier (the validity checks still look at every pose).
             */
            public Builder morphAware(boolean on) {
                this.morphAware = on;
                return this;
            }

            /**
             * True (default): open borders get Garland-Heckbert constraint planes so they keep
             * their shape. False: they still only collapse along themselves, but without the
             * penalty.
             */
            public Builder preserveBoundaries(boolean on) {
                this.preserveBoundaries = on;
                return this;
            }

            /**
             * Parts whose <em>free</em> vertices are placed at the optimum (none by default: every
             * collapse is a half-edge collapse). Where both ends of an edge are free (interior,
             * unlocked, unpartnered, moved by no target, so one position serves every pose, and
             * every triangle at them in these parts), the kept vertex goes to the quadric optimum
             * summed over the poses instead of staying at an endpoint, and its texture coordinate
             * is interpolated along the edge. Unknown names are errors.
             */
            public Builder optimalPlacement(String... parts) {
                this.placedParts = parts.clone();
                return this;
            }

            /**
             * Also count the error inside the new triangles (default off). The quadrics measure how
             * far the kept vertex lies from the planes it merged, not how far the new triangles lie
             * from the master: over a curved region a cheap vertex can still leave a chord far
             * inside the surface. With this on, each kept vertex keeps the master's vertices it
             * stands for, and a collapse also costs {@link #INTERIOR_WEIGHT} × its area × the error
             * poses × the largest squared distance of those points to the triangles the collapse
             * leaves around the kept vertex, in the neutral and (morph-aware) every pose that moves
             * one of them ({@link CollapseMemory}; memory-based simplification, after Lindstrom and
             * Turk). That distance is computed only when the candidate reaches the front of the
             * queue: the quadric cost is a lower bound, so the order is the one a queue of the full
             * costs would give, with one approximation: a raised cost stands until its vertex is
             * re-ranked, though a collapse two rings away can change the fan it was measured on.
             */
            public Builder interiorError(boolean on) {
                this.interiorError = on;
                return this;
            }

            /**
             * After the collapses, move the result's vertices toward the input's surface in every
             * pose (in the neutral only when {@link #morphAware} is off; the moves are checked in
             * every pose either way) ({@link LevelFit}: the connectivity, texture coordinates and
             * position deltas stay, the normals are recomputed; locked vertices, feature points,
             * closures and contacts do not move). Off by default.
             */
            public Builder fitPositions(boolean on) {
                this.fitPositions = on;
                return this;
            }

            /**
             * After the collapses (and after a {@linkplain #fitPositions fit}), swap the diagonals
             * of the result's quads where the other one follows the input's surface more closely in
             * every pose ({@link EdgeSwap}; in the neutral only when {@link #morphAware} is off):
             * vertices, texture coordinates, position deltas and each part's triangle count stay,
             * the normals are recomputed. Off by default.
             */
            public Builder swapEdges(boolean on) {
                this.swapEdges = on;
                return this;
            }

            /** Vertices never removed (in addition to feature point vertices). */
            public Builder lockedVertices(int[] vertices) {
                this.lockedVertices = vertices.clone();
                return this;
            }

            public Builder lockedVertices(Collection<Integer> vertices) {
                int[] v = new int[vertices.size()];
                int k = 0;
                for (Integer i : vertices) {
                    v[k++] = i;
                }
                this.lockedVertices = v;
                return this;
            }

            /**
             * Two vertices closer than this fraction of the bounding diagonal in some pose (but
             * apart in another) are treated as meeting there and kept in pairs. Default 1e-4.
             */
            public Builder contactTolerance(double relative) {
                this.contactTolerance = relative;
                return this;
            }

            /**
             * False (default): a degenerate input triangle is an error. True: such triangles
             * (repeated index or zero area in the neutral, e.g. the pole quads of a UV sphere) are
             * dropped first and counted in {@link Result#note()}.
             */
            public Builder dropDegenerateTriangles(boolean on) {
                this.dropDegenerateTriangles = on;
                return this;
            }

            /**
             * Parts to leave out entirely (none by default): the last resort of a level too small
             * for every part to keep a closed shape (a tongue needs 4 triangles and more). Their
             * triangles go, the part disappears from the result's part list; feature points on them
             * stay as vertices without triangles, so they still move with the targets.
             */
            public Builder dropParts(String... names) {
                this.dropParts = names.clone();
                return this;
            }

            public Options build() {
                return new Options(this);
            }
        }
    }

    /** The reduced model and how it relates to the input. Immutable. */
    public static final class Result {
        private final MorphMesh mesh;
        private final int[] vertexMap;
        private final int targetTriangles;
        private final boolean reachedTarget;
        private final int lockedVertexCount;
        private final int nonManifoldEdgeCount;
        private final double largestCollapseError;
        private final String note;
        private final boolean[] locked; // per new vertex: locked or partnered, so a fit keeps it

        Result(
                MorphMesh mesh,
                boolean[] locked,
                int[] vertexMap,
                int targetTriangles,
                boolean reachedTarget,
                int lockedVertexCount,
                int nonManifoldEdgeCount,
                double largestCollapseError,
                String note) {
            this.mesh = mesh;
            this.locked = locked;
            this.vertexMap = vertexMap;
            this.targetTriangles = targetTriangles;
            this.reachedTarget = reachedTarget;
            this.lockedVertexCount = lockedVertexCount;
            this.nonManifoldEdgeCount = nonManifoldEdgeCount;
            this.largestCollapseError = largestCollapseError;
            this.note = note;
        }

        public MorphMesh mesh() {
            return mesh;
        }

        /**
         * This result with its mesh fitted to {@code input}'s surface ({@link LevelFit}) in every
         * pose ({@code morphAware}) or in the neutral only, the vertices the simplifier locked (and
         * those in {@code alsoFixed}, new indices) staying where they are. {@code input} is the
         * model this result was simplified from.
         */
        public Result fit(MorphMesh input, boolean morphAware, int... alsoFixed) {
            boolean[] fixed = Arrays.copyOf(locked, mesh.base().vertexCount());
            for (int v : alsoFixed) {
                fixed[v] = true;
            }
            return with(LevelFit.fit(input, mesh, fixed, origins(), morphAware));
        }

        /**
         * This result with its quads' diagonals swapped toward {@code input}'s surface ({@link
         * EdgeSwap}), judged in every pose ({@code morphAware}) or in the neutral only. {@code
         * input} is the model this result was simplified from.
         */
        public Result swap(MorphMesh input, boolean morphAware) {
            return with(EdgeSwap.swap(input, mesh, morphAware, origins()));
        }

        /** Per new vertex, the first old vertex that maps to it (-1 for none). */
        private int[] origins() {
            int[] origin = new int[mesh.base().vertexCount()];
            Arrays.fill(origin, -1);
            for (int old = 0; old < vertexMap.length; old++) {
                if (vertexMap[old] >= 0 && origin[vertexMap[old]] < 0) {
                    origin[vertexMap[old]] = old;
                }
            }
            return origin;
        }

        private Result with(MorphMesh changed) {
            return new Result(
                    changed,
                    locked,
                    vertexMap,
                    targetTriangles,
                    reachedTarget,
                    lockedVertexCount,
                    nonManifoldEdgeCount,
                    largestCollapseError,
                    note);
        }

        /** Old vertex index to new vertex index, or -1 where the vertex was removed. A copy. */
        public int[] vertexMap() {
            return vertexMap.clone();
        }

        public int triangleCount() {
            return mesh.base().triangleCount();
        }

        public int targetTriangles() {
            return targetTriangles;
        }

        /**
         * Whether the count is within 1 % of the target. False is the documented best effort: the
         * locks, borders and fold checks left no further collapse, and {@link #note()} says so.
         */
        public boolean reachedTarget() {
            return reachedTarget;
        }

        /** Position vertices that could never be removed (locks of every kind). */
        public int lockedVertexCount() {
            return lockedVertexCount;
        }

        /** Edges with more than two triangles in the input (their ends were locked). */
        public int nonManifoldEdgeCount() {
            return nonManifoldEdgeCount;
        }

        /**
         * The largest accepted collapse error, as a distance: the square root of the summed quadric
         * error divided by the area it covers and the number of poses counted (model units).
         */
        public double largestCollapseError() {
            return largestCollapseError;
        }

        /** One line on how the run ended. */
        public String note() {
            return note;
        }
    }

    /**
     * Simplifies {@code mesh} to about {@code options.targetTriangles()} triangles. A target at or
     * above the input's count returns the input unchanged.
     *
     * @throws InvalidInputException for unusable input or options (one line, names the part/field)
     */
    public static Result simplify(MorphMesh mesh, Options options) {
        Objects.requireNonNull(mesh, "mesh");
        Objects.requireNonNull(options, "options");
        int degenerate = checkPreconditions(mesh, options);
        Mesh base = mesh.base();
        if (base.triangleCount() <= options.targetTriangles
                && degenerate == 0
                && options.dropParts.length == 0) {
            int[] identity = new int[base.vertexCount()];
            for (int i = 0; i < identity.length; i++) {
                identity[i] = i;
            }
            return new Result(
                    mesh,
                    new boolean[base.vertexCount()],
                    identity,
                    options.targetTriangles,
                    true,
                    0,
                    0,
                    0,
                    "input has " + base.triangleCount() + " triangles, at or below the target");
        }
        // The stages, in pipeline order: each takes what it reads and returns what it makes.
        // Only collapseEdges changes its inputs (the connectivity, the quadrics and the queue);
        // weldTexturePoles rewrites corners and findContacts or-s its locks into contactLocks.
        List<MorphTarget> targets = mesh.targets();
        int errorPoses = options.morphAware ? 1 + targets.size() : 1;
        double diag = Math.max(base.boundsDiagonal(), 1e-30);
        int tolerance = (int) Math.floor(options.targetTriangles * 0.01);
        PosePositions positions = loadPoses(base, targets);
        Connectivity connectivity = buildAdjacency(positions, base, options.dropParts, diag);
        float[] texCoords = weldTexturePoles(connectivity, base);
        if (texCoords == null && options.placedParts.length > 0) {
            texCoords = base.texCoordsView().clone(); // placed vertices get new coordinates
        }
        InputNormals normals = sumInputNormals(positions, connectivity, base, targets);
        int[] contactLocks = new int[base.vertexCount()];
        int[] partner =
                findContacts(
                        positions,
                        connectivity.livePositionVertices(),
                        options.contactTolerance * diag,
                        contactLocks);
        VertexKinds kinds =
                classifyVertices(
                        connectivity,
                        options.lockedVertices,
                        mesh.featurePoints().values(),
                        contactLocks,
                        partner);
        if (options.placedParts.length > 0) {
            boolean[] placedPart = new boolean[base.parts().size()];
            for (int i = 0; i < placedPart.length; i++) {
                placedPart[i] =
                        Arrays.asList(options.placedParts).contains(base.parts().get(i).name());
            }
            kinds.free = freeVertices(connectivity, kinds, targets, placedPart);
        }
        PoseQuadrics quadrics =
                computePoseQuadrics(
                        positions,
                        errorPoses,
                        connectivity,
                        partWeights(base, options),
                        options.preserveBoundaries);
        CollapseMemory memory =
                options.interiorError ? new CollapseMemory(connectivity, positions) : null;
        CollapseQueue queue = rankEdgeCollapses(connectivity, kinds, quadrics, positions);
        Collapses collapses =
                collapseEdges(
                        connectivity,
                        kinds,
                        quadrics,
                        positions,
                        normals,
                        diag,
                        queue,
                        options.targetTriangles,
                        tolerance,
                        texCoords,
                        memory);
        String note = note(connectivity, base, options.targetTriangles, tolerance, collapses.count);
        Compaction kept =
                compactMesh(connectivity, mesh.featurePoints().values(), options.lockedVertices);
        MorphMesh reduced =
                rebuildTargets(
                        mesh,
                        positions,
                        kept,
                        texCoords,
                        connectivity.wedgeNext,
                        connectivity.droppedPart);
        int triangles = reduced.base().triangleCount();
        Result result =
                new Result(
                        reduced,
                        keptLocks(connectivity, kinds, kept.oldOfNew),
                        kept.newIndex,
                        options.targetTriangles,
                        Math.abs(triangles - options.targetTriangles) <= tolerance,
                        lockedCount(connectivity, kinds),
                        kinds.nonManifoldEdges,
                        collapses.largestError,
                        note);
        if (options.fitPositions) {
            result = result.fit(mesh, options.morphAware);
        }
        return options.swapEdges ? result.swap(mesh, options.morphAware) : result;
    }

    /**
     * Refuses what the algorithm cannot use, before any work. Returns the number of degenerate
     * triangles (only non-zero when they are to be dropped).
     */
    private static int checkPreconditions(MorphMesh mesh, Options options) {
        final String src = "simplify";
        if (options.targetTriangles <= 0) {
            throw InvalidInputException.inField(
                    src,
                    "targetTriangles",
                    options.targetTriangles == -1
                            ? "not set; expected a positive triangle count"
                            : "expected a positive triangle count, was " + options.targetTriangles);
        }
        if (!(options.contactTolerance >= 0 && options.contactTolerance < 0.1)) {
            throw InvalidInputException.inField(
                    src,
                    "contactTolerance",
                    "expected 0 <= tolerance < 0.1, was " + options.contactTolerance);
        }
        Mesh base = mesh.base();
        int dropping = 0;
        for (String name : options.dropParts) {
            int found = -1;
            for (int i = 0; i < base.parts().size(); i++) {
                if (base.parts().get(i).name().equals(name)) {
                    found = i;
                }
            }
            if (found < 0) {
                throw InvalidInputException.inField(
                        src, "dropParts", "the mesh has no part named '" + name + "'");
            }
            dropping += base.parts().get(found).triangleCount();
        }
        if (dropping >= base.triangleCount()) {
            throw InvalidInputException.inField(
                    src, "dropParts", "would drop every triangle of the mesh");
        }
        for (String name : options.placedParts) {
            boolean found = false;
            for (MeshPart part : base.parts()) {
                found |= part.name().equals(name);
            }
            if (!found) {
                throw InvalidInputException.inField(
                        src, "optimalPlacement", "the mesh has no part named '" + name + "'");
            }
        }
        for (int i = 0; i < options.weightedParts.length; i++) {
            boolean found = false;
            for (MeshPart part : base.parts()) {
                found |= part.name().equals(options.weightedParts[i]);
            }
            if (!found) {
                throw InvalidInputException.inField(
                        src,
                        "partWeight",
                        "the mesh has no part named '" + options.weightedParts[i] + "'");
            }
            double w = options.partWeights[i];
            if (!(w > 0 && w < 1e6)) {
                throw InvalidInputException.inField(
                        src,
                        "partWeight",
                        "expected a weight above 0 and below 1e6 for part "
                                + options.weightedParts[i]
                                + ", was "
                                + w);
            }
        }
        int n = base.vertexCount();
        long poses = 1L + mesh.targets().size();
        if (n * poses > MAX_VERTEX_POSES) {
            throw InvalidInputException.of(
                    src,
                    n
                            + " vertices x "
                            + poses
                            + " poses is more than the "
                            + MAX_VERTEX_POSES
                            + " the simplifier accepts");
        }
        for (int v : options.lockedVertices) {
            if (v < 0 || v >= n) {
                throw InvalidInputException.inField(
                        src, "lockedVertices", "vertex " + v + " outside 0.." + (n - 1));
            }
        }
        float[] p = base.positionsView();
        for (int i = 0; i < p.length; i++) {
            if (!Float.isFinite(p[i])) {
                throw InvalidInputException.inField(
                        src, "positions", "vertex " + i / 3 + " has a non-finite coordinate");
            }
        }
        for (MorphTarget t : mesh.targets()) {
            int[] tv = t.verticesView();
            float[] d = t.positionDeltasView();
            if (d.length != tv.length * 3 || t.normalDeltasView().length != tv.length * 3) {
                throw InvalidInputException.inField(
                        src, "target " + t.name(), "delta arrays disagree with its vertices");
            }
            for (int i = 0; i < tv.length; i++) {
                if (tv[i] < 0 || tv[i] >= n) {
                    throw InvalidInputException.inField(
                            src,
                            "target " + t.name(),
                            "vertex " + tv[i] + " outside 0.." + (n - 1));
                }
                for (int k = 0; k < 3; k++) {
                    if (!Float.isFinite(d[i * 3 + k])) {
                        throw InvalidInputException.inField(
                                src,
                                "target " + t.name(),
                                "vertex " + tv[i] + " has a non-finite delta");
                    }
                }
            }
        }
        int degenerate = 0;
        double diag = Math.max(base.boundsDiagonal(), 1e-30);
        for (MeshPart part : base.parts()) {
            for (int t = 0; t < part.triangleCount(); t++) {
                int a = part.index(3 * t);
                int b = part.index(3 * t + 1);
                int c = part.index(3 * t + 2);
                if (a < 0 || a >= n || b < 0 || b >= n || c < 0 || c >= n) {
                    throw InvalidInputException.inField(
                            src,
                            "part " + part.name(),
                            "triangle " + t + " has an index outside 0.." + (n - 1));
                }
                if (isDegenerate(p, a, b, c, diag)) {
                    if (options.dropDegenerateTriangles) {
                        degenerate++;
                        continue;
                    }
                    throw InvalidInputException.inField(
                            src,
                            "part " + part.name(),
                            "triangle "
                                    + t
                                    + " ("
                                    + a
                                    + ", "
                                    + b
                                    + ", "
                                    + c
                                    + ") is degenerate (zero area); remove it or set"
                                    + " dropDegenerateTriangles");
                }
            }
        }
        return degenerate;
    }

    /** A repeated index or less area than {@link #DEGENERATE_AREA} × diagonal² in the neutral. */
    private static boolean isDegenerate(float[] p, int a, int b, int c, double diag) {
        return a == b
                || b == c
                || a == c
                || !(crossLength(p, a, b, c) > 2 * DEGENERATE_AREA * diag * diag);
    }

    private static double crossLength(float[] p, int a, int b, int c) {
        double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1];
        double uz = p[3 * b + 2] - p[3 * a + 2];
        double vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1];
        double vz = p[3 * c + 2] - p[3 * a + 2];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        return Math.sqrt(nx * nx + ny * ny + nz * nz);
    }

    /**
     * Per pose, the input surface's normals at each vertex: {@link #summed}, the sum of the
     * area-weighted normals of each position vertex's input triangles, {@code (rep * poses + pose)
     * * 3} (from the positions and winding, not from the stored normals, which a file may lack or
     * have inverted); and {@link #stored}, the input's own normals of every vertex index and pose
     * where they agree with the summed ones (0 where they do not), {@code (vertex * poses + pose) *
     * 3}. And {@link #moved}: by position vertex, {@link PosePositions#words} longs, bit p set
     * where its position, its summed normal or the stored normal of any of its vertex indices in
     * pose p differs from the neutral's, bit for bit (never for pose 0): in a pose where none of a
     * triangle's corners has it set, the fold checks find what they find in the neutral. Made by
     * {@link #sumInputNormals}; read only after that.
     */
    static final class InputNormals {
        final float[] summed;
        final float[] stored;
        final long[] moved;

        InputNormals(float[] summed, float[] stored, long[] moved) {
            this.summed = summed;
            this.stored = stored;
            this.moved = moved;
        }
    }

    /**
     * What {@link #findContacts} and {@link #classifyVertices} found for each position vertex:
     * {@link #lock}, why it may never be removed (LOCK_ bits; 0: free), and {@link #partner}, the
     * vertex it closes onto (-1: none). Read only after classification. The other kinds (interior,
     * or on a seam, part border or open border) are derived from the live ring whenever a vertex is
     * ranked or checked, so they follow the collapses.
     */
    static final class VertexKinds {
        final int[] lock;
        final int[] partner;
        final int nonManifoldEdges;

        /**
         * By position vertex: may be placed freely ({@link #freeVertices}); null when every
         * collapse is a half-edge collapse (the default).
         */
        boolean[] free;

        /**
         * With {@link #free}: whether a free vertex's live ring is interior now (no feature edge),
         * kept up to date by {@link #collapseEdges} for the kept vertex and its ring.
         */
        boolean[] interior;

        VertexKinds(int[] lock, int[] partner, int nonManifoldEdges) {
            this.lock = lock;
            this.partner = partner;
            this.nonManifoldEdges = nonManifoldEdges;
        }
    }

    /**
     * The collapse stages' scratch: three rings and the candidate buffers. Whatever takes it
     * overwrites it; it carries nothing from one call to the next.
     */
    static final class Scratch {
        final VertexRing u = new VertexRing();
        final VertexRing v = new VertexRing();
        final VertexRing w = new VertexRing();
        int[] candidateTo = new int[16];
        double[] candidateCost = new double[16];
        final double[] at = new double[3];
    }

    /** How {@link #collapseEdges} ended: the collapses it made and the largest error among them. */
    static final class Collapses {
        int count;
        double largestError;
    }

    /** The vertices and triangles that survive, renumbered ({@link #compactMesh}). */
    static final class Compaction {
        final int[] newIndex; // old vertex index to new, -1 where removed
        final int[] oldOfNew;
        final int[][] newParts; // per input part, the new vertex indices of its triangles

        Compaction(int[] newIndex, int[] oldOfNew, int[][] newParts) {
            this.newIndex = newIndex;
            this.oldOfNew = oldOfNew;
            this.newParts = newParts;
        }
    }

    /**
     * Dense positions of every pose, summed in float as a blender does (base + delta): {@code
     * (vertex * poses + pose) * 3}, pose 0 the neutral, pose t + 1 target t.
     */
    static PosePositions loadPoses(Mesh base, List<MorphTarget> targets) {
        float[] p = base.positionsView();
        int nv = base.vertexCount(), poses = 1 + targets.size();
        double[] pos = new double[poses * nv * 3];
        // Every pose starts as the neutral; each target then writes its listed vertices.
        for (int i = 0; i < nv; i++) {
            for (int q = 0; q < poses; q++) {
                for (int k = 0; k < 3; k++) {
                    pos[(i * poses + q) * 3 + k] = p[i * 3 + k];
                }
            }
        }
        for (int t = 0; t < targets.size(); t++) {
            MorphTarget target = targets.get(t);
            int[] tv = target.verticesView();
            float[] d = target.positionDeltasView();
            for (int i = 0; i < tv.length; i++) {
                for (int k = 0; k < 3; k++) {
                    float sum = p[tv[i] * 3 + k] + d[i * 3 + k];
                    pos[(tv[i] * poses + t + 1) * 3 + k] = sum;
                }
            }
        }
        return new PosePositions(pos, poses);
    }

    /**
     * Groups vertex indices that share a position in every pose (UV seams, part borders with
     * duplicated vertices) and builds the triangle lists per position vertex. Triangles of the
     * {@code dropParts} and degenerate ones (left only with dropDegenerateTriangles, else refused)
     * are listed but not alive.
     */
    static Connectivity buildAdjacency(
            PosePositions positions, Mesh base, String[] dropParts, double diag) {
        int nv = base.vertexCount(), poses = positions.count;
        double[] pos = positions.xyz;
        Integer[] order = new Integer[nv];
        for (int i = 0; i < nv; i++) {
            order[i] = i;
        }
        Arrays.sort(
                order,
                (a, b) -> {
                    for (int p = 0; p < poses; p++) {
                        for (int k = 0; k < 3; k++) {
                            double x = pos[(a * poses + p) * 3 + k];
                            double y = pos[(b * poses + p) * 3 + k];
                            if (x < y) {
                                return -1;
                            }
                            if (x > y) {
                                return 1;
                            }
                        }
                    }
                    return Integer.compare(a, b);
                });
        int[] rep = new int[nv];
        int[] wedgeNext = new int[nv];
        int start = 0;
        while (start < nv) {
            int end = start + 1;
            while (end < nv && samePosition(positions, order[start], order[end])) {
                end++;
            }
            int r = order[start]; // smallest index: ties were broken by index
            for (int k = start; k < end; k++) {
                rep[order[k]] = r;
                wedgeNext[order[k]] = order[k + 1 < end ? k + 1 : start];
            }
            start = end;
        }

        List<MeshPart> parts = base.parts();
        int[] partStart = new int[parts.size() + 1];
        int nt = 0;
        for (int i = 0; i < parts.size(); i++) {
            partStart[i] = nt;
            nt += parts.get(i).triangleCount();
        }
        partStart[parts.size()] = nt;
        int[] tri = new int[nt * 3];
        int[] triPart = new int[nt];
        boolean[] triAlive = new boolean[nt];
        boolean[] droppedPart = new boolean[parts.size()];
        int degenerate = 0, droppedPartTriangles = 0;
        int t = 0;
        for (int pi = 0; pi < parts.size(); pi++) {
            MeshPart part = parts.get(pi);
            droppedPart[pi] = Arrays.asList(dropParts).contains(part.name());
            for (int k = 0; k < part.triangleCount(); k++, t++) {
                for (int c = 0; c < 3; c++) {
                    tri[3 * t + c] = part.index(3 * k + c);
                }
                triPart[t] = pi;
                triAlive[t] =
                        !isDegenerate(
                                base.positionsView(),
                                tri[3 * t],
                                tri[3 * t + 1],
                                tri[3 * t + 2],
                                diag);
                if (droppedPart[pi]) {
                    triAlive[t] = false;
                    droppedPartTriangles++;
                } else if (!triAlive[t]) {
                    degenerate++;
                }
            }
        }
        return new Connectivity(
                tri,
                triPart,
                triAlive,
                partStart,
                droppedPart,
                degenerate,
                droppedPartTriangles,
                rep,
                wedgeNext);
    }

    private static boolean samePosition(PosePositions positions, int a, int b) {
        double[] pos = positions.xyz;
        int poses = positions.count;
        for (int p = 0; p < poses; p++) {
            for (int k = 0; k < 3; k++) {
                if (pos[(a * poses + p) * 3 + k] != pos[(b * poses + p) * 3 + k]) {
                    return false;
                }
            }
        }
        return true;
    }

    /**
     * Welds the wedges of texture-map poles into one. A UV sphere (or any polar or cylindrical map)
     * has, at each pole, one vertex index per triangle of the pole fan: same position in every
     * pose, same normal, the same v and a different u each. Left as they are, every edge of the fan
     * is a seam, the pole and its whole first ring are corners, and a 952- triangle eyeball cannot
     * go below about 110 triangles. The texture does not depend on u at a pole (that is what makes
     * it a pole), so the fan's wedges become one vertex with the mean u; the pole and its ring are
     * then ordinary vertices. Conditions: at least three wedges, all in one part, identical normals
     * and one texture coordinate equal in all (within 1e-6). A corner where charts with different
     * texture content meet fails the last test and stays a corner.
     *
     * @param mesh read, and written: the corners of a welded pole take the kept wedge (a wedge of
     *     the same position vertex, so the triangle lists do not change)
     * @return the texture coordinates with the poles' mean u, or null when nothing was welded
     */
    static float[] weldTexturePoles(Connectivity mesh, Mesh base) {
        int nv = mesh.vertexCount, nt = mesh.triAlive.length;
        int[] tri = mesh.tri, triPart = mesh.triPart, rep = mesh.rep, wedgeNext = mesh.wedgeNext;
        float[] uv = base.texCoordsView();
        float[] nrm = base.normalsView();
        int[] partOfVertex = new int[nv];
        Arrays.fill(partOfVertex, -1);
        for (int t = 0; t < nt; t++) {
            for (int c = 0; c < 3; c++) {
                int v = tri[3 * t + c];
                partOfVertex[v] =
                        partOfVertex[v] == -1 || partOfVertex[v] == triPart[t] ? triPart[t] : -2;
            }
        }
        int[] target = null;
        float[] texCoords = null;
        for (int r = 0; r < nv; r++) {
            if (rep[r] != r || wedgeNext[r] == r) {
                continue;
            }
            int count = 0;
            boolean ok = true;
            boolean sameU = true, sameV = true;
            int ref = -1;
            int part = -1;
            for (int w = r, first = 1; first == 1 || w != r; w = wedgeNext[w], first = 0) {
                if (partOfVertex[w] == -1) {
                    continue; // an index no triangle uses (the closing column of a grid)
                }
                part = part == -1 ? partOfVertex[w] : part;
                count++;
                if (partOfVertex[w] != part || part < 0) {
                    ok = false;
                    break;
                }
                for (int k = 0; k < 3; k++) {
                    if (ref >= 0 && nrm[3 * w + k] != nrm[3 * ref + k]) {
                        ok = false;
                    }
                }
                if (ref < 0) {
                    ref = w;
                }
                sameU &= Math.abs(uv[2 * w] - uv[2 * ref]) <= 1e-6;
                sameV &= Math.abs(uv[2 * w + 1] - uv[2 * ref + 1]) <= 1e-6;
            }
            if (!ok || count < 3 || !(sameU || sameV)) {
                continue;
            }
            if (target == null) {
                target = new int[nv];
                Arrays.fill(target, -1);
                texCoords = uv.clone();
            }
            double sum = 0;
            int free = sameV ? 0 : 1; // the coordinate that varies around the pole
            int keep = -1;
            for (int w = r, first = 1; first == 1 || w != r; w = wedgeNext[w], first = 0) {
                if (partOfVertex[w] == -1) {
                    continue;
                }
                keep = keep == -1 ? w : Math.min(keep, w);
                sum += uv[2 * w + free];
            }
            for (int w = r, first = 1; first == 1 || w != r; w = wedgeNext[w], first = 0) {
                if (partOfVertex[w] != -1) {
                    target[w] = keep;
                }
            }
            texCoords[2 * keep + free] = (float) (sum / count);
        }
        if (target == null) {
            return null;
        }
        for (int i = 0; i < tri.length; i++) {
            if (target[tri[i]] >= 0) {
                tri[i] = target[tri[i]];
            }
        }
        return texCoords;
    }

    /**
     * Per pose, each position vertex's sum of the area-weighted normals of its input triangles: the
     * input surface's orientation there, from its positions and winding (not from its stored
     * normals, which a file may lack or have inverted); the stored normals of every pose where they
     * agree with it (0 where they do not); and the poses that change any of them or the position
     * ({@link InputNormals#moved}). A triangle's normal in a pose that moves none of its corners is
     * its neutral one, computed once; the sums are the same.
     *
     * @param positions every pose's positions ({@link #loadPoses})
     * @param mesh read only: the input triangles ({@code tri}), which of them count ({@code
     *     triAlive}) and each vertex index's position vertex ({@code rep})
     */
    static InputNormals sumInputNormals(
            PosePositions positions, Connectivity mesh, Mesh base, List<MorphTarget> targets) {
        int[] tri = mesh.tri, rep = mesh.rep;
        boolean[] triAlive = mesh.triAlive;
        int nv = base.vertexCount(), poses = positions.count, nt = triAlive.length;
        float[] inputNormal = new float[poses * nv * 3];
        // A position vertex whose triangles' corners a pose does not move sums the same floats
        // in the same order as in the neutral: only the other poses are summed, and those take
        // a copy of the neutral's sum.
        int words = positions.words;
        long[] own = new long[nv * words];
        for (int t = 0; t < nt; t++) {
            if (!triAlive[t]) {
                continue;
            }
            for (int w = 0; w < words; w++) {
                long m = positions.moved[tri[3 * t] * words + w];
                m |= positions.moved[tri[3 * t + 1] * words + w];
                m |= positions.moved[tri[3 * t + 2] * words + w];
                for (int c = 0; c < 3; c++) {
                    own[rep[tri[3 * t + c]] * words + w] |= m;
                }
            }
        }
        double[] n = new double[3], neutral = new double[3];
        for (int t = 0; t < nt; t++) {
            if (!triAlive[t]) {
                continue;
            }
            int a = tri[3 * t], b = tri[3 * t + 1], c0 = tri[3 * t + 2];
            int w = 0;
            long m = 1L | own[rep[a] * words] | own[rep[b] * words] | own[rep[c0] * words];
            // A pose that moves none of the corners has the neutral's normal: computed once. (A
            // degenerate triangle adds zeros whatever n holds: a float sum that starts at +0 is
            // never -0, so their sign changes nothing.)
            double len0 = 0;
            while (true) {
                if (m == 0) {
                    if (++w == words) {
                        break;
                    }
                    m =
                            own[rep[a] * words + w]
                                    | own[rep[b] * words + w]
                                    | own[rep[c0] * words + w];
                    continue;
                }
                int p = (w << 6) + Long.numberOfTrailingZeros(m);
                m &= m - 1;
                double len;
                if (p == 0 || positions.moves(p, a, b, c0)) {
                    len = positions.normal(p, a, b, c0, n);
                    if (p == 0) {
                        len0 = len;
                        System.arraycopy(n, 0, neutral, 0, 3);
                    }
                } else {
                    len = len0;
                    System.arraycopy(neutral, 0, n, 0, 3);
                }
                for (int c = 0; c < 3; c++) {
                    int r = rep[tri[3 * t + c]];
                    if (p == 0 || (own[r * words + (p >>> 6)] & (1L << p)) != 0) {
                        int o = (r * poses + p) * 3;
                        for (int k = 0; k < 3; k++) {
                            inputNormal[o + k] += (float) (n[k] * len);
                        }
                    }
                }
            }
        }
        for (int r = 0; r < nv; r++) {
            if (rep[r] != r) {
                continue;
            }
            for (int p = 1; p < poses; p++) {
                if ((own[r * words + (p >>> 6)] & (1L << p)) == 0) {
                    System.arraycopy(
                            inputNormal, r * poses * 3, inputNormal, (r * poses + p) * 3, 3);
                }
            }
        }
        // The stored normals, per pose, where they agree with the winding (a file's normals
        // may be missing or inverted: those vertices are judged by the winding alone).
        float[] n0 = base.normalsView();
        float[] storedNormal = new float[poses * nv * 3];
        for (int i = 0; i < nv; i++) {
            for (int p = 0; p < poses; p++) {
                for (int k = 0; k < 3; k++) {
                    storedNormal[(i * poses + p) * 3 + k] = n0[i * 3 + k];
                }
            }
        }
        for (int t = 0; t < targets.size(); t++) {
            int[] tv = targets.get(t).verticesView();
            float[] nd = targets.get(t).normalDeltasView();
            for (int i = 0; i < tv.length; i++) {
                for (int k = 0; k < 3; k++) {
                    storedNormal[(tv[i] * poses + t + 1) * 3 + k] += nd[i * 3 + k];
                }
            }
        }
        long[] moved = new long[nv * words];
        for (int i = 0; i < nv; i++) {
            int r = rep[i];
            for (int p = 0; p < poses; p++) {
                int o = (i * poses + p) * 3, g = (r * poses + p) * 3;
                double dot = 0;
                for (int k = 0; k < 3; k++) {
                    dot += storedNormal[o + k] * inputNormal[g + k];
                }
                if (!(dot > 0)) {
                    storedNormal[o] = storedNormal[o + 1] = storedNormal[o + 2] = 0;
                }
            }
            for (int w = 0; w < words; w++) {
                moved[r * words + w] |= positions.moved[i * words + w];
            }
            for (int p = 1; p < poses; p++) {
                if (differs(storedNormal, i, p, poses)
                        || (r == i && differs(inputNormal, i, p, poses))) {
                    moved[r * words + (p >>> 6)] |= 1L << p;
                }
            }
        }
        return new InputNormals(inputNormal, storedNormal, moved);
    }

    /** Whether vertex i's three floats at {@code (i * poses + p) * 3} differ from pose 0's. */
    private static boolean differs(float[] perPose, int i, int p, int poses) {
        int o = (i * poses + p) * 3, o0 = i * poses * 3;
        for (int k = 0; k < 3; k++) {
            if (Float.floatToRawIntBits(perPose[o + k])
                    != Float.floatToRawIntBits(perPose[o0 + k])) {
                return true;
            }
        }
        return false;
    }

    /**
     * Finds vertex pairs that meet in some pose but are distinct position vertices (closures). A
     * sweep along a skewed axis per pose; pairs with more than one partner are locked.
     *
     * @param positions every pose's positions ({@link #loadPoses})
     * @param list the position vertices to pair (ascending)
     * @param tol the contact distance, model units (0 or less: no contacts)
     * @param lock per vertex index, read and written: {@code LOCK_CONTACT} is or-ed into the
     *     vertices of a contact group
     * @return each vertex's partner, -1 for none
     */
    static int[] findContacts(PosePositions positions, int[] list, double tol, int[] lock) {
        double[] pos = positions.xyz;
        int poses = positions.count;
        int nv = lock.length;
        int[] partner = new int[nv];
        Arrays.fill(partner, -1);
        if (tol <= 0) {
            return partner;
        }
        int reps = list.length;
        long[] pairs = new long[16];
        int pairCount = 0;
        double[] key = new double[reps];
        int[] order = new int[reps];
        int[] sortScratch = new int[reps];
        double tol2 = tol * tol;
        // Pairs recorded per vertex, capped: a pose that squeezes many vertices onto one point
        // would otherwise cost k² pairs; a vertex at the cap has several partners anyway.
        final int cap = 4;
        int[] recorded = new int[nv];
        int[] known = new int[nv * cap];
        boolean[] overflow = new boolean[nv];
        // A pose keeps the neutral's key and, among themselves, the neutral's order for the
        // vertices it does not move: only the moved ones are sorted, then merged in, which makes
        // the order a full sort by (key, index) makes. A pair of two unmoved vertices was met in
        // the neutral at the same distance and in the same order, and meeting it again changes
        // nothing (it is known, or one of the two overflowed, or it is too far): such pairs are
        // skipped, the others met in the same order as before.
        int[] neutralOrder = new int[reps];
        double[] neutralKey = new double[reps];
        boolean[] still = new boolean[reps];
        int[] moved = new int[reps];
        int[] nextMoved = new int[reps];
        // The pose's positions by list entry, side by side (the sweep reads them in key order).
        double[] at = new double[reps * 3], neutralAt = new double[reps * 3];
        for (int k = 0; k < reps; k++) {
            System.arraycopy(pos, list[k] * poses * 3, neutralAt, k * 3, 3);
        }
        System.arraycopy(neutralAt, 0, at, 0, reps * 3);
        for (int p = 0; p < poses; p++) {
            int m = 0;
            if (p == 0) {
                for (int k = 0; k < reps; k++) {
                    int o = k * 3;
                    key[k] = at[o] + 0.71 * at[o + 1] + 0.37 * at[o + 2];
                    order[k] = k;
                }
                sortByKey(order, sortScratch, key, 0, reps);
                System.arraycopy(order, 0, neutralOrder, 0, reps);
                System.arraycopy(key, 0, neutralKey, 0, reps);
            } else {
                for (int k = 0; k < reps; k++) {
                    int v = list[k];
                    still[k] = !positions.moves(v, p);
                    if (still[k]) {
                        key[k] = neutralKey[k];
                    } else {
                        int o = k * 3;
                        System.arraycopy(pos, (v * poses + p) * 3, at, o, 3);
                        key[k] = at[o] + 0.71 * at[o + 1] + 0.37 * at[o + 2];
                        moved[m++] = k;
                    }
                }
                sortByKey(moved, sortScratch, key, 0, m);
                mergeByKey(neutralOrder, still, moved, m, key, order);
            }
            // After an unmoved vertex only the moved ones count: nextMoved jumps to them.
            if (p > 0) {
                int next = reps;
                for (int a = reps - 1; a >= 0; a--) {
                    nextMoved[a] = next;
                    if (!still[order[a]]) {
                        next = a;
                    }
                }
            }
            double reach = tol * 2.08;
            for (int a = 0; a < reps; a++) {
                int ia = order[a];
                int va = list[ia];
                boolean stillA = p > 0 && still[ia];
                for (int b = stillA ? nextMoved[a] : a + 1;
                        b < reps && key[order[b]] - key[ia] <= reach && !overflow[va];
                        b = stillA ? nextMoved[b] : b + 1) {
                    int ib = order[b];
                    int vb = list[ib];
                    double dx = at[ia * 3] - at[ib * 3];
                    double dy = at[ia * 3 + 1] - at[ib * 3 + 1];
                    double dz = at[ia * 3 + 2] - at[ib * 3 + 2];
                    if (dx * dx + dy * dy + dz * dz <= tol2) {
                        if (isKnown(known, recorded, va, vb, cap)) {
                            continue;
                        }
                        if (recorded[va] == cap || recorded[vb] == cap) {
                            overflow[va] = true;
                            overflow[vb] = true;
                            continue;
                        }
                        known[va * cap + recorded[va]++] = vb;
                        known[vb * cap + recorded[vb]++] = va;
                        if (pairCount == pairs.length) {
                            pairs = Arrays.copyOf(pairs, pairCount * 2);
                        }
                        int lo = Math.min(va, vb), hi = Math.max(va, vb);
                        pairs[pairCount++] = ((long) lo << 32) | hi;
                    }
                }
            }
            for (int j = 0; j < m; j++) {
                System.arraycopy(neutralAt, moved[j] * 3, at, moved[j] * 3, 3);
            }
        }
        Arrays.sort(pairs, 0, pairCount);
        for (int v = 0; v < nv; v++) {
            if (overflow[v]) {
                lock[v] |= LOCK_CONTACT;
            }
        }
        int[] partnerCount = new int[nv];
        long prev = -1;
        for (int k = 0; k < pairCount; k++) {
            if (pairs[k] == prev) {
                continue;
            }
            prev = pairs[k];
            int a = (int) (pairs[k] >>> 32), b = (int) pairs[k];
            partnerCount[a]++;
            partnerCount[b]++;
            partner[a] = b;
            partner[b] = a;
        }
        // A vertex meeting several others: lock its whole contact group (a lone partner of a
        // locked vertex could not move either without opening a gap).
        boolean changed = true;
        while (changed) {
            changed = false;
            prev = -1;
            for (int k = 0; k < pairCount; k++) {
                if (pairs[k] == prev) {
                    continue;
                }
                prev = pairs[k];
                int a = (int) (pairs[k] >>> 32), b = (int) pairs[k];
                boolean la = partnerCount[a] > 1 || (lock[a] & LOCK_CONTACT) != 0;
                boolean lb = partnerCount[b] > 1 || (lock[b] & LOCK_CONTACT) != 0;
                if ((la || lb) && ((lock[a] & lock[b] & LOCK_CONTACT) == 0)) {
                    lock[a] |= LOCK_CONTACT;
                    lock[b] |= LOCK_CONTACT;
                    changed = true;
                }
            }
        }
        return partner;
    }

    /**
     * Sorts order[from, to) by (key, index) as {@code Double.compare} orders keys: a stable merge
     * sort on primitives (the entries start in index order, so ties stay by index).
     */
    private static void sortByKey(int[] order, int[] scratch, double[] key, int from, int to) {
        if (to - from < 16) {
            for (int i = from + 1; i < to; i++) {
                int x = order[i];
                int j = i;
                while (j > from && Double.compare(key[order[j - 1]], key[x]) > 0) {
                    order[j] = order[j - 1];
                    j--;
                }
                order[j] = x;
            }
            return;
        }
        int mid = (from + to) >>> 1;
        sortByKey(order, scratch, key, from, mid);
        sortByKey(order, scratch, key, mid, to);
        System.arraycopy(order, from, scratch, from, to - from);
        int i = from, j = mid, k = from;
        while (i < mid && j < to) {
            order[k++] =
                    Double.compare(key[scratch[j]], key[scratch[i]]) < 0
                            ? scratch[j++]
                            : scratch[i++];
        }
        while (i < mid) {
            order[k++] = scratch[i++];
        }
        while (j < to) {
            order[k++] = scratch[j++];
        }
    }

    /**
     * Writes into {@code out} the entries of {@code sorted} that are {@code still}, in their order,
     * merged with the first {@code m} of {@code moved}, sorted by (key, index) as {@link
     * #sortByKey} sorts: both inputs are sorted that way, so the result is what sorting them all
     * gives.
     */
    private static void mergeByKey(
            int[] sorted, boolean[] still, int[] moved, int m, double[] key, int[] out) {
        int i = 0, j = 0, k = 0;
        while (true) {
            while (i < sorted.length && !still[sorted[i]]) {
                i++;
            }
            if (i == sorted.length || j == m) {
                break;
            }
            int s = sorted[i], t = moved[j];
            int c = Double.compare(key[s], key[t]);
            if (c < 0 || (c == 0 && s < t)) {
                out[k++] = s;
                i++;
            } else {
                out[k++] = t;
                j++;
            }
        }
        for (; i < sorted.length; i++) {
            if (still[sorted[i]]) {
                out[k++] = sorted[i];
            }
        }
        while (j < m) {
            out[k++] = moved[j++];
        }
    }

    private static boolean isKnown(int[] known, int[] recorded, int a, int b, int cap) {
        for (int q = 0; q < recorded[a]; q++) {
            if (known[a * cap + q] == b) {
                return true;
            }
        }
        return false;
    }

    /**
     * Sorts position vertices into kinds by their <em>feature edges</em> (an edge with one
     * triangle, with more than two, between two parts, with different vertex indices on its two
     * sides, or inconsistently oriented): none is an interior vertex; exactly two is a vertex on a
     * seam, part border or open border (the three are treated alike: it moves only along them); any
     * other number is a corner and locked. Also locked: user locks, feature-point vertices, ends of
     * non-manifold edges and bow-tie vertices. The kinds are re-derived from the live triangles
     * whenever a vertex is ranked, so they stay right as collapses change the mesh.
     *
     * @param mesh read only
     * @param contactLocks {@link #findContacts}' locks, read only (the result has a copy)
     * @param partner {@link #findContacts}' partners, taken over by the result
     */
    static VertexKinds classifyVertices(
            Connectivity mesh,
            int[] userLocks,
            Collection<FeaturePoint> featurePoints,
            int[] contactLocks,
            int[] partner) {
        int[] lock = contactLocks.clone();
        int[] rep = mesh.rep;
        for (int v : userLocks) {
            lock[rep[v]] |= LOCK_USER;
        }
        for (FeaturePoint fp : featurePoints) {
            lock[rep[fp.vertex()]] |= LOCK_FEATURE_POINT;
        }
        int nonManifoldEdges = 0;
        VertexRing ring = new VertexRing();
        for (int u = 0; u < mesh.vertexCount; u++) {
            if (!mesh.isLivePosition(u)) {
                continue;
            }
            mesh.ring(u, ring);
            if (ring.nonManifold) {
                lock[u] |= LOCK_NON_MANIFOLD;
                for (int k = 0; k < ring.size; k++) {
                    if (ring.triangles[k] > 2) {
                        lock[ring.vertex[k]] |= LOCK_NON_MANIFOLD;
                        if (u < ring.vertex[k]) {
                            nonManifoldEdges++;
                        }
                    }
                }
            }
            if ((ring.features != 0 && ring.features != 2) || !mesh.singleFan(u)) {
                lock[u] |= LOCK_COMPLEX;
            }
        }
        return new VertexKinds(lock, partner, nonManifoldEdges);
    }

    /**
     * The position vertices whose kept position is a free choice: unlocked, without a partner, in
     * the listed parts only (every input triangle at it is), and moved by no target (every delta of
     * every vertex index at that position is zero), so one new position is right in every pose and
     * every target's delta there stays zero. Such a vertex is placed only while its live ring is
     * also interior (no seam, part border or open border): {@link VertexKinds#interior}, which this
     * fills for the input and {@link #collapseEdges} keeps up to date.
     *
     * @param mesh read only
     * @param kinds read; its {@code interior} is filled
     * @param placedPart by part index: whether its vertices may be placed
     */
    static boolean[] freeVertices(
            Connectivity mesh, VertexKinds kinds, List<MorphTarget> targets, boolean[] placedPart) {
        int nv = mesh.vertexCount;
        int[] rep = mesh.rep;
        boolean[] fixed = new boolean[nv];
        for (MorphTarget t : targets) {
            int[] tv = t.verticesView();
            float[] d = t.positionDeltasView();
            for (int i = 0; i < tv.length; i++) {
                if (d[3 * i] != 0 || d[3 * i + 1] != 0 || d[3 * i + 2] != 0) {
                    fixed[rep[tv[i]]] = true;
                }
            }
        }
        for (int t = 0; t < mesh.triPart.length; t++) {
            if (!placedPart[mesh.triPart[t]]) {
                for (int c = 0; c < 3; c++) {
                    fixed[rep[mesh.tri[3 * t + c]]] = true;
                }
            }
        }
        boolean[] free = new boolean[nv];
        kinds.interior = new boolean[nv];
        VertexRing ring = new VertexRing();
        for (int r = 0; r < nv; r++) {
            free[r] = rep[r] == r && !fixed[r] && kinds.lock[r] == 0 && kinds.partner[r] < 0;
            if (free[r] && mesh.isLivePosition(r)) {
                mesh.ring(r, ring);
                kinds.interior[r] = ring.features == 0;
            }
        }
        return free;
    }

    /** Whether u and v may merge at a free position now: both free and both interior. */
    private static boolean placeable(int u, int v, VertexKinds kinds) {
        boolean[] free = kinds.free, interior = kinds.interior;
        return free != null && free[u] && free[v] && interior[u] && interior[v];
    }

    /** Each part's error weight ({@link Options#partWeight}), by part index. */
    private static double[] partWeights(Mesh base, Options options) {
        double[] partWeight = new double[base.parts().size()];
        for (int i = 0; i < partWeight.length; i++) {
            partWeight[i] = options.partWeight(base.parts().get(i).name());
        }
        return partWeight;
    }

    /**
     * Per pose (the first {@code errorPoses}: all when morph-aware, the neutral only otherwise):
     * area-weighted plane quadrics of the triangles, constraint planes on feature edges, and the
     * tie-breaking point quadric in the neutral ({@link PoseQuadrics} has the algebra). Sparse in
     * the poses: a vertex's quadric is summed only in the neutral and in the poses that move a
     * corner of one of its triangles ({@link PoseQuadrics#evaluated}); in the others it would be
     * the neutral's before the point quadric, which it keeps as its still quadric. A triangle's
     * plane in a pose that moves none of its corners ({@link PosePositions#moved}) is its neutral
     * plane, computed once.
     *
     * <p>Every listed triangle counts, alive or not (this loop never filtered them): a degenerate
     * one weighs its area in each pose (tiny or zero in the neutral), and a dropped part's planes
     * still weigh on the vertices it shares with the kept parts.
     *
     * @param mesh read only
     * @param partWeight each part's error weight
     * @param preserveBoundaries whether open borders get constraint planes
     */
    static PoseQuadrics computePoseQuadrics(
            PosePositions positions,
            int errorPoses,
            Connectivity mesh,
            double[] partWeight,
            boolean preserveBoundaries) {
        int nv = mesh.vertexCount, nt = mesh.triAlive.length;
        int[] tri = mesh.tri, rep = mesh.rep, triPart = mesh.triPart;
        PoseQuadrics quadrics = new PoseQuadrics(nv, errorPoses);
        double[] quadric = quadrics.quadric;
        double[] vertexArea = quadrics.vertexArea;
        PosePositions x = positions;
        // The poses each vertex has a quadric of its own in: the neutral, and those that move a
        // corner of any of its triangles (which includes the vertex itself).
        long[] evaluated = quadrics.evaluated;
        int words = quadrics.words;
        for (int t = 0; t < nt; t++) {
            int a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
            for (int w = 0; w < words; w++) {
                long m = x.moved[a * x.words + w] | x.moved[b * x.words + w];
                m |= x.moved[c * x.words + w];
                for (int k = 0; k < 3; k++) {
                    evaluated[rep[tri[3 * t + k]] * words + w] |= m;
                }
            }
        }
        long last = errorPoses % 64 == 0 ? -1L : (1L << errorPoses) - 1;
        for (int u = 0; u < nv; u++) {
            for (int w = 0; w < words; w++) {
                evaluated[u * words + w] |= x.moved[u * x.words + w];
            }
            evaluated[u * words] |= 1L;
            evaluated[u * words + words - 1] &= last;
        }
        double[] n = new double[3];
        for (int t = 0; t < nt; t++) {
            int a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
            // A pose that moves none of the corners has the neutral's plane: computed once.
            double len0 = x.normal(0, a, b, c, n);
            double nx0 = n[0], ny0 = n[1], nz0 = n[2];
            double d0 = -(nx0 * x.x(0, a) + ny0 * x.y(0, a) + nz0 * x.z(0, a));
            int ra = rep[a], rb = rep[b], rc = rep[c];
            for (int p = 0; p < errorPoses; p++) {
                boolean ea = quadrics.evaluates(ra, p), eb = quadrics.evaluates(rb, p);
                boolean ec = quadrics.evaluates(rc, p);
                if (!(ea || eb || ec)) {
                    continue;
                }
                double len = len0, nx = nx0, ny = ny0, nz = nz0, d = d0;
                if (p > 0 && x.moves(p, a, b, c)) {
                    len = x.normal(p, a, b, c, n);
                    nx = n[0];
                    ny = n[1];
                    nz = n[2];
                    d = -(nx * x.x(p, a) + ny * x.y(p, a) + nz * x.z(p, a));
                }
                if (len == 0) {
                    continue;
                }
                double area = len / 2;
                double weight = area * partWeight[triPart[t]];
                if (ea) {
                    quadrics.addPlane(p, ra, nx, ny, nz, d, weight);
                }
                if (eb) {
                    quadrics.addPlane(p, rb, nx, ny, nz, d, weight);
                }
                if (ec) {
                    quadrics.addPlane(p, rc, nx, ny, nz, d, weight);
                }
                if (p == 0) {
                    vertexArea[ra] += area / 3;
                    vertexArea[rb] += area / 3;
                    vertexArea[rc] += area / 3;
                }
            }
        }
        // Constraint planes along feature edges: through the edge, perpendicular to each of
        // its triangles, weighted by edge length² so they scale like the area terms.
        VertexRing ring = new VertexRing();
        double[] plane0 = new double[5], plane = new double[5];
        for (int u = 0; u < nv; u++) {
            if (!mesh.isLivePosition(u)) {
                continue;
            }
            mesh.ring(u, ring);
            if (ring.features == 0) {
                continue;
            }
            for (int k = 0; k < mesh.vertexTriCount[u]; k++) {
                int t = mesh.vertexTris[u][k];
                int c = mesh.cornerOf(t, u);
                int a = tri[3 * t + c];
                int b = tri[3 * t + (c + 1) % 3];
                int w = rep[b];
                int e = ring.indexOf(w);
                if (e < 0 || !ring.feature[e]) {
                    continue;
                }
                if (ring.open[e] && !preserveBoundaries) {
                    continue;
                }
                // As above: a pose that moves none of t's corners has the neutral's plane.
                int t0 = tri[3 * t], t1 = tri[3 * t + 1], t2 = tri[3 * t + 2];
                double weight = partWeight[triPart[t]];
                boolean has0 = borderPlane(x, 0, t0, t1, t2, a, b, weight, n, plane0);
                for (int p = 0; p < errorPoses; p++) {
                    boolean eu = quadrics.evaluates(u, p), ew = quadrics.evaluates(w, p);
                    if (!(eu || ew)) {
                        continue;
                    }
                    double[] m = plane0;
                    boolean has = has0;
                    if (p > 0 && x.moves(p, t0, t1, t2)) {
                        m = plane;
                        has = borderPlane(x, p, t0, t1, t2, a, b, weight, n, plane);
                    }
                    if (has && eu) {
                        quadrics.addPlane(p, u, m[0], m[1], m[2], m[3], m[4]);
                    }
                    if (has && ew) {
                        quadrics.addPlane(p, w, m[0], m[1], m[2], m[3], m[4]);
                    }
                }
            }
        }
        for (int u = 0; u < nv; u++) {
            if (rep[u] != u) {
                continue;
            }
            quadrics.keepStill(u);
            double w = REGULARIZATION * vertexArea[u];
            double px = x.x(0, u), py = x.y(0, u), pz = x.z(0, u);
            int q = u * errorPoses * 10;
            quadric[q] += w;
            quadric[q + 1] += w;
            quadric[q + 2] += w;
            quadric[q + 6] -= w * px;
            quadric[q + 7] -= w * py;
            quadric[q + 8] -= w * pz;
            quadric[q + 9] += w * (px * px + py * py + pz * pz);
        }
        return quadrics;
    }

    /**
     * The constraint plane through edge (a, b) of triangle (t0, t1, t2), perpendicular to it, in
     * pose p: writes its normal, offset and weight into {@code out} (5 values) and returns true, or
     * false where the triangle or the plane is degenerate. {@code n} is scratch.
     */
    private static boolean borderPlane(
            PosePositions x,
            int p,
            int t0,
            int t1,
            int t2,
            int a,
            int b,
            double partWeight,
            double[] n,
            double[] out) {
        if (x.normal(p, t0, t1, t2, n) == 0) {
            return false;
        }
        double ex = x.x(p, b) - x.x(p, a), ey = x.y(p, b) - x.y(p, a);
        double ez = x.z(p, b) - x.z(p, a);
        double mx = ey * n[2] - ez * n[1];
        double my = ez * n[0] - ex * n[2];
        double mz = ex * n[1] - ey * n[0];
        double ml = Math.sqrt(mx * mx + my * my + mz * mz);
        if (ml == 0) {
            return false;
        }
        mx /= ml;
        my /= ml;
        mz /= ml;
        out[0] = mx;
        out[1] = my;
        out[2] = mz;
        out[3] = -(mx * x.x(p, a) + my * x.y(p, a) + mz * x.z(p, a));
        out[4] = BORDER_WEIGHT * (ex * ex + ey * ey + ez * ez) * partWeight;
        return true;
    }

    /**
     * Lists every allowed collapse of every position vertex: the queue the collapses start from.
     */
    static CollapseQueue rankEdgeCollapses(
            Connectivity mesh, VertexKinds kinds, PoseQuadrics quadrics, PosePositions positions) {
        CollapseQueue queue = new CollapseQueue(mesh.vertexCount);
        Scratch scratch = new Scratch();
        for (int u = 0; u < mesh.vertexCount; u++) {
            if (mesh.isLivePosition(u)) {
                pushCandidates(u, mesh, kinds, quadrics, positions, 0, queue, scratch);
            }
        }
        return queue;
    }

    /**
     * Replaces u's list in the queue by the collapses u may take now: an interior vertex into any
     * neighbour; a vertex on a seam, part border or open border (exactly two feature edges) only
     * along them; locked and corner vertices none. A partnered vertex only into a partnered
     * neighbour, with its partner following (the cost counts both).
     *
     * @param mesh read only
     * @param kinds read only
     * @param quadrics read, and its self-cost cache filled
     * @param collapses the collapse count, which stamps the list
     * @param queue u's list is replaced
     */
    private static void pushCandidates(
            int u,
            Connectivity mesh,
            VertexKinds kinds,
            PoseQuadrics quadrics,
            PosePositions positions,
            int collapses,
            CollapseQueue queue,
            Scratch scratch) {
        int[] partner = kinds.partner;
        boolean[] removed = mesh.removed;
        int[] changed = quadrics.changed;
        int n = 0;
        if (!removed[u] && kinds.lock[u] == 0) {
            VertexRing ring = scratch.u;
            mesh.ring(u, ring);
            if (ring.features == 0 || ring.features == 2) {
                for (int k = 0; k < ring.size; k++) {
                    if (ring.features == 2 && !ring.feature[k]) {
                        continue;
                    }
                    int v = ring.vertex[k];
                    int pu = partner[u], pv = pu >= 0 ? partner[v] : -1;
                    if (pu >= 0 && (pv < 0 || pv == u || pv == pu || removed[pu] || removed[pv])) {
                        continue;
                    }
                    // The cost depends on the quadrics of u, v and their partners alone: u's
                    // previous list still has it when none of them changed since.
                    int since =
                            Math.max(
                                    Math.max(changed[u], changed[v]),
                                    pu >= 0 ? Math.max(changed[pu], changed[pv]) : 0);
                    double cost = queue.listed(u, v, since);
                    if (Double.isNaN(cost)) {
                        if (placeable(u, v, kinds)) {
                            cost = quadrics.placedCost(u, v, positions, scratch.at);
                        } else {
                            cost = quadrics.collapseCost(u, v, positions);
                        }
                        if (pu >= 0) {
                            cost += quadrics.collapseCost(pu, pv, positions);
                        }
                    }
                    if (n == scratch.candidateTo.length) {
                        scratch.candidateTo = Arrays.copyOf(scratch.candidateTo, 2 * n);
                        scratch.candidateCost = Arrays.copyOf(scratch.candidateCost, 2 * n);
                    }
                    scratch.candidateTo[n] = v;
                    scratch.candidateCost[n++] = cost;
                }
            }
        }
        queue.set(u, scratch.candidateTo, scratch.candidateCost, n, collapses);
    }

    /**
     * Where u and v would merge: the summed quadric's best point ({@link PoseQuadrics#placedCost}),
     * in {@code scratch.at}, when both may be placed; null for a half-edge collapse (v stays).
     */
    private static double[] placement(
            int u,
            int v,
            VertexKinds kinds,
            PoseQuadrics quadrics,
            PosePositions positions,
            Scratch scratch) {
        if (!placeable(u, v, kinds)) {
            return null;
        }
        quadrics.placedCost(u, v, positions, scratch.at);
        return scratch.at;
    }

    /** {@link Options.Builder#interiorError}'s term for collapsing u into v (kept at at, or v). */
    private static double interiorCost(
            int u,
            int v,
            double[] at,
            Connectivity mesh,
            PoseQuadrics quadrics,
            PosePositions positions,
            CollapseMemory memory) {
        return INTERIOR_WEIGHT
                * (quadrics.vertexArea[u] + quadrics.vertexArea[v])
                * quadrics.poses
                * memory.cost(mesh, positions, u, v, at, quadrics.poses > 1);
    }

    /**
     * Takes collapses cheapest first and applies the valid ones until the budget is met. A vertex
     * whose neighbourhood or quadric changed is re-ranked (its list replaced); a candidate found
     * invalid is dropped until then. Collapses that would undershoot the budget by more than the
     * tolerance are skipped, so the count lands within it. Where {@link VertexKinds#free} allows,
     * the kept vertex goes to the summed quadric's optimum ({@link PoseQuadrics#placedCost}) when
     * that passes the fold checks (else it stays where it is, as a half-edge collapse): its
     * position is written into {@code positions} (every pose, every wedge) and its texture
     * coordinate into {@code texCoords}.
     *
     * @param mesh changed by each collapse
     * @param kinds read only
     * @param quadrics summed by each collapse
     * @param positions read, and written at placed vertices
     * @param normals read only (the fold check's reference)
     * @param queue consumed and re-ranked
     * @param texCoords written at placed vertices (null when nothing is free)
     * @param memory the points each vertex stands for, merged by each collapse; null without {@link
     *     Options.Builder#interiorError}
     */
    static Collapses collapseEdges(
            Connectivity mesh,
            VertexKinds kinds,
            PoseQuadrics quadrics,
            PosePositions positions,
            InputNormals normals,
            double diag,
            CollapseQueue queue,
            int target,
            int tolerance,
            float[] texCoords,
            CollapseMemory memory) {
        int low = target - tolerance;
        boolean[] removed = mesh.removed;
        int[] partner = kinds.partner;
        Scratch scratch = new Scratch();
        WedgeMap edgeWedges = new WedgeMap();
        WedgeMap partnerWedges = new WedgeMap();
        int collapses = 0;
        double largestError = 0;
        while (mesh.liveTriangles > target && !queue.isEmpty()) {
            int u = queue.topFrom(), v = queue.topTo();
            double cost = queue.topCost();
            int pu = partner[u];
            int pv = pu >= 0 ? partner[v] : -1;
            if (memory != null
                    && !queue.topRaised()
                    && !removed[u]
                    && !removed[v]
                    && (pv < 0 || !removed[pu] && !removed[pv])) {
                // The quadric cost is a lower bound: add the interior term and let the candidate
                // take its place among the others before it is taken.
                double[] at = placement(u, v, kinds, quadrics, positions, scratch);
                double m = interiorCost(u, v, at, mesh, quadrics, positions, memory);
                if (pv >= 0) {
                    m += interiorCost(pu, pv, null, mesh, quadrics, positions, memory);
                }
                queue.raiseTop(cost + m);
                continue;
            }
            queue.advance();
            if (removed[u] || removed[v]) {
                continue;
            }
            double[] at = placement(u, v, kinds, quadrics, positions, scratch);
            if (at != null
                    && !canCollapse(
                            u,
                            v,
                            at,
                            mesh,
                            kinds.lock,
                            positions,
                            normals,
                            diag,
                            scratch,
                            edgeWedges)) {
                at = null; // the optimum folds something: try the plain half-edge
            }
            if (at == null
                    && !canCollapse(
                            u,
                            v,
                            mesh,
                            kinds.lock,
                            positions,
                            normals,
                            diag,
                            scratch,
                            edgeWedges)) {
                continue;
            }
            int removes = mesh.trianglesOnEdge(u, v);
            if (pu >= 0) {
                if (pv < 0
                        || removed[pu]
                        || removed[pv]
                        || !independent(u, v, pu, pv, mesh, scratch)) {
                    continue;
                }
                if (!canCollapse(
                        pu,
                        pv,
                        mesh,
                        kinds.lock,
                        positions,
                        normals,
                        diag,
                        scratch,
                        partnerWedges)) {
                    continue;
                }
                removes += mesh.trianglesOnEdge(pu, pv);
            }
            if (mesh.liveTriangles - removes < low) {
                continue;
            }
            // The pairs are independent (no shared ring), so collapsing (u, v) leaves the
            // partner's triangles and thus its wedge map as canCollapse found them.
            if (at != null) {
                place(u, v, at, mesh, positions, texCoords, edgeWedges);
            }
            mesh.collapse(u, v, edgeWedges);
            quadrics.merge(u, v, collapses + 1);
            if (memory != null) {
                memory.merge(u, v);
            }
            // removed: no candidates left
            pushCandidates(u, mesh, kinds, quadrics, positions, collapses, queue, scratch);
            if (pu >= 0) {
                mesh.collapse(pu, pv, partnerWedges);
                quadrics.merge(pu, pv, collapses + 1);
                if (memory != null) {
                    memory.merge(pu, pv);
                }
                pushCandidates(pu, mesh, kinds, quadrics, positions, collapses, queue, scratch);
            }
            double covered = quadrics.vertexArea[v] + (pu >= 0 ? quadrics.vertexArea[pv] : 0);
            largestError =
                    Math.max(
                            largestError,
                            Math.sqrt(cost / Math.max(covered, 1e-300) / quadrics.poses));
            collapses++;
            if (TRACE) {
                System.err.printf(
                        "collapse %d -> %d (partner %d -> %d) cost %.3g, %d triangles left%n",
                        u, v, pu, pv, cost, mesh.liveTriangles);
            }
            if (kinds.free != null) {
                // the rings that changed: the kept vertex's and its neighbours'
                for (int kept : pu >= 0 ? new int[] {v, pv} : new int[] {v}) {
                    for (int w : aroundKept(kept, mesh, scratch.w)) {
                        if (kinds.free[w]) {
                            mesh.ring(w, scratch.v);
                            kinds.interior[w] = scratch.v.features == 0;
                        }
                    }
                }
            }
            // Re-rank the kept vertices, their rings and the partners of all of them.
            for (int kept : pu >= 0 ? new int[] {v, pv} : new int[] {v}) {
                for (int w : aroundKept(kept, mesh, scratch.w)) {
                    pushCandidates(w, mesh, kinds, quadrics, positions, collapses, queue, scratch);
                    if (partner[w] >= 0) {
                        pushCandidates(
                                partner[w],
                                mesh,
                                kinds,
                                quadrics,
                                positions,
                                collapses,
                                queue,
                                scratch);
                    }
                }
            }
        }
        Collapses done = new Collapses();
        done.count = collapses;
        done.largestError = largestError;
        return done;
    }

    /**
     * The vertices to re-rank after a collapse into v: v and its ring, ascending. (Their partners
     * follow each of them.)
     */
    private static int[] aroundKept(int v, Connectivity mesh, VertexRing ring) {
        mesh.ring(v, ring);
        int n = ring.size;
        int[] around = Arrays.copyOf(ring.vertex, n + 1);
        around[n] = v;
        Arrays.sort(around);
        return around;
    }

    /** The note on how the collapses ended ({@link Result#note()}). */
    private static String note(
            Connectivity mesh, Mesh base, int target, int tolerance, int collapses) {
        String drop =
                mesh.degenerateTriangles == 0
                        ? ""
                        : " (" + mesh.degenerateTriangles + " degenerate input triangles dropped)";
        boolean[] droppedPart = mesh.droppedPart;
        if (droppedPart.length > 0 && mesh.droppedPartTriangles > 0) {
            StringBuilder names = new StringBuilder();
            for (int pi = 0; pi < droppedPart.length; pi++) {
                if (droppedPart[pi]) {
                    names.append(names.length() == 0 ? "" : ", ")
                            .append(base.parts().get(pi).name());
                }
            }
            drop += " (parts left out: " + names + ")";
        }
        int live = mesh.liveTriangles;
        if (Math.abs(live - target) <= tolerance) {
            return live
                    + " triangles for a target of "
                    + target
                    + " after "
                    + collapses
                    + " collapses"
                    + drop;
        }
        return "best effort: stopped at "
                + live
                + " triangles for a target of "
                + target
                + "; every remaining collapse is blocked by locked vertices,"
                + " borders, seams, closures or fold checks"
                + drop;
    }

    /**
     * Moves free vertex v (all its wedges, every pose: no target moves it) to {@code at}, where u
     * and v merge, before u is collapsed into it; v's texture coordinate becomes the one along the
     * edge from u to v at the projection of {@code at} (clamped to the edge), between u's wedge and
     * v's wedge that share its triangles.
     */
    private static void place(
            int u,
            int v,
            double[] at,
            Connectivity mesh,
            PosePositions positions,
            float[] texCoords,
            WedgeMap wedges) {
        double[] pos = positions.xyz;
        int poses = positions.count;
        int ou = u * poses * 3, ov = v * poses * 3;
        double ex = pos[ov] - pos[ou], ey = pos[ov + 1] - pos[ou + 1];
        double ez = pos[ov + 2] - pos[ou + 2];
        double len2 = ex * ex + ey * ey + ez * ez;
        double t =
                len2 > 0
                        ? ((at[0] - pos[ou]) * ex
                                        + (at[1] - pos[ou + 1]) * ey
                                        + (at[2] - pos[ou + 2]) * ez)
                                / len2
                        : 1;
        t = Math.max(0, Math.min(1, t));
        for (int m = 0; m < wedges.size; m++) {
            int from = wedges.from[m], to = wedges.to[m];
            for (int k = 0; k < 2; k++) {
                texCoords[2 * to + k] =
                        (float)
                                (texCoords[2 * from + k]
                                        + t * (texCoords[2 * to + k] - texCoords[2 * from + k]));
            }
        }
        int w = v;
        do {
            for (int p = 0; p < poses; p++) {
                System.arraycopy(at, 0, pos, (w * poses + p) * 3, 3);
            }
            w = mesh.wedgeNext[w];
        } while (w != v);
    }

    /**
     * A coupled collapse must not touch the other pair's neighbourhood. A check: reads {@code
     * mesh}, writes only the scratch's rings u and v.
     */
    private static boolean independent(
            int u, int v, int pu, int pv, Connectivity mesh, Scratch scratch) {
        if (pu == u || pu == v || pv == u || pv == v) {
            return false;
        }
        mesh.ring(u, scratch.u);
        mesh.ring(v, scratch.v);
        return scratch.u.indexOf(pu) < 0
                && scratch.u.indexOf(pv) < 0
                && scratch.v.indexOf(pu) < 0
                && scratch.v.indexOf(pv) < 0;
    }

    /**
     * Whether u may collapse into v now: direction allowed by the vertex kinds, the link condition
     * (every common neighbour is the apex of a triangle on the edge), no apex left with too few
     * edges, a consistent wedge map, and no triangle of u's fan degenerate or turned over in any
     * pose.
     *
     * <p>A check: everything it reads is a parameter, and it writes only {@code scratch} (rings
     * whose content nobody reads afterwards) and its result {@code wedges}, u's wedge map for
     * {@link Connectivity#collapse} (valid when it returns true). The mesh, the locks, the
     * positions and the normals stay as they were; the quadrics and the queue are not within its
     * reach.
     */
    static boolean canCollapse(
            int u,
            int v,
            Connectivity mesh,
            int[] lock,
            PosePositions positions,
            InputNormals normals,
            double diag,
            Scratch scratch,
            WedgeMap wedges) {
        return canCollapse(u, v, null, mesh, lock, positions, normals, diag, scratch, wedges);
    }

    /**
     * As above, with the kept vertex v moved to {@code at} (null: where it is): then the fold
     * checks also judge v's own triangles, which move with it.
     */
    static boolean canCollapse(
            int u,
            int v,
            double[] at,
            Connectivity mesh,
            int[] lock,
            PosePositions positions,
            InputNormals normals,
            double diag,
            Scratch scratch,
            WedgeMap wedges) {
        if (lock[u] != 0) {
            return false;
        }
        VertexRing ringU = scratch.u, ringV = scratch.v, ringW = scratch.w;
        mesh.ring(u, ringU);
        int e = ringU.indexOf(v);
        if (e < 0 || (ringU.features != 0 && ringU.features != 2)) {
            return false;
        }
        if (ringU.features == 2 && !ringU.feature[e]) {
            return false;
        }
        mesh.ring(v, ringV);
        for (int k = 0; k < ringU.size; k++) {
            int w = ringU.vertex[k];
            if (w == v || ringV.indexOf(w) < 0) {
                continue;
            }
            if (!mesh.isApex(u, v, w)) {
                return false;
            }
            mesh.ring(w, ringW);
            if (ringW.size <= 2 || (ringW.size <= 3 && ringW.opens == 0)) {
                return false;
            }
        }
        // Wedge map: each vertex index of u goes to the index of v it shares a triangle with.
        int[] tri = mesh.tri;
        wedges.clear();
        int[] list = mesh.vertexTris[u];
        int count = mesh.vertexTriCount[u];
        for (int k = 0; k < count; k++) {
            int t = list[k];
            int cv = mesh.cornerOf(t, v);
            if (cv < 0) {
                continue;
            }
            int from = tri[3 * t + mesh.cornerOf(t, u)];
            int to = tri[3 * t + cv];
            int m = wedges.find(from);
            if (m >= 0) {
                if (wedges.to[m] != to) {
                    return false;
                }
            } else {
                wedges.add(from, to);
            }
        }
        double minCross = 2 * DEGENERATE_AREA * diag * diag;
        for (int k = 0; k < count; k++) {
            int t = list[k];
            if (mesh.cornerOf(t, v) >= 0) {
                continue;
            }
            int c = mesh.cornerOf(t, u);
            if (wedges.find(tri[3 * t + c]) < 0) {
                return false; // a sector of u that does not reach the edge
            }
            int a = tri[3 * t + (c + 1) % 3];
            int b = tri[3 * t + (c + 2) % 3];
            int vw = wedges.to[wedges.find(tri[3 * t + c])];
            if (at == null
                    ? foldsInSomePose(u, v, vw, a, b, mesh.rep, positions, normals, minCross)
                    : foldsPlaced(u, at, vw, a, b, mesh.rep, positions, normals, minCross)) {
                return false;
            }
        }
        if (at != null) {
            int[] listV = mesh.vertexTris[v];
            for (int k = 0; k < mesh.vertexTriCount[v]; k++) {
                int t = listV[k];
                if (mesh.cornerOf(t, u) >= 0) {
                    continue;
                }
                int c = mesh.cornerOf(t, v);
                int a = tri[3 * t + (c + 1) % 3];
                int b = tri[3 * t + (c + 2) % 3];
                if (foldsPlaced(
                        v, at, tri[3 * t + c], a, b, mesh.rep, positions, normals, minCross)) {
                    return false;
                }
            }
        }
        return true;
    }

    /**
     * Whether triangle (m, a, b) becoming (vw, a, b) with vw at {@code at} turns over or faces away
     * in any pose; m and vw are moved by no target, so {@code at} is their position in every pose,
     * and only the poses that move a or b, or change the input normals the facing reads, can find
     * something the neutral does not.
     */
    private static boolean foldsPlaced(
            int m,
            double[] at,
            int vw,
            int a,
            int b,
            int[] rep,
            PosePositions positions,
            InputNormals normals,
            double minCross) {
        long[] moved = positions.moved, changed = normals.moved;
        int words = positions.words;
        int oa = a * words, ob = b * words;
        int ra = rep[a] * words, rb = rep[b] * words, rv = rep[vw] * words;
        for (int w = 0; w < words; w++) {
            long poses = moved[oa + w] | moved[ob + w] | changed[ra + w] | changed[rb + w];
            poses |= changed[rv + w];
            if (w == 0) {
                poses |= 1L;
            }
            for (long q = poses; q != 0; q &= q - 1) {
                int p = (w << 6) + Long.numberOfTrailingZeros(q);
                if (turnsOverTo(positions, p, m, at[0], at[1], at[2], a, b, minCross)
                        || facesAwayAt(positions, normals, rep, p, vw, at[0], at[1], at[2], a, b)) {
                    return true;
                }
            }
        }
        return false;
    }

    /**
     * Triangle (m, a, b) becoming (n, a, b) in pose p, with the new corner n at (nx0, ny0, nz0):
     * degenerate or turned too far?
     */
    private static boolean turnsOverTo(
            PosePositions x,
            int p,
            int m,
            double nx0,
            double ny0,
            double nz0,
            int a,
            int b,
            double minCross) {
        double ax = x.x(p, a), ay = x.y(p, a), az = x.z(p, a);
        double bx = x.x(p, b) - ax, by = x.y(p, b) - ay, bz = x.z(p, b) - az;
        double ux = x.x(p, m) - ax, uy = x.y(p, m) - ay, uz = x.z(p, m) - az;
        double vx = nx0 - ax, vy = ny0 - ay, vz = nz0 - az;
        // normal of (m, a, b) = (a - m) x (b - m) = (b - a) x (m - a)
        double ox = by * uz - bz * uy, oy = bz * ux - bx * uz, oz = bx * uy - by * ux;
        double nx = by * vz - bz * vy, ny = bz * vx - bx * vz, nz = bx * vy - by * vx;
        double ol = Math.sqrt(ox * ox + oy * oy + oz * oz);
        double nl = Math.sqrt(nx * nx + ny * ny + nz * nz);
        if (ol <= minCross) {
            return false; // already degenerate in this pose: nothing to preserve
        }
        if (nl <= minCross) {
            return true;
        }
        return ox * nx + oy * ny + oz * nz <= FLIP_COS * ol * nl;
    }

    /** {@link #facesAway} for triangle (vw, a, b) with vw at (vx0, vy0, vz0). */
    private static boolean facesAwayAt(
            PosePositions x,
            InputNormals normals,
            int[] rep,
            int p,
            int vw,
            double vx0,
            double vy0,
            double vz0,
            int a,
            int b) {
        double ax = x.x(p, a), ay = x.y(p, a), az = x.z(p, a);
        double bx = x.x(p, b) - ax, by = x.y(p, b) - ay, bz = x.z(p, b) - az;
        double vx = vx0 - ax, vy = vy0 - ay, vz = vz0 - az;
        double nx = by * vz - bz * vy, ny = bz * vx - bx * vz, nz = bx * vy - by * vx;
        return opposesInput(x.count, normals, rep, p, vw, a, b, nx, ny, nz);
    }

    /**
     * Whether triangle (u, a, b) becoming (vw, a, b) turns over or faces away in any pose: in the
     * neutral, and in each pose that changes what the check reads ({@link PosePositions#moved} of
     * u, v, a and b for the turn, {@link InputNormals#moved} of v, a and b for the facing); in
     * every other pose it reads the neutral's doubles and floats, so it finds what it found there.
     */
    private static boolean foldsInSomePose(
            int u,
            int v,
            int vw,
            int a,
            int b,
            int[] rep,
            PosePositions positions,
            InputNormals normals,
            double minCross) {
        if (turnsOver(positions, 0, u, v, a, b, minCross)
                || facesAway(positions, normals, rep, 0, vw, a, b)) {
            return true;
        }
        // The turn reads the positions of u, v, a and b; the facing those of v, a and b and
        // their normals.
        long[] moved = positions.moved, changed = normals.moved;
        int words = positions.words;
        int ou = u * words, ov = v * words, oa = rep[a] * words, ob = rep[b] * words;
        for (int w = 0; w < words; w++) {
            long turn = moved[ou + w] | moved[ov + w] | moved[oa + w] | moved[ob + w];
            for (long m = turn; m != 0; m &= m - 1) {
                int p = (w << 6) + Long.numberOfTrailingZeros(m);
                if (turnsOver(positions, p, u, v, a, b, minCross)) {
                    return true;
                }
            }
            long facing = changed[ov + w] | changed[oa + w] | changed[ob + w];
            for (long m = facing; m != 0; m &= m - 1) {
                int p = (w << 6) + Long.numberOfTrailingZeros(m);
                if (facesAway(positions, normals, rep, p, vw, a, b)) {
                    return true;
                }
            }
        }
        return false;
    }

    /**
     * Whether triangle (v, a, b) faces away from the input surface in pose p: its normal against
     * the sum of the input's vertex normals at its three corners. The turn check compares a
     * collapse with the triangle before it, which is already simplified; a long run of small turns
     * can add up to a triangle that faces backwards (seen on the default head's ear at 922
     * triangles). This compares with the input itself.
     */
    private static boolean facesAway(
            PosePositions x, InputNormals normals, int[] rep, int p, int v, int a, int b) {
        return facesAwayAt(x, normals, rep, p, v, x.x(p, v), x.y(p, v), x.z(p, v), a, b);
    }

    /** Whether normal n of triangle (v, a, b) opposes the input's normals there in pose p. */
    private static boolean opposesInput(
            int poses,
            InputNormals normals,
            int[] rep,
            int p,
            int v,
            int a,
            int b,
            double nx,
            double ny,
            double nz) {
        float[] inputNormal = normals.summed, storedNormal = normals.stored;
        int iv = (rep[v] * poses + p) * 3, ia = (rep[a] * poses + p) * 3;
        int ib = (rep[b] * poses + p) * 3;
        double sx = inputNormal[iv] + inputNormal[ia] + inputNormal[ib];
        double sy = inputNormal[iv + 1] + inputNormal[ia + 1] + inputNormal[ib + 1];
        double sz = inputNormal[iv + 2] + inputNormal[ia + 2] + inputNormal[ib + 2];
        if (nx * sx + ny * sy + nz * sz <= 0) {
            return true;
        }
        iv = (v * poses + p) * 3;
        ia = (a * poses + p) * 3;
        ib = (b * poses + p) * 3;
        sx = storedNormal[iv] + storedNormal[ia] + storedNormal[ib];
        sy = storedNormal[iv + 1] + storedNormal[ia + 1] + storedNormal[ib + 1];
        sz = storedNormal[iv + 2] + storedNormal[ia + 2] + storedNormal[ib + 2];
        double stored = Math.sqrt(sx * sx + sy * sy + sz * sz);
        return stored > 1e-3 && nx * sx + ny * sy + nz * sz <= 0;
    }

    /** Triangle (u, a, b) becoming (v, a, b) in pose p: degenerate or turned too far? */
    private static boolean turnsOver(
            PosePositions x, int p, int u, int v, int a, int b, double minCross) {
        return turnsOverTo(x, p, u, x.x(p, v), x.y(p, v), x.z(p, v), a, b, minCross);
    }

    /**
     * New vertex numbering (old order kept) and the parts' surviving triangles. Kept: every vertex
     * index a live triangle uses, feature points and user-locked vertices.
     *
     * @param mesh read only
     */
    static Compaction compactMesh(
            Connectivity mesh, Collection<FeaturePoint> featurePoints, int[] lockedVertices) {
        int nv = mesh.vertexCount, nt = mesh.triAlive.length;
        int[] tri = mesh.tri, partStart = mesh.partStart;
        boolean[] triAlive = mesh.triAlive;
        boolean[] keep = new boolean[nv];
        for (int t = 0; t < nt; t++) {
            if (triAlive[t]) {
                for (int c = 0; c < 3; c++) {
                    keep[tri[3 * t + c]] = true;
                }
            }
        }
        for (FeaturePoint fp : featurePoints) {
            keep[fp.vertex()] = true;
        }
        for (int v : lockedVertices) {
            keep[v] = true;
        }
        int[] newIndex = new int[nv];
        int[] oldOfNew = new int[nv];
        int newCount = 0;
        for (int i = 0; i < nv; i++) {
            if (keep[i]) {
                oldOfNew[newCount] = i;
                newIndex[i] = newCount++;
            } else {
                newIndex[i] = -1;
            }
        }
        oldOfNew = Arrays.copyOf(oldOfNew, newCount);
        int parts = partStart.length - 1;
        int[][] newParts = new int[parts][];
        for (int pi = 0; pi < parts; pi++) {
            int count = 0;
            for (int t = partStart[pi]; t < partStart[pi + 1]; t++) {
                if (triAlive[t]) {
                    count++;
                }
            }
            int[] idx = new int[count * 3];
            int k = 0;
            for (int t = partStart[pi]; t < partStart[pi + 1]; t++) {
                if (triAlive[t]) {
                    for (int c = 0; c < 3; c++) {
                        idx[k++] = newIndex[tri[3 * t + c]];
                    }
                }
            }
            newParts[pi] = idx;
        }
        return new Compaction(newIndex, oldOfNew, newParts);
    }

    /**
     * The reduced neutral and targets: kept vertices keep their positions, texture coordinates and
     * position deltas exactly; normals are recomputed per pose from the reduced triangles
     * (area-weighted, smooth across UV seams within a part where the input normals agreed) and
     * stored as deltas from the recomputed neutral normals.
     *
     * @param input the input, read only
     * @param texCoords the welded texture coordinates, or null for the input's
     * @param wedgeNext each vertex index's next wedge ({@link Connectivity#wedgeNext})
     * @param droppedPart the parts left out
     */
    static MorphMesh rebuildTargets(
            MorphMesh input,
            PosePositions positions,
            Compaction kept,
            float[] texCoords,
            int[] wedgeNext,
            boolean[] droppedPart) {
        Mesh base = input.base();
        int[] oldOfNew = kept.oldOfNew, newIndex = kept.newIndex;
        int newCount = oldOfNew.length;
        float[] oldUv = texCoords != null ? texCoords : base.texCoordsView();
        float[] positionsOut = new float[newCount * 3];
        float[] uvs = new float[newCount * 2];
        double[] xyz = positions.xyz;
        int poses = positions.count;
        for (int k = 0; k < newCount; k++) {
            int o = oldOfNew[k];
            // the neutral's position: the input's float, or where a free vertex was placed
            for (int c = 0; c < 3; c++) {
                positionsOut[k * 3 + c] = (float) xyz[o * poses * 3 + c];
            }
            System.arraycopy(oldUv, o * 2, uvs, k * 2, 2);
        }
        int[] smooth = smoothingGroups(base, kept, wedgeNext);
        float[] neutralNormals = poseNormals(positions, 0, kept, smooth, base.normalsView());
        List<MeshPart> parts = new ArrayList<>();
        for (int pi = 0; pi < kept.newParts.length; pi++) {
            MeshPart old = base.parts().get(pi);
            if (droppedPart[pi]) {
                continue;
            }
            parts.add(new MeshPart(old.name(), old.material(), kept.newParts[pi]));
        }
        Mesh reduced =
                new Mesh(
                        positionsOut,
                        neutralNormals,
                        uvs,
                        parts,
                        new ArrayList<>(base.materials().values()),
                        new ArrayList<>(base.textures().values()));
        List<MorphTarget> targets = new ArrayList<>();
        float[] delta = new float[newCount * 3];
        boolean[] listed = new boolean[newCount];
        for (int ti = 0; ti < input.targets().size(); ti++) {
            MorphTarget old = input.targets().get(ti);
            Arrays.fill(delta, 0);
            Arrays.fill(listed, false);
            int[] tv = old.verticesView();
            float[] d = old.positionDeltasView();
            for (int i = 0; i < tv.length; i++) {
                int k = newIndex[tv[i]];
                if (k >= 0) {
                    listed[k] = true;
                    System.arraycopy(d, i * 3, delta, k * 3, 3);
                }
            }
            float[] normals = poseNormals(positions, ti + 1, kept, smooth, base.normalsView());
            int count = 0;
            for (int k = 0; k < newCount; k++) {
                if (listed[k] || normalMoved(normals, neutralNormals, k)) {
                    count++;
                }
            }
            int[] verts = new int[count];
            float[] pd = new float[count * 3];
            float[] nd = new float[count * 3];
            int m = 0;
            for (int k = 0; k < newCount; k++) {
                if (listed[k] || normalMoved(normals, neutralNormals, k)) {
                    verts[m] = k;
                    for (int c = 0; c < 3; c++) {
                        pd[m * 3 + c] = delta[k * 3 + c];
                        nd[m * 3 + c] = normals[k * 3 + c] - neutralNormals[k * 3 + c];
                    }
                    m++;
                }
            }
            targets.add(new MorphTarget(old.name(), verts, pd, nd));
        }
        List<FeaturePoint> points = new ArrayList<>();
        for (FeaturePoint fp : input.featurePoints().values()) {
            points.add(new FeaturePoint(fp.id(), newIndex[fp.vertex()]));
        }
        return new MorphMesh(reduced, targets, points);
    }

    /** Per new vertex, whether its position vertex is locked or has a closure partner. */
    private static boolean[] keptLocks(Connectivity mesh, VertexKinds kinds, int[] oldOfNew) {
        boolean[] out = new boolean[oldOfNew.length];
        for (int k = 0; k < out.length; k++) {
            int r = mesh.rep[oldOfNew[k]];
            out[k] = kinds.lock[r] != 0 || kinds.partner[r] >= 0;
        }
        return out;
    }

    /** Position vertices still in the mesh that could never be removed. */
    private static int lockedCount(Connectivity mesh, VertexKinds kinds) {
        int locked = 0;
        for (int u = 0; u < mesh.vertexCount; u++) {
            if (kinds.lock[u] != 0 && mesh.isLivePosition(u)) {
                locked++;
            }
        }
        return locked;
    }

    private static boolean normalMoved(float[] n, float[] n0, int k) {
        for (int c = 0; c < 3; c++) {
            if (Math.abs(n[k * 3 + c] - n0[k * 3 + c]) > 1e-6f) {
                return true;
            }
        }
        return false;
    }

    /**
     * A smoothing group per new vertex: wedges of one position vertex share a group when they are
     * in the same part and their input normals agree (a UV seam, not a hard edge).
     */
    private static int[] smoothingGroups(Mesh base, Compaction kept, int[] wedgeNext) {
        int[] oldOfNew = kept.oldOfNew, newIndex = kept.newIndex;
        int newCount = oldOfNew.length;
        int[] firstPart = new int[newIndex.length];
        Arrays.fill(firstPart, -1);
        for (int pi = 0; pi < kept.newParts.length; pi++) {
            for (int idx : kept.newParts[pi]) {
                int o = oldOfNew[idx];
                if (firstPart[o] < 0) {
                    firstPart[o] = pi;
                }
            }
        }
        float[] on = base.normalsView();
        int[] group = new int[newCount];
        for (int k = 0; k < newCount; k++) {
            int o = oldOfNew[k];
            group[k] = k;
            // the smallest earlier kept wedge of the same position vertex that matches
            int best = -1;
            for (int j = wedgeNext[o]; j != o; j = wedgeNext[j]) {
                if (j < o
                        && (best < 0 || j < best)
                        && newIndex[j] >= 0
                        && firstPart[j] == firstPart[o]
                        && on[3 * j] * on[3 * o]
                                        + on[3 * j + 1] * on[3 * o + 1]
                                        + on[3 * j + 2] * on[3 * o + 2]
                                >= 0.999f) {
                    best = j;
                }
            }
            if (best >= 0) {
                group[k] = group[newIndex[best]];
            }
        }
        return group;
    }

    /**
     * Area-weighted smooth normals of the reduced mesh in pose p, per new vertex; {@code fallback}
     * (the input's) for a vertex without triangles.
     */
    private static float[] poseNormals(
            PosePositions positions, int p, Compaction kept, int[] group, float[] fallback) {
        int[] oldOfNew = kept.oldOfNew;
        int newCount = oldOfNew.length;
        double[] acc = new double[newCount * 3];
        double[] n = new double[3];
        for (int[] idx : kept.newParts) {
            for (int t = 0; t < idx.length; t += 3) {
                int a = oldOfNew[idx[t]], b = oldOfNew[idx[t + 1]], c = oldOfNew[idx[t + 2]];
                double len = positions.normal(p, a, b, c, n);
                for (int k = 0; k < 3; k++) {
                    int g = group[idx[t + k]];
                    acc[g * 3] += n[0] * len;
                    acc[g * 3 + 1] += n[1] * len;
                    acc[g * 3 + 2] += n[2] * len;
                }
            }
        }
        float[] out = new float[newCount * 3];
        for (int k = 0; k < newCount; k++) {
            int g = group[k];
            double x = acc[g * 3], y = acc[g * 3 + 1], z = acc[g * 3 + 2];
            double l = Math.sqrt(x * x + y * y + z * z);
            if (l > 0) {
                out[k * 3] = (float) (x / l);
                out[k * 3 + 1] = (float) (y / l);
                out[k * 3 + 2] = (float) (z / l);
            } else {
                System.arraycopy(fallback, oldOfNew[k] * 3, out, k * 3, 3); // unused vertex
            }
        }
        return out;
    }
}
