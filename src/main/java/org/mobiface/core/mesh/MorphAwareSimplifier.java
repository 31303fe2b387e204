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
 * <p>Deterministic (ties broken on vertex indices, no hash order anywhere). Stateless and
 * thread-safe: each call works on its own arrays.
 */
public final class MorphAwareSimplifier {
    /** Prints each accepted collapse to stderr; compiles away when false. */
    static final boolean TRACE = false;

    /** Largest (vertices x poses) we accept; quadrics need 80 bytes per vertex and pose. */
    static final long MAX_VERTEX_POSES = 2_000_000L;

    /** Weight of a border plane relative to the area weight of a triangle plane (per edge²). */
    private static final double BORDER_WEIGHT = 4.0;

    /**
     * Weight of a point quadric at each vertex's own neutral position, relative to its area. It
     * breaks the ties of flat regions (all zero-error collapses) in favour of compact clusters and
     * well-shaped triangles instead of index order; small enough not to matter where there is
     * curvature.
     */
    private static final double REGULARIZATION = 1e-3;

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

        private Options(Builder b) {
            this.targetTriangles = b.targetTriangles;
            this.morphAware = b.morphAware;
            this.preserveBoundaries = b.preserveBoundaries;
            this.lockedVertices = b.lockedVertices.clone();
            this.contactTolerance = b.contactTolerance;
            this.dropDegenerateTriangles = b.dropDegenerateTriangles;
            this.dropParts = b.dropParts.clone();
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

        Result(
                MorphMesh mesh,
                int[] vertexMap,
                int targetTriangles,
                boolean reachedTarget,
                int lockedVertexCount,
                int nonManifoldEdgeCount,
                double largestCollapseError,
                String note) {
            this.mesh = mesh;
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
                    identity,
                    options.targetTriangles,
                    true,
                    0,
                    0,
                    0,
                    "input has " + base.triangleCount() + " triangles, at or below the target");
        }
        Run run = new Run(mesh, options);
        run.pos = Run.loadPoses(mesh.base(), mesh.targets());
        run.buildAdjacency();
        run.weldTexturePoles();
        float[][] normals =
                Run.sumInputNormals(
                        run.pos, run.tri, run.triAlive, run.rep, mesh.base(), mesh.targets());
        run.inputNormal = normals[0];
        run.storedNormal = normals[1];
        run.partner =
                Run.findContacts(
                        run.pos,
                        run.poses,
                        run.livePositionVertices(),
                        options.contactTolerance * run.diag,
                        run.lock);
        run.classifyVertices();
        run.computePoseQuadrics();
        run.rankEdgeCollapses();
        run.collapseEdges();
        run.compactMesh();
        return run.rebuildTargets();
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

    /** The one-ring of a position vertex: its neighbours and what kind of edge leads to each. */
    private static final class Ring {
        int size;
        int[] vertex = new int[16];
        int[] triangles = new int[16]; // how many live triangles share the edge
        int[] part = new int[16];
        int[] wedgeSelf = new int[16];
        int[] wedgeOther = new int[16];
        boolean[] forward = new boolean[16]; // self -> other in the first triangle's order
        boolean[] feature = new boolean[16];
        boolean[] open = new boolean[16]; // exactly one triangle
        int features;
        int opens;
        boolean nonManifold;

        int indexOf(int v) {
            for (int k = 0; k < size; k++) {
                if (vertex[k] == v) {
                    return k;
                }
            }
            return -1;
        }

        void add(int other, int partOf, int ws, int wo, boolean fwd) {
            int k = indexOf(other);
            if (k < 0) {
                if (size == vertex.length) {
                    int m = size * 2;
                    vertex = Arrays.copyOf(vertex, m);
                    triangles = Arrays.copyOf(triangles, m);
                    part = Arrays.copyOf(part, m);
                    wedgeSelf = Arrays.copyOf(wedgeSelf, m);
                    wedgeOther = Arrays.copyOf(wedgeOther, m);
                    forward = Arrays.copyOf(forward, m);
                    feature = Arrays.copyOf(feature, m);
                    open = Arrays.copyOf(open, m);
                }
                k = size++;
                vertex[k] = other;
                triangles[k] = 1;
                part[k] = partOf;
                wedgeSelf[k] = ws;
                wedgeOther[k] = wo;
                forward[k] = fwd;
                feature[k] = false;
                return;
            }
            triangles[k]++;
            // A second triangle on the edge: an ordinary edge only if it is the same part, the
            // same vertex indices (no UV seam) and consistently oriented (opposite direction).
            if (triangles[k] == 2
                    && (part[k] != partOf
                            || wedgeSelf[k] != ws
                            || wedgeOther[k] != wo
                            || forward[k] == fwd)) {
                feature[k] = true;
            }
        }

        void finish() {
            features = 0;
            opens = 0;
            nonManifold = false;
            for (int k = 0; k < size; k++) {
                open[k] = triangles[k] == 1;
                if (triangles[k] != 2) {
                    feature[k] = true;
                }
                if (triangles[k] > 2) {
                    nonManifold = true;
                }
                if (feature[k]) {
                    features++;
                }
                if (open[k]) {
                    opens++;
                }
            }
        }
    }

    /**
     * A collapse's wedge map: each vertex index (wedge) of the removed position vertex u goes to
     * the index of the kept vertex v it shares a triangle with, so UV seams survive the collapse.
     * Filled by the check, read by the collapse. A few entries; linear search. Not thread-safe.
     */
    private static final class WedgeMap {
        int[] from = new int[8];
        int[] to = new int[8];
        int size;

        void clear() {
            size = 0;
        }

        int find(int wedge) {
            for (int m = 0; m < size; m++) {
                if (from[m] == wedge) {
                    return m;
                }
            }
            return -1;
        }

        void add(int wedge, int into) {
            if (size == from.length) {
                from = Arrays.copyOf(from, size * 2);
                to = Arrays.copyOf(to, size * 2);
            }
            from[size] = wedge;
            to[size++] = into;
        }
    }

