package org.mobiface.core.mesh;

/**
 * The grid of a UV sphere or ellipsoid, for test fixtures: positions, normals, texture coordinates
 * and triangle indices, and nothing else (parts, materials, targets and feature points are each
 * fixture's own business). Every test model that is "a ball" is built here, so the fixtures differ
 * only in the choices below, each named once.
 *
 * <p>The grid has {@code rings} bands from the first pole (ring 0) to the second (ring {@code
 * rings}) and {@code segments} columns around, the seam column {@code segments} repeating column 0
 * with the same position and normal but u = 1, as a textured head's seam does. For ring r and
 * segment s, theta = pi·r/rings and phi = 2·pi·(s mod segments)/segments; the unit direction is
 * cos(theta) along the pole axis and sin(theta)·(cos(phi), sin(phi)) across it (see {@link Axis}
 * for which axes). A vertex is at {@code centre + radii · direction}, its normal is the ellipsoid's
 * (the direction divided by the radii, normalised), u = s/segments and v runs from 0 at the
 * negative end of the pole axis to 1 at the positive end. Vertices are numbered ring by ring (see
 * {@link Grid#vertex}).
 *
 * <p>Each grid quad with corners a = (r, s), b = (r, s+1), c = (r+1, s), d = (r+1, s+1) gives
 * triangles (a, c, b) and (b, c, d), or both with the last two corners swapped, whichever {@link
 * Facing} asks for; triangles are listed ring by ring. radii · direction is computed in double and
 * rounded to float, then the float centre is added in float; normals are rounded once.
 *
 * <p>Not thread-safe while configured; {@link #build} returns fresh arrays each time.
 */
public final class UvSphere {
    /** Where ring 0 lies, and the plane the segments turn in (phi = 0 is always +X). */
    public enum Axis {
        /** Ring 0 at +Y; phi turns from +X towards +Z. */
        PLUS_Y,
        /** Ring 0 at -Y; phi turns from +X towards +Z. */
        MINUS_Y,
        /** Ring 0 at +Z; phi turns from +X towards +Y. */
        PLUS_Z
    }

    /** What the first and last rings are. */
    public enum Poles {
        /**
         * Rings 0 and {@code rings} are full rows of {@code segments + 1} vertices placed by the
         * formula (so the second pole row is a ring of radius about 1e-16, not a point), and every
         * quad gives two triangles, the pole ones of zero area: the plain grid a naive exporter
         * writes, 2·rings·segments triangles.
         */
        DEGENERATE,
        /**
         * Full pole rows (one vertex per u), each placed exactly on the axis; the zero-area pole
         * triangles are left out, so the surface is closed once positions are welded.
         */
        PINCHED,
        /**
         * One vertex per pole (u = 0) shared by its whole fan; the zero-area pole triangles are
         * left out. A closed surface by index, with the UV seam as its only split.
         */
        SHARED
    }

    /** Which side the triangles are counter-clockwise seen from. */
    public enum Facing {
        OUTWARD,
        INWARD
    }

    /** The built grid; arrays are the caller's. */
    public static final class Grid {
        public final float[] positions;
        public final float[] normals;
        public final float[] texCoords;

        /** Three indices per triangle, ring by ring. */
        public final int[] triangles;

        private final int rings;
        private final int segments;
        private final boolean shared;
        private final int[] ringStart; // first index (into triangles) of each ring's quads

        private Grid(UvSphere s, float[] p, float[] n, float[] uv, int[] tris, int[] ringStart) {
            this.rings = s.rings;
            this.segments = s.segments;
            this.shared = s.poles == Poles.SHARED;
            this.positions = p;
            this.normals = n;
            this.texCoords = uv;
            this.triangles = tris;
            this.ringStart = ringStart;
        }

        public int vertexCount() {
            return positions.length / 3;
        }

        /** The vertex of ring r, segment s (0 ≤ s ≤ segments; a shared pole for any s). */
        public int vertex(int r, int s) {
            return UvSphere.vertex(r, s, rings, segments, shared);
        }

        /** The triangles of the quads in rings [fromRing, toRing), in order. */
        public int[] triangles(int fromRing, int toRing) {
            return java.util.Arrays.copyOfRange(triangles, ringStart[fromRing], ringStart[toRing]);
        }
    }

    private final int rings;
    private final int segments;
    private float cx;
    private float cy;
    private float cz;
    private float rx = 1f;
    private float ry = 1f;
    private float rz = 1f;
    private Axis axis = Axis.PLUS_Y;
    private Poles poles = Poles.PINCHED;
    private Facing facing = Facing.OUTWARD;

    private UvSphere(int rings, int segments) {
        if (rings < 2 || segments < 3) {
            throw new IllegalArgumentException(
                    "a UV sphere needs rings >= 2 and segments >= 3, not "
                            + rings
                            + "x"
                            + segments);
        }
        this.rings = rings;
        this.segments = segments;
    }