    /**
     * The collapse candidates: each position vertex's allowed collapses sorted by (cost, v), and a
     * binary min-heap of the vertices keyed on (cost, u) of their cheapest remaining one. Its top
     * is the minimum over every candidate in (cost, u, v) order, the order a heap of all candidates
     * would pop them in, without the stale entries that heap would keep: re-ranking a vertex
     * replaces its list ({@link #set}).
     */
    private static final class CollapseQueue {
        private final int[][] to;
        private final double[][] cost;
        private final int[] count;
        private final int[] head;
        private final int[] heap;
        private final int[] slot; // index in heap, -1 when absent
        private final int[] stamp; // the collapse count when the list was set
        private int size;

        CollapseQueue(int vertices) {
            to = new int[vertices][];
            cost = new double[vertices][];
            count = new int[vertices];
            head = new int[vertices];
            heap = new int[vertices];
            slot = new int[vertices];
            Arrays.fill(slot, -1);
            stamp = new int[vertices];
        }

        /**
         * The cost u's list gave the collapse into v, or NaN when the list lacks it or was set
         * before {@code since} (a collapse count).
         */
        double listed(int u, int v, int since) {
            if (stamp[u] < since) {
                return Double.NaN;
            }
            for (int i = 0; i < count[u]; i++) {
                if (to[u][i] == v) {
                    return cost[u][i];
                }
            }
            return Double.NaN;
        }

        boolean isEmpty() {
            return size == 0;
        }

        /**
         * Replaces u's candidates by the first n of (vs, cs), in any order, at collapse count s.
         */
        void set(int u, int[] vs, double[] cs, int n, int s) {
            stamp[u] = s;
            if (to[u] == null || to[u].length < n) {
                to[u] = new int[Math.max(n, 8)];
                cost[u] = new double[Math.max(n, 8)];
            }
            int[] t = to[u];
            double[] c = cost[u];
            for (int i = 0; i < n; i++) {
                // insertion by (cost, v): the lists are a ring long
                double ci = cs[i];
                int vi = vs[i];
                int j = i;
                while (j > 0 && (c[j - 1] > ci || (c[j - 1] == ci && t[j - 1] > vi))) {
                    t[j] = t[j - 1];
                    c[j] = c[j - 1];
                    j--;
                }
                t[j] = vi;
                c[j] = ci;
            }
            count[u] = n;
            head[u] = 0;
            update(u);
        }

        int topFrom() {
            return heap[0];
        }

        int topTo() {
            int u = heap[0];
            return to[u][head[u]];
        }

        double topCost() {
            int u = heap[0];
            return cost[u][head[u]];
        }

        /** Consumes the top candidate; its vertex's next one takes its place. */
        void advance() {
            int u = heap[0];
            head[u]++;
            update(u);
        }

        /** Puts u where its current cheapest candidate belongs, or out when it has none. */
        private void update(int u) {
            int i = slot[u];
            if (head[u] >= count[u]) {
                if (i >= 0) {
                    int last = heap[--size];
                    slot[u] = -1;
                    if (i < size) {
                        put(i, last);
                        siftDown(siftUp(i));
                    }
                }
                return;
            }
            if (i < 0) {
                i = size++;
                put(i, u);
            }
            siftDown(siftUp(i));
        }

        private int siftUp(int i) {
            int u = heap[i];
            while (i > 0) {
                int parent = (i - 1) >>> 1;
                if (!less(u, heap[parent])) {
                    break;
                }
                put(i, heap[parent]);
                i = parent;
            }
            put(i, u);
            return i;
        }

        private void put(int i, int u) {
            heap[i] = u;
            slot[u] = i;
        }

        private void siftDown(int i) {
            int u = heap[i];
            while (true) {
                int child = 2 * i + 1;
                if (child >= size) {
                    break;
                }
                if (child + 1 < size && less(heap[child + 1], heap[child])) {
                    child++;
                }
                if (!less(heap[child], u)) {
                    break;
                }
                put(i, heap[child]);
                i = child;
            }
            put(i, u);
        }

        private boolean less(int a, int b) {
            double ca = cost[a][head[a]], cb = cost[b][head[b]];
            if (ca != cb) {
                return ca < cb;
            }
            return a < b;
        }
    }

    /** The state of one simplification; stages are its methods, in pipeline order. */
    private static final class Run {
        final MorphMesh input;
        final Mesh base;
        final Options options;
        final int nv; // vertex indices
        final int poses; // neutral + targets
        final int errorPoses; // poses counted in the error (1 when target-blind)
        final double diag;
        double[] pos; // (vertex * poses + pose) * 3: a vertex's poses side by side
        float[] inputNormal; // (rep * poses + pose) * 3: summed input triangle normals per pose
        float[] storedNormal; // (vertex * poses + pose) * 3: the input's normals, 0 where inverted
        int nt;
        int[] tri; // current vertex index per corner
        int[] triPart;
        boolean[] triAlive;
        int liveTriangles;
        int dropped;
        int[] partStart;
        boolean[] droppedPart;
        int droppedPartTriangles;

        int[] rep; // the smallest vertex index with the same position in every pose
        int[] wedgeNext; // circular list of the vertices sharing a rep
        int[][] vertexTris; // by rep: live triangles touching it
        int[] vertexTriCount;
        boolean[] removed;
        int[] lock;
        int[] partner;
        int nonManifoldEdges;
        double[] quadric; // (rep * errorPoses + pose) * 10: a vertex's quadrics side by side
        double[] selfCost; // (rep * errorPoses + pose): Q_rep(x_rep), while selfCostValid[rep]
        boolean[] selfCostValid;
        int[] quadricChanged; // by rep: the collapse count after the last collapse into it
        double[] vertexArea; // by rep, neutral, for error normalisation
        final CollapseQueue queue;
        int[] candidateTo = new int[16]; // pushCandidates' scratch
        double[] candidateCost = new double[16];
        double largestError;
        int collapses;
        String note;
        final int tolerance;

        final Ring ringU = new Ring();
        final Ring ringV = new Ring();
        final Ring ringW = new Ring();
        final WedgeMap edgeWedges = new WedgeMap();
        final WedgeMap partnerWedges = new WedgeMap();

        float[] texCoords; // null, or the input's with texture poles welded
        int weldedPoles;

        int[] newIndex;
        int newCount;
        int[] oldOfNew;
        int[][] newParts;

        Run(MorphMesh input, Options options) {
            this.input = input;
            this.base = input.base();
            this.options = options;
            this.nv = base.vertexCount();
            this.poses = 1 + input.targets().size();
            this.errorPoses = options.morphAware ? poses : 1;
            this.diag = Math.max(base.boundsDiagonal(), 1e-30);
            this.tolerance = (int) Math.floor(options.targetTriangles * 0.01);
            this.queue = new CollapseQueue(nv);
        }

        /**
         * Dense positions of every pose, summed in float as a blender does (base + delta): {@code
         * (vertex * poses + pose) * 3}, pose 0 the neutral, pose t + 1 target t.
         */
        static double[] loadPoses(Mesh base, List<MorphTarget> targets) {
            float[] p = base.positionsView();
            int nv = base.vertexCount(), poses = 1 + targets.size();
            double[] pos = new double[poses * nv * 3];
            float[] scratch = p.clone();
            for (int i = 0; i < nv; i++) {
                for (int k = 0; k < 3; k++) {
                    pos[i * poses * 3 + k] = p[i * 3 + k];
                }
            }
            for (int t = 0; t < targets.size(); t++) {
                MorphTarget target = targets.get(t);
                int[] tv = target.verticesView();
                float[] d = target.positionDeltasView();
                for (int i = 0; i < tv.length; i++) {
                    for (int k = 0; k < 3; k++) {
                        scratch[tv[i] * 3 + k] = p[tv[i] * 3 + k] + d[i * 3 + k];
                    }
                }
                for (int i = 0; i < nv; i++) {
                    for (int k = 0; k < 3; k++) {
                        pos[(i * poses + t + 1) * 3 + k] = scratch[i * 3 + k];
                    }
                }
                for (int i = 0; i < tv.length; i++) {
                    for (int k = 0; k < 3; k++) {
                        scratch[tv[i] * 3 + k] = p[tv[i] * 3 + k];
                    }
                }
            }
            return pos;
        }

        /**
         * Groups vertex indices that share a position in every pose (UV seams, part borders with
         * duplicated vertices) and builds the triangle lists per position vertex.
         */
        void buildAdjacency() {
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
            rep = new int[nv];
            wedgeNext = new int[nv];
            int start = 0;
            while (start < nv) {
                int end = start + 1;
                while (end < nv && samePosition(order[start], order[end])) {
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
            partStart = new int[parts.size() + 1];
            nt = 0;
            for (int i = 0; i < parts.size(); i++) {
                partStart[i] = nt;
                nt += parts.get(i).triangleCount();
            }
            partStart[parts.size()] = nt;
            tri = new int[nt * 3];
            triPart = new int[nt];
            triAlive = new boolean[nt];
            int t = 0;
            liveTriangles = 0;
            droppedPart = new boolean[parts.size()];
            for (int pi = 0; pi < parts.size(); pi++) {
                MeshPart part = parts.get(pi);
                droppedPart[pi] = Arrays.asList(options.dropParts).contains(part.name());
                for (int k = 0; k < part.triangleCount(); k++, t++) {
                    for (int c = 0; c < 3; c++) {
                        tri[3 * t + c] = part.index(3 * k + c);
                    }
                    triPart[t] = pi;
                    // degenerate ones are left only with dropDegenerateTriangles (else refused)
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
                    } else if (triAlive[t]) {
                        liveTriangles++;
                    } else {
                        dropped++;
                    }
                }
            }
            vertexTris = new int[nv][];
            vertexTriCount = new int[nv];
            for (t = 0; t < nt; t++) {
                if (!triAlive[t]) {
                    continue;
                }
                for (int c = 0; c < 3; c++) {
                    addTriangle(rep[tri[3 * t + c]], t);
                }
            }
            removed = new boolean[nv];
            lock = new int[nv];
        }

        private boolean samePosition(int a, int b) {
            for (int p = 0; p < poses; p++) {
                for (int k = 0; k < 3; k++) {
                    if (pos[(a * poses + p) * 3 + k] != pos[(b * poses + p) * 3 + k]) {
                        return false;
                    }
                }
            }
            return true;
        }

        private void addTriangle(int r, int t) {
            int[] list = vertexTris[r];
            if (list == null) {
                list = new int[8];
                vertexTris[r] = list;
            } else if (vertexTriCount[r] == list.length) {
                list = Arrays.copyOf(list, list.length * 2);
                vertexTris[r] = list;
            }
            list[vertexTriCount[r]++] = t;
        }

        private void removeTriangle(int r, int t) {
            int[] list = vertexTris[r];
            int n = vertexTriCount[r];
            for (int k = 0; k < n; k++) {
                if (list[k] == t) {
                    list[k] = list[n - 1];
                    vertexTriCount[r] = n - 1;
                    return;
                }
            }
        }

        /**
         * Welds the wedges of texture-map poles into one. A UV sphere (or any polar or cylindrical
         * map) has, at each pole, one vertex index per triangle of the pole fan: same position in
         * every pose, same normal, the same v and a different u each. Left as they are, every edge
         * of the fan is a seam, the pole and its whole first ring are corners, and a 952- triangle
         * eyeball cannot go below about 110 triangles. The texture does not depend on u at a pole
         * (that is what makes it a pole), so the fan's wedges become one vertex with the mean u;
         * the pole and its ring are then ordinary vertices. Conditions: at least three wedges, all
         * in one part, identical normals and one texture coordinate equal in all (within 1e-6). A
         * corner where charts with different texture content meet fails the last test and stays a
         * corner.
         */
        void weldTexturePoles() {
            float[] uv = base.texCoordsView();
            float[] nrm = base.normalsView();
            int[] partOfVertex = new int[nv];
            Arrays.fill(partOfVertex, -1);
            for (int t = 0; t < nt; t++) {
                for (int c = 0; c < 3; c++) {
                    int v = tri[3 * t + c];
                    partOfVertex[v] =
                            partOfVertex[v] == -1 || partOfVertex[v] == triPart[t]
                                    ? triPart[t]
                                    : -2;
                }
            }
            int[] target = null;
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
                weldedPoles++;
            }
            if (target == null) {
                return;
            }
            for (int i = 0; i < tri.length; i++) {
                if (target[tri[i]] >= 0) {
                    tri[i] = target[tri[i]];
                }
            }
        }