    /**
     * A unit sphere at the origin, ring 0 at +Y, pinched poles, facing outward, until told
     * otherwise.
     */
    public static UvSphere of(int rings, int segments) {
        return new UvSphere(rings, segments);
    }

    public UvSphere centre(float x, float y, float z) {
        cx = x;
        cy = y;
        cz = z;
        return this;
    }

    public UvSphere radius(float r) {
        return radii(r, r, r);
    }

    public UvSphere radii(float x, float y, float z) {
        rx = x;
        ry = y;
        rz = z;
        return this;
    }

    public UvSphere firstPole(Axis a) {
        axis = a;
        return this;
    }

    public UvSphere poles(Poles p) {
        poles = p;
        return this;
    }

    public UvSphere facing(Facing f) {
        facing = f;
        return this;
    }

    public Grid build() {
        boolean shared = poles == Poles.SHARED;
        int cols = segments + 1;
        int n = shared ? (rings - 1) * cols + 2 : (rings + 1) * cols;
        float[] p = new float[3 * n];
        float[] nn = new float[3 * n];
        float[] uv = new float[2 * n];
        double[] d = new double[3];
        for (int r = 0; r <= rings; r++) {
            boolean pole = r == 0 || r == rings;
            double theta = Math.PI * r / rings;
            double along = Math.cos(theta);
            double across = Math.sin(theta);
            boolean onAxis = pole && poles != Poles.DEGENERATE;
            for (int s = 0; s <= segments; s++) {
                if (pole && shared && s > 0) {
                    break;
                }
                double phi = 2 * Math.PI * (s % segments) / segments;
                if (onAxis) {
                    direction(along, 0, 0, d);
                } else {
                    direction(along, across * Math.cos(phi), across * Math.sin(phi), d);
                }
                int v = vertex(r, s, rings, segments, shared);
                p[3 * v] = cx + (float) (rx * d[0]);
                p[3 * v + 1] = cy + (float) (ry * d[1]);
                p[3 * v + 2] = cz + (float) (rz * d[2]);
                double gx = d[0] / rx, gy = d[1] / ry, gz = d[2] / rz;
                double len = Math.sqrt(gx * gx + gy * gy + gz * gz);
                nn[3 * v] = (float) (gx / len);
                nn[3 * v + 1] = (float) (gy / len);
                nn[3 * v + 2] = (float) (gz / len);
                uv[2 * v] = (float) s / segments;
                uv[2 * v + 1] = axis == Axis.MINUS_Y ? (float) r / rings : 1f - (float) r / rings;
            }
        }
        // (a, c, b) faces outward where the frame (phi = 0, phi = pi/2, ring 0) is right-handed.
        boolean rightHanded = axis != Axis.PLUS_Y;
        boolean swap = rightHanded != (facing == Facing.OUTWARD);
        boolean skipPoles = poles != Poles.DEGENERATE;
        int[] tris = new int[6 * rings * segments];
        int[] ringStart = new int[rings + 1];
        int k = 0;
        for (int r = 0; r < rings; r++) {
            ringStart[r] = k;
            for (int s = 0; s < segments; s++) {
                int a = vertex(r, s, rings, segments, shared);
                int b = vertex(r, s + 1, rings, segments, shared);
                int c = vertex(r + 1, s, rings, segments, shared);
                int e = vertex(r + 1, s + 1, rings, segments, shared);
                if (!(skipPoles && r == 0)) {
                    k = triangle(tris, k, a, c, b, swap);
                }
                if (!(skipPoles && r == rings - 1)) {
                    k = triangle(tris, k, b, c, e, swap);
                }
            }
        }
        ringStart[rings] = k;
        return new Grid(this, p, nn, uv, java.util.Arrays.copyOf(tris, k), ringStart);
    }

    private void direction(double along, double cos, double sin, double[] d) {
        switch (axis) {
            case PLUS_Y:
                d[0] = cos;
                d[1] = along;
                d[2] = sin;
                break;
            case MINUS_Y:
                d[0] = cos;
                d[1] = -along;
                d[2] = sin;
                break;
            default:
                d[0] = cos;
                d[1] = sin;
                d[2] = along;
                break;
        }
    }

    private static int triangle(int[] t, int k, int x, int y, int z, boolean swap) {
        t[k] = x;
        t[k + 1] = swap ? z : y;
        t[k + 2] = swap ? y : z;
        return k + 3;
    }

    private static int vertex(int r, int s, int rings, int segments, boolean shared) {
        if (!shared) {
            return r * (segments + 1) + s;
        }
        if (r == 0) {
            return 0;
        }
        return r == rings ? 1 + (rings - 1) * (segments + 1) : 1 + (r - 1) * (segments + 1) + s;
    }
}