        /**
         * Per pose, each position vertex's sum of the area-weighted normals of its input triangles:
         * the input surface's orientation there, from its positions and winding (not from its
         * stored normals, which a file may lack or have inverted); and the stored normals of every
         * pose where they agree with it (0 where they do not).
         *
         * @param pos every pose's positions ({@link #loadPoses})
         * @param tri the input triangles' vertex indices
         * @param triAlive which of them count
         * @param rep each vertex index's position vertex
         * @return {summed by (rep * poses + pose) * 3, stored by (vertex * poses + pose) * 3}
         */
        static float[][] sumInputNormals(
                double[] pos,
                int[] tri,
                boolean[] triAlive,
                int[] rep,
                Mesh base,
                List<MorphTarget> targets) {
            int nv = base.vertexCount(), poses = 1 + targets.size(), nt = triAlive.length;
            float[] inputNormal = new float[poses * nv * 3];
            double[] n = new double[3];
            for (int t = 0; t < nt; t++) {
                if (!triAlive[t]) {
                    continue;
                }
                for (int p = 0; p < poses; p++) {
                    double len =
                            normal(pos, poses, p, tri[3 * t], tri[3 * t + 1], tri[3 * t + 2], n);
                    for (int c = 0; c < 3; c++) {
                        int o = (rep[tri[3 * t + c]] * poses + p) * 3;
                        for (int k = 0; k < 3; k++) {
                            inputNormal[o + k] += (float) (n[k] * len);
                        }
                    }
                }
            }
            // The stored normals, per pose, where they agree with the winding (a file's normals
            // may be missing or inverted: those vertices are judged by the winding alone).
            float[] n0 = base.normalsView();
            float[] storedNormal = new float[poses * nv * 3];
            for (int i = 0; i < nv; i++) {
                for (int p = 0; p < poses; p++) {
                    System.arraycopy(n0, i * 3, storedNormal, (i * poses + p) * 3, 3);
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
            for (int p = 0; p < poses; p++) {
                for (int i = 0; i < nv; i++) {
                    int o = (i * poses + p) * 3, g = (rep[i] * poses + p) * 3;
                    double dot = 0;
                    for (int k = 0; k < 3; k++) {
                        dot += storedNormal[o + k] * inputNormal[g + k];
                    }
                    if (!(dot > 0)) {
                        storedNormal[o] = storedNormal[o + 1] = storedNormal[o + 2] = 0;
                    }
                }
            }
            return new float[][] {inputNormal, storedNormal};
        }

        /** The position vertices with live triangles, ascending. */
        int[] livePositionVertices() {
            int n = 0;
            for (int i = 0; i < nv; i++) {
                if (rep[i] == i && vertexTriCount[i] > 0) {
                    n++;
                }
            }
            int[] list = new int[n];
            n = 0;
            for (int i = 0; i < nv; i++) {
                if (rep[i] == i && vertexTriCount[i] > 0) {
                    list[n++] = i;
                }
            }
            return list;
        }

        /**
         * Finds vertex pairs that meet in some pose but are distinct position vertices (closures).
         * A sweep along a skewed axis per pose; pairs with more than one partner are locked.
         *
         * @param pos every pose's positions, as {@link #loadPoses} makes them
         * @param list the position vertices to pair (ascending)
         * @param tol the contact distance, model units (0 or less: no contacts)
         * @param lock per vertex index, read and written: {@code LOCK_CONTACT} is or-ed into the
         *     vertices of a contact group
         * @return each vertex's partner, -1 for none
         */
        static int[] findContacts(double[] pos, int poses, int[] list, double tol, int[] lock) {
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
            for (int p = 0; p < poses; p++) {
                for (int k = 0; k < reps; k++) {
                    int v = list[k];
                    int o = (v * poses + p) * 3;
                    key[k] = pos[o] + 0.71 * pos[o + 1] + 0.37 * pos[o + 2];
                    order[k] = k;
                }
                sortByKey(order, sortScratch, key, 0, reps);
                double reach = tol * 2.08;
                for (int a = 0; a < reps; a++) {
                    int ia = order[a];
                    int va = list[ia];
                    for (int b = a + 1;
                            b < reps && key[order[b]] - key[ia] <= reach && !overflow[va];
                            b++) {
                        int vb = list[order[b]];
                        int oa = (va * poses + p) * 3, ob = (vb * poses + p) * 3;
                        double dx = pos[oa] - pos[ob];
                        double dy = pos[oa + 1] - pos[ob + 1];
                        double dz = pos[oa + 2] - pos[ob + 2];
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
         * Sorts order[from, to) by (key, index) as {@code Double.compare} orders keys: a stable
         * merge sort on primitives (the entries start in index order, so ties stay by index).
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
         * sides, or inconsistently oriented): none is an interior vertex; exactly two is a vertex
         * on a seam, part border or open border (the three are treated alike: it moves only along
         * them); any other number is a corner and locked. Also locked: user locks, feature-point
         * vertices, ends of non-manifold edges and bow-tie vertices. The kinds are re-derived from
         * the live triangles whenever a vertex is ranked, so they stay right as collapses change
         * the mesh.
         */
        void classifyVertices() {
            for (int v : options.lockedVertices) {
                lock[rep[v]] |= LOCK_USER;
            }
            for (FeaturePoint fp : input.featurePoints().values()) {
                lock[rep[fp.vertex()]] |= LOCK_FEATURE_POINT;
            }
            for (int u = 0; u < nv; u++) {
                if (rep[u] != u || vertexTriCount[u] == 0) {
                    continue;
                }
                ring(u, ringU);
                if (ringU.nonManifold) {
                    lock[u] |= LOCK_NON_MANIFOLD;
                    for (int k = 0; k < ringU.size; k++) {
                        if (ringU.triangles[k] > 2) {
                            lock[ringU.vertex[k]] |= LOCK_NON_MANIFOLD;
                            if (u < ringU.vertex[k]) {
                                nonManifoldEdges++;
                            }
                        }
                    }
                }
                if ((ringU.features != 0 && ringU.features != 2) || !singleFan(u)) {
                    lock[u] |= LOCK_COMPLEX;
                }
            }
        }

        /** Whether the triangles around u form one edge-connected fan (no bow-tie vertex). */
        private boolean singleFan(int u) {
            int n = vertexTriCount[u];
            int[] list = vertexTris[u];
            int[] group = new int[n];
            for (int k = 0; k < n; k++) {
                group[k] = k;
            }
            boolean merged = true;
            while (merged) {
                merged = false;
                for (int a = 0; a < n; a++) {
                    for (int b = a + 1; b < n; b++) {
                        if (group[a] != group[b] && shareEdgeAt(u, list[a], list[b])) {
                            int g = Math.min(group[a], group[b]);
                            group[a] = g;
                            group[b] = g;
                            merged = true;
                        }
                    }
                }
            }
            for (int k = 1; k < n; k++) {
                if (group[k] != group[0]) {
                    return false;
                }
            }
            return true;
        }

        private boolean shareEdgeAt(int u, int t1, int t2) {
            for (int c1 = 0; c1 < 3; c1++) {
                int r1 = rep[tri[3 * t1 + c1]];
                if (r1 == u) {
                    continue;
                }
                for (int c2 = 0; c2 < 3; c2++) {
                    if (rep[tri[3 * t2 + c2]] == r1) {
                        return true;
                    }
                }
            }
            return false;
        }

        /** Fills {@code r} with the one-ring of position vertex u from its live triangles. */
        private void ring(int u, Ring r) {
            r.size = 0;
            int[] list = vertexTris[u];
            for (int k = 0; k < vertexTriCount[u]; k++) {
                int t = list[k];
                int c = cornerOf(t, u);
                int self = tri[3 * t + c];
                int next = tri[3 * t + (c + 1) % 3];
                int prev = tri[3 * t + (c + 2) % 3];
                r.add(rep[next], triPart[t], self, next, true);
                r.add(rep[prev], triPart[t], self, prev, false);
            }
            r.finish();
        }

        private int cornerOf(int t, int r) {
            for (int c = 0; c < 3; c++) {
                if (rep[tri[3 * t + c]] == r) {
                    return c;
                }
            }
            return -1;
        }

        /**
         * Per pose (all poses when morph-aware, the neutral only otherwise): area-weighted plane
         * quadrics of the triangles, constraint planes on feature edges, and the tie-breaking point
         * quadric in the neutral.
         *
         * <p>Garland-Heckbert: for a plane n·x + d = 0 (|n| = 1) the squared distance of x is x̄ᵀ K
         * x̄ with K = [n nᵀ, n d; n dᵀ, d²], x̄ = (x, 1); K is stored as its 10 distinct
         * coefficients and summed per vertex, weighted by the triangle's area.
         */
        void computePoseQuadrics() {
            quadric = new double[errorPoses * nv * 10];
            selfCost = new double[errorPoses * nv];
            selfCostValid = new boolean[nv];
            quadricChanged = new int[nv];
            vertexArea = new double[nv];
            double[] n = new double[3];
            double[] partWeight = new double[base.parts().size()];
            for (int i = 0; i < partWeight.length; i++) {
                partWeight[i] = options.partWeight(base.parts().get(i).name());
            }
            for (int t = 0; t < nt; t++) {
                for (int p = 0; p < errorPoses; p++) {
                    int a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
                    double len = normal(p, a, b, c, n);
                    if (len == 0) {
                        continue;
                    }
                    double area = len / 2;
                    double d = -(n[0] * px(p, a) + n[1] * py(p, a) + n[2] * pz(p, a));
                    for (int k = 0; k < 3; k++) {
                        addPlane(
                                p,
                                rep[tri[3 * t + k]],
                                n[0],
                                n[1],
                                n[2],
                                d,
                                area * partWeight[triPart[t]]);
                    }
                    if (p == 0) {
                        for (int k = 0; k < 3; k++) {
                            vertexArea[rep[tri[3 * t + k]]] += area / 3;
                        }
                    }
                }
            }
            // Constraint planes along feature edges: through the edge, perpendicular to each of
            // its triangles, weighted by edge length² so they scale like the area terms.
            for (int u = 0; u < nv; u++) {
                if (rep[u] != u || vertexTriCount[u] == 0) {
                    continue;
                }
                ring(u, ringV);
                if (ringV.features == 0) {
                    continue;
                }
                for (int k = 0; k < vertexTriCount[u]; k++) {
                    int t = vertexTris[u][k];
                    int c = cornerOf(t, u);
                    int a = tri[3 * t + c];
                    int b = tri[3 * t + (c + 1) % 3];
                    int w = rep[b];
                    int e = ringV.indexOf(w);
                    if (e < 0 || !ringV.feature[e]) {
                        continue;
                    }
                    if (ringV.open[e] && !options.preserveBoundaries) {
                        continue;
                    }
                    for (int p = 0; p < errorPoses; p++) {
                        if (normal(p, tri[3 * t], tri[3 * t + 1], tri[3 * t + 2], n) == 0) {
                            continue;
                        }
                        double ex = px(p, b) - px(p, a), ey = py(p, b) - py(p, a);
                        double ez = pz(p, b) - pz(p, a);
                        double mx = ey * n[2] - ez * n[1];
                        double my = ez * n[0] - ex * n[2];
                        double mz = ex * n[1] - ey * n[0];
                        double ml = Math.sqrt(mx * mx + my * my + mz * mz);
                        if (ml == 0) {
                            continue;
                        }
                        mx /= ml;
                        my /= ml;
                        mz /= ml;
                        double d = -(mx * px(p, a) + my * py(p, a) + mz * pz(p, a));
                        double weight =
                                BORDER_WEIGHT
                                        * (ex * ex + ey * ey + ez * ez)
                                        * partWeight[triPart[t]];
                        addPlane(p, u, mx, my, mz, d, weight);
                        addPlane(p, w, mx, my, mz, d, weight);
                    }
                }
            }
            for (int u = 0; u < nv; u++) {
                if (rep[u] != u) {
                    continue;
                }
                double w = REGULARIZATION * vertexArea[u];
                double x = px(0, u), y = py(0, u), z = pz(0, u);
                int q = u * errorPoses * 10;
                quadric[q] += w;
                quadric[q + 1] += w;
                quadric[q + 2] += w;
                quadric[q + 6] -= w * x;
                quadric[q + 7] -= w * y;
                quadric[q + 8] -= w * z;
                quadric[q + 9] += w * (x * x + y * y + z * z);
            }
        }

        private void addPlane(int p, int r, double a, double b, double c, double d, double w) {
            int q = (r * errorPoses + p) * 10;
            quadric[q] += w * a * a;
            quadric[q + 1] += w * b * b;
            quadric[q + 2] += w * c * c;
            quadric[q + 3] += w * a * b;
            quadric[q + 4] += w * a * c;
            quadric[q + 5] += w * b * c;
            quadric[q + 6] += w * a * d;
            quadric[q + 7] += w * b * d;
            quadric[q + 8] += w * c * d;
            quadric[q + 9] += w * d * d;
        }

        /**
         * (Q_u + Q_v)(x_v) summed over the error poses: the Garland-Heckbert collapse cost.
         * Q_v(x_v) depends on v alone and is kept per pose until v's quadric changes ({@link
         * #apply}).
         */
        private double collapseCost(int u, int v) {
            if (!selfCostValid[v]) {
                for (int p = 0; p < errorPoses; p++) {
                    int q = (v * errorPoses + p) * 10, o = (v * poses + p) * 3;
                    selfCost[v * errorPoses + p] = quadricAt(q, pos[o], pos[o + 1], pos[o + 2]);
                }
                selfCostValid[v] = true;
            }
            double sum = 0;
            for (int p = 0; p < errorPoses; p++) {
                int o = (v * poses + p) * 3;
                double e = 0;
                e += quadricAt((u * errorPoses + p) * 10, pos[o], pos[o + 1], pos[o + 2]);
                e += selfCost[v * errorPoses + p];
                sum += Math.max(e, 0);
            }
            return sum;
        }

        /** The quadric at {@code q} evaluated at (x, y, z). */
        private double quadricAt(int q, double x, double y, double z) {
            return quadric[q] * x * x
                    + quadric[q + 1] * y * y
                    + quadric[q + 2] * z * z
                    + 2
                            * (quadric[q + 3] * x * y
                                    + quadric[q + 4] * x * z
                                    + quadric[q + 5] * y * z
                                    + quadric[q + 6] * x
                                    + quadric[q + 7] * y
                                    + quadric[q + 8] * z)
                    + quadric[q + 9];
        }

        private double px(int p, int i) {
            return pos[(i * poses + p) * 3];
        }

        private double py(int p, int i) {
            return pos[(i * poses + p) * 3 + 1];
        }

        private double pz(int p, int i) {
            return pos[(i * poses + p) * 3 + 2];
        }

        /** Writes the unit normal of (a, b, c) in pose p into n and returns |cross|, or 0. */
        private double normal(int p, int a, int b, int c, double[] n) {
            return normal(pos, poses, p, a, b, c, n);
        }

        private static double normal(
                double[] pos, int poses, int p, int a, int b, int c, double[] n) {
            int ia = (a * poses + p) * 3, ib = (b * poses + p) * 3, ic = (c * poses + p) * 3;
            double ux = pos[ib] - pos[ia], uy = pos[ib + 1] - pos[ia + 1];
            double uz = pos[ib + 2] - pos[ia + 2];
            double vx = pos[ic] - pos[ia], vy = pos[ic + 1] - pos[ia + 1];
            double vz = pos[ic + 2] - pos[ia + 2];
            double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
            double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
            if (len == 0) {
                return 0;
            }
            n[0] = nx / len;
            n[1] = ny / len;
            n[2] = nz / len;
            return len;
        }

        /** Pushes every allowed collapse of every position vertex. */
        void rankEdgeCollapses() {
            for (int u = 0; u < nv; u++) {
                if (rep[u] == u && vertexTriCount[u] > 0) {
                    pushCandidates(u);
                }
            }
        }

        /**
         * The collapses u may take: an interior vertex into any neighbour; a vertex on a seam, part
         * border or open border (exactly two feature edges) only along them; locked and corner
         * vertices none. A partnered vertex only into a partnered neighbour, with its partner
         * following (the cost counts both).
         */
        private void pushCandidates(int u) {
            int n = 0;
            if (!removed[u] && lock[u] == 0) {
                ring(u, ringU);
                if (ringU.features == 0 || ringU.features == 2) {
                    for (int k = 0; k < ringU.size; k++) {
                        if (ringU.features == 2 && !ringU.feature[k]) {
                            continue;
                        }
                        int v = ringU.vertex[k];
                        int pu = partner[u], pv = pu >= 0 ? partner[v] : -1;
                        if (pu >= 0
                                && (pv < 0 || pv == u || pv == pu || removed[pu] || removed[pv])) {
                            continue;
                        }
                        // The cost depends on the quadrics of u, v and their partners alone: u's
                        // previous list still has it when none of them changed since.
                        int since =
                                Math.max(
                                        Math.max(quadricChanged[u], quadricChanged[v]),
                                        pu >= 0
                                                ? Math.max(quadricChanged[pu], quadricChanged[pv])
                                                : 0);
                        double cost = queue.listed(u, v, since);
                        if (Double.isNaN(cost)) {
                            cost = collapseCost(u, v);
                            if (pu >= 0) {
                                cost += collapseCost(pu, pv);
                            }
                        }
                        if (n == candidateTo.length) {
                            candidateTo = Arrays.copyOf(candidateTo, 2 * n);
                            candidateCost = Arrays.copyOf(candidateCost, 2 * n);
                        }
                        candidateTo[n] = v;
                        candidateCost[n++] = cost;
                    }
                }
            }
            queue.set(u, candidateTo, candidateCost, n, collapses);
        }

        /**
         * Takes collapses cheapest first and applies the valid ones until the budget is met. A
         * vertex whose neighbourhood or quadric changed was re-ranked (its list replaced); a
         * candidate found invalid is dropped until then. Collapses that would undershoot the budget
         * by more than the tolerance are skipped, so the count lands within it.
         */
        void collapseEdges() {
            int target = options.targetTriangles;
            int low = target - tolerance;
            while (liveTriangles > target && !queue.isEmpty()) {
                int u = queue.topFrom(), v = queue.topTo();
                double cost = queue.topCost();
                queue.advance();
                if (removed[u] || removed[v]) {
                    continue;
                }
                int pu = partner[u];
                int pv = pu >= 0 ? partner[v] : -1;
                if (!canCollapse(u, v, edgeWedges)) {
                    continue;
                }
                int removes = trianglesOnEdge(u, v);
                if (pu >= 0) {
                    if (pv < 0 || removed[pu] || removed[pv] || !independent(u, v, pu, pv)) {
                        continue;
                    }
                    if (!canCollapse(pu, pv, partnerWedges)) {
                        continue;
                    }
                    removes += trianglesOnEdge(pu, pv);
                }
                if (liveTriangles - removes < low) {
                    continue;
                }
                // The pairs are independent (no shared ring), so collapsing (u, v) leaves the
                // partner's triangles and thus its wedge map as canCollapse found them.
                apply(u, v, edgeWedges);
                pushCandidates(u); // removed: no candidates left
                if (pu >= 0) {
                    apply(pu, pv, partnerWedges);
                    pushCandidates(pu);
                }
                double covered = vertexArea[v] + (pu >= 0 ? vertexArea[pv] : 0);
                largestError =
                        Math.max(
                                largestError,
                                Math.sqrt(cost / Math.max(covered, 1e-300) / errorPoses));
                collapses++;
                if (TRACE) {
                    System.err.printf(
                            "collapse %d -> %d (partner %d -> %d) cost %.3g, %d triangles left%n",
                            u, v, pu, pv, cost, liveTriangles);
                }
                refresh(v);
                if (pu >= 0) {
                    refresh(pv);
                }
            }
            String drop =
                    dropped == 0 ? "" : " (" + dropped + " degenerate input triangles dropped)";
            if (droppedPart.length > 0 && droppedPartTriangles > 0) {
                StringBuilder names = new StringBuilder();
                for (int pi = 0; pi < droppedPart.length; pi++) {
                    if (droppedPart[pi]) {
                        names.append(names.length() == 0 ? "" : ", ")
                                .append(base.parts().get(pi).name());
                    }
                }
                drop += " (parts left out: " + names + ")";
            }
            if (Math.abs(liveTriangles - target) <= tolerance) {
                note =
                        liveTriangles
                                + " triangles for a target of "
                                + target
                                + " after "
                                + collapses
                                + " collapses"
                                + drop;
            } else {
                note =
                        "best effort: stopped at "
                                + liveTriangles
                                + " triangles for a target of "
                                + target
                                + "; every remaining collapse is blocked by locked vertices,"
                                + " borders, seams, closures or fold checks"
                                + drop;
            }
        }

        /** Re-ranks the kept vertex, its ring and their partners after a collapse into v. */
        private void refresh(int v) {
            ring(v, ringW);
            int n = ringW.size;
            int[] around = Arrays.copyOf(ringW.vertex, n + 1);
            around[n] = v;
            Arrays.sort(around);
            for (int w : around) {
                bump(w);
                if (partner[w] >= 0) {
                    bump(partner[w]);
                }
            }
        }

        private void bump(int w) {
            pushCandidates(w);
        }

        private int trianglesOnEdge(int u, int v) {
            int n = 0;
            for (int k = 0; k < vertexTriCount[u]; k++) {
                if (cornerOf(vertexTris[u][k], v) >= 0) {
                    n++;
                }
            }
            return n;
        }

        /** A coupled collapse must not touch the other pair's neighbourhood. */
        private boolean independent(int u, int v, int pu, int pv) {
            if (pu == u || pu == v || pv == u || pv == v) {
                return false;
            }
            ring(u, ringU);
            ring(v, ringV);
            return ringU.indexOf(pu) < 0
                    && ringU.indexOf(pv) < 0
                    && ringV.indexOf(pu) < 0
                    && ringV.indexOf(pv) < 0;
        }

        /**
         * Whether u may collapse into v now: direction allowed by the vertex kinds, the link
         * condition (every common neighbour is the apex of a triangle on the edge), no apex left
         * with too few edges, a consistent wedge map, and no triangle of u's fan degenerate or
         * turned over in any pose. A check: it changes nothing of the mesh or the queue; it writes
         * only the ring scratch and {@code wedges}, which receives u's wedge map for {@link #apply}
         * (valid when it returns true).
         */
        private boolean canCollapse(int u, int v, WedgeMap wedges) {
            if (lock[u] != 0) {
                return false;
            }
            ring(u, ringU);
            int e = ringU.indexOf(v);
            if (e < 0 || (ringU.features != 0 && ringU.features != 2)) {
                return false;
            }
            if (ringU.features == 2 && !ringU.feature[e]) {
                return false;
            }
            ring(v, ringV);
            for (int k = 0; k < ringU.size; k++) {
                int w = ringU.vertex[k];
                if (w == v || ringV.indexOf(w) < 0) {
                    continue;
                }
                if (!isApex(u, v, w)) {
                    return false;
                }
                ring(w, ringW);
                if (ringW.size <= 2 || (ringW.size <= 3 && ringW.opens == 0)) {
                    return false;
                }
            }
            // Wedge map: each vertex index of u goes to the index of v it shares a triangle with.
            wedges.clear();
            int[] list = vertexTris[u];
            for (int k = 0; k < vertexTriCount[u]; k++) {
                int t = list[k];
                int cv = cornerOf(t, v);
                if (cv < 0) {
                    continue;
                }
                int from = tri[3 * t + cornerOf(t, u)];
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
            for (int k = 0; k < vertexTriCount[u]; k++) {
                int t = list[k];
                if (cornerOf(t, v) >= 0) {
                    continue;
                }
                int c = cornerOf(t, u);
                if (wedges.find(tri[3 * t + c]) < 0) {
                    return false; // a sector of u that does not reach the edge
                }
                int a = tri[3 * t + (c + 1) % 3];
                int b = tri[3 * t + (c + 2) % 3];
                int vw = wedges.to[wedges.find(tri[3 * t + c])];
                for (int p = 0; p < poses; p++) {
                    if (turnsOver(p, u, v, a, b, minCross) || facesAway(p, vw, a, b)) {
                        return false;
                    }
                }
            }
            return true;
        }

        private boolean isApex(int u, int v, int w) {
            for (int k = 0; k < vertexTriCount[u]; k++) {
                int t = vertexTris[u][k];
                if (cornerOf(t, v) >= 0 && cornerOf(t, w) >= 0) {
                    return true;
                }
            }
            return false;
        }

        /**
         * Whether triangle (v, a, b) faces away from the input surface in pose p: its normal
         * against the sum of the input's vertex normals at its three corners. The turn check above
         * compares a collapse with the triangle before it, which is already simplified; a long run
         * of small turns can add up to a triangle that faces backwards (seen on the default head's
         * ear at 922 triangles). This compares with the input itself.
         */
        private boolean facesAway(int p, int v, int a, int b) {
            double ax = px(p, a), ay = py(p, a), az = pz(p, a);
            double bx = px(p, b) - ax, by = py(p, b) - ay, bz = pz(p, b) - az;
            double vx = px(p, v) - ax, vy = py(p, v) - ay, vz = pz(p, v) - az;
            double nx = by * vz - bz * vy, ny = bz * vx - bx * vz, nz = bx * vy - by * vx;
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
        private boolean turnsOver(int p, int u, int v, int a, int b, double minCross) {
            double ax = px(p, a), ay = py(p, a), az = pz(p, a);
            double bx = px(p, b) - ax, by = py(p, b) - ay, bz = pz(p, b) - az;
            double ux = px(p, u) - ax, uy = py(p, u) - ay, uz = pz(p, u) - az;
            double vx = px(p, v) - ax, vy = py(p, v) - ay, vz = pz(p, v) - az;
            // normal of (u, a, b) = (a - u) x (b - u) = (b - a) x (u - a)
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

        /**
         * Removes position vertex u into v by the wedge map canCollapse made, and sums quadrics.
         */
        private void apply(int u, int v, WedgeMap wedges) {
            int[] list = vertexTris[u];
            int n = vertexTriCount[u];
            for (int k = 0; k < n; k++) {
                int t = list[k];
                if (cornerOf(t, v) >= 0) {
                    triAlive[t] = false;
                    liveTriangles--;
                    for (int c = 0; c < 3; c++) {
                        int r = rep[tri[3 * t + c]];
                        if (r != u) {
                            removeTriangle(r, t);
                        }
                    }
                } else {
                    int c = cornerOf(t, u);
                    tri[3 * t + c] = wedges.to[wedges.find(tri[3 * t + c])];
                    addTriangle(v, t);
                }
            }
            vertexTriCount[u] = 0;
            removed[u] = true;
            for (int p = 0; p < errorPoses; p++) {
                int qu = (u * errorPoses + p) * 10, qv = (v * errorPoses + p) * 10;
                for (int k = 0; k < 10; k++) {
                    quadric[qv + k] += quadric[qu + k];
                }
            }
            selfCostValid[v] = false;
            quadricChanged[v] = collapses + 1;
            vertexArea[v] += vertexArea[u];
        }

        /** New vertex numbering (old order kept) and the parts' surviving triangles. */
        void compactMesh() {
            boolean[] keep = new boolean[nv];
            for (int t = 0; t < nt; t++) {
                if (triAlive[t]) {
                    for (int c = 0; c < 3; c++) {
                        keep[tri[3 * t + c]] = true;
                    }
                }
            }
            for (FeaturePoint fp : input.featurePoints().values()) {
                keep[fp.vertex()] = true;
            }
            for (int v : options.lockedVertices) {
                keep[v] = true;
            }
            newIndex = new int[nv];
            oldOfNew = new int[nv];
            newCount = 0;
            for (int i = 0; i < nv; i++) {
                if (keep[i]) {
                    oldOfNew[newCount] = i;
                    newIndex[i] = newCount++;
                } else {
                    newIndex[i] = -1;
                }
            }
            oldOfNew = Arrays.copyOf(oldOfNew, newCount);
            int parts = base.parts().size();
            newParts = new int[parts][];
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
        }

        /**
         * The reduced neutral and targets: kept vertices keep their positions, texture coordinates
         * and position deltas exactly; normals are recomputed per pose from the reduced triangles
         * (area-weighted, smooth across UV seams within a part where the input normals agreed) and
         * stored as deltas from the recomputed neutral normals.
         */
        Result rebuildTargets() {
            float[] oldPos = base.positionsView();
            float[] oldUv = texCoords != null ? texCoords : base.texCoordsView();
            float[] positions = new float[newCount * 3];
            float[] uvs = new float[newCount * 2];
            for (int k = 0; k < newCount; k++) {
                int o = oldOfNew[k];
                System.arraycopy(oldPos, o * 3, positions, k * 3, 3);
                System.arraycopy(oldUv, o * 2, uvs, k * 2, 2);
            }
            int[] smooth = smoothingGroups();
            float[] neutralNormals = poseNormals(0, smooth);
            List<MeshPart> parts = new ArrayList<>();
            for (int pi = 0; pi < newParts.length; pi++) {
                MeshPart old = base.parts().get(pi);
                if (droppedPart[pi]) {
                    continue;
                }
                parts.add(new MeshPart(old.name(), old.material(), newParts[pi]));
            }
            Mesh reduced =
                    new Mesh(
                            positions,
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
                float[] normals = poseNormals(ti + 1, smooth);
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
            int locked = 0;
            for (int u = 0; u < nv; u++) {
                if (rep[u] == u && lock[u] != 0 && vertexTriCount[u] > 0) {
                    locked++;
                }
            }
            int triangles = reduced.triangleCount();
            return new Result(
                    new MorphMesh(reduced, targets, points),
                    newIndex.clone(),
                    options.targetTriangles,
                    Math.abs(triangles - options.targetTriangles) <= tolerance,
                    locked,
                    nonManifoldEdges,
                    largestError,
                    note);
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
         * A smoothing group per new vertex: wedges of one position vertex share a group when they
         * are in the same part and their input normals agree (a UV seam, not a hard edge).
         */
        private int[] smoothingGroups() {
            int[] firstPart = new int[nv];
            Arrays.fill(firstPart, -1);
            for (int pi = 0; pi < newParts.length; pi++) {
                for (int idx : newParts[pi]) {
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

        /** Area-weighted smooth normals of the reduced mesh in pose p, per new vertex. */
        private float[] poseNormals(int p, int[] group) {
            double[] acc = new double[newCount * 3];
            double[] n = new double[3];
            for (int[] idx : newParts) {
                for (int t = 0; t < idx.length; t += 3) {
                    int a = oldOfNew[idx[t]], b = oldOfNew[idx[t + 1]], c = oldOfNew[idx[t + 2]];
                    double len = normal(p, a, b, c, n);
                    for (int k = 0; k < 3; k++) {
                        int g = group[idx[t + k]];
                        acc[g * 3] += n[0] * len;
                        acc[g * 3 + 1] += n[1] * len;
                        acc[g * 3 + 2] += n[2] * len;
                    }
                }
            }
            float[] out = new float[newCount * 3];
            float[] fallback = base.normalsView();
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
}
