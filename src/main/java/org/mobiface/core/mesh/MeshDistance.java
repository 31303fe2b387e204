package org.mobiface.core.mesh;

import java.util.Arrays;
import java.util.Random;

/**
 * Two-sided distance between two triangle surfaces, measured as Metro does (P. Cignoni, C.
 * Rocchini, R. Scopigno, "Metro: measuring error on simplified surfaces", Computer Graphics Forum
 * 1998): each surface is sampled (area-weighted random points from a seeded generator, plus every
 * vertex), and each sample's distance to the other surface is the distance to its closest point
 * (closest point on a triangle after C. Ericson, "Real-Time Collision Detection", 5.1.5), found
 * through a uniform grid over the other surface's triangles.
 *
 * <p>Sampling underestimates the true Hausdorff distance by at most about the sample spacing; the
 * vertices are always included because a simplified mesh's worst error is often at a vertex.
 *
 * <p>Stateless and thread-safe; deterministic for a given seed.
 */
public final class MeshDistance {
    /** Upper bound on samples per side, to bound time and memory. */
    public static final int MAX_SAMPLES = 10_000_000;

    private MeshDistance() {}

    /** Distances between surfaces A and B in model units. Immutable. */
    public static final class Distance {
        private final double aToBMax;
        private final double bToAMax;
        private final double aToBRms;
        private final double bToARms;

        Distance(double aToBMax, double bToAMax, double aToBRms, double bToARms) {
            this.aToBMax = aToBMax;
            this.bToAMax = bToAMax;
            this.aToBRms = aToBRms;
            this.bToARms = bToARms;
        }

        /** Two-sided Hausdorff distance: the larger of the two one-sided maxima. */
        public double hausdorff() {
            return Math.max(aToBMax, bToAMax);
        }

        /** Two-sided RMS distance: the larger of the two one-sided RMS values (as Metro). */
        public double rms() {
            return Math.max(aToBRms, bToARms);
        }

        /** Largest distance from a sample of A to surface B. */
        public double maxAToB() {
            return aToBMax;
        }

        public double maxBToA() {
            return bToAMax;
        }

        public double rmsAToB() {
            return aToBRms;
        }

        public double rmsBToA() {
            return bToARms;
        }

        @Override
        public String toString() {
            return "hausdorff " + hausdorff() + ", rms " + rms();
        }
    }

    /**
     * @param posA x,y,z per vertex of A
     * @param trisA three indices per triangle of A
     * @param samples random surface samples per side (vertices come on top)
     * @param seed seed of the sample generator
     * @throws IllegalArgumentException for inconsistent arrays, an empty surface or a bad count
     */
    public static Distance between(
            float[] posA, int[] trisA, float[] posB, int[] trisB, int samples, long seed) {
        check(posA, trisA, "A");
        check(posB, trisB, "B");
        if (samples < 0 || samples > MAX_SAMPLES) {
            throw new IllegalArgumentException("samples must be 0.." + MAX_SAMPLES);
        }
        TriangleGrid gridA = new TriangleGrid(posA, trisA);
        TriangleGrid gridB = new TriangleGrid(posB, trisB);
        double[] ab = oneSided(posA, trisA, gridB, samples, seed);
        double[] ba = oneSided(posB, trisB, gridA, samples, seed + 1);
        return new Distance(ab[0], ba[0], ab[1], ba[1]);
    }

    private static void check(float[] pos, int[] tris, String name) {
        if (pos.length % 3 != 0 || tris.length % 3 != 0 || tris.length == 0) {
            throw new IllegalArgumentException(
                    "mesh " + name + ": need 3 floats per vertex and at least one triangle");
        }
        int n = pos.length / 3;
        for (int i : tris) {
            if (i < 0 || i >= n) {
                throw new IllegalArgumentException(
                        "mesh " + name + ": index " + i + " outside 0.." + (n - 1));
            }
        }
        for (float f : pos) {
            if (!Float.isFinite(f)) {
                throw new IllegalArgumentException("mesh " + name + ": non-finite position");
            }
        }
    }

    /** {max, rms} of the distances from samples of (pos, tris) to the surface in grid. */
    private static double[] oneSided(
            float[] pos, int[] tris, TriangleGrid other, int samples, long seed) {
        int nt = tris.length / 3;
        double[] cumulative = new double[nt];
        double total = 0;
        for (int t = 0; t < nt; t++) {
            total += area(pos, tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]);
            cumulative[t] = total;
        }
        double max = 0;
        double sum = 0;
        long count = 0;
        // Every vertex referenced by a triangle.
        boolean[] used = new boolean[pos.length / 3];
        for (int i : tris) {
            used[i] = true;
        }
        for (int i = 0; i < used.length; i++) {
            if (used[i]) {
                double d2 = other.distanceSquared(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
                max = Math.max(max, d2);
                sum += d2;
                count++;
            }
        }
        Random random = new Random(seed);
        for (int s = 0; s < samples && total > 0; s++) {
            double r = random.nextDouble() * total;
            int t = Arrays.binarySearch(cumulative, r);
            if (t < 0) {
                t = -t - 1;
            }
            t = Math.min(t, nt - 1);
            // Uniform point in a triangle: a = 1 - sqrt(r1), b = sqrt(r1)(1 - r2), c = sqrt(r1) r2.
            double r1 = Math.sqrt(random.nextDouble());
            double r2 = random.nextDouble();
            double wa = 1 - r1, wb = r1 * (1 - r2), wc = r1 * r2;
            int a = tris[3 * t], b = tris[3 * t + 1], c = tris[3 * t + 2];
            double x = wa * pos[3 * a] + wb * pos[3 * b] + wc * pos[3 * c];
            double y = wa * pos[3 * a + 1] + wb * pos[3 * b + 1] + wc * pos[3 * c + 1];
            double z = wa * pos[3 * a + 2] + wb * pos[3 * b + 2] + wc * pos[3 * c + 2];
            double d2 = other.distanceSquared(x, y, z);
            max = Math.max(max, d2);
            sum += d2;
            count++;
        }
        return new double[] {Math.sqrt(max), Math.sqrt(sum / Math.max(count, 1))};
    }

    static double area(float[] p, int a, int b, int c) {
        double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1];
        double uz = p[3 * b + 2] - p[3 * a + 2];
        double vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1];
        double vz = p[3 * c + 2] - p[3 * a + 2];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        return 0.5 * Math.sqrt(nx * nx + ny * ny + nz * nz);
    }

    /**
     * Triangles bucketed in a uniform grid of cubic cells about one triangle in size; a query
     * searches shells of cells around the point's cell until no unsearched cell can be closer. Not
     * thread-safe (query stamps); each {@link #between} call makes its own.
     */
    static final class TriangleGrid {
        private final float[] pos;
        private final int[] tris;
        private final double minX, minY, minZ, cell;
        private final int dimX, dimY, dimZ;
        private final int[] cellStart; // CSR: cellStart[c]..cellStart[c+1] in cellTris
        private final int[] cellTris;
        private final int[] stamp;
        private int query;
        private int nearest;

        TriangleGrid(float[] pos, int[] tris) {
            this.pos = pos;
            this.tris = tris;
            int nt = tris.length / 3;
            double[] lo = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE};
            double[] hi = {-Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
            double areaSum = 0;
            for (int t = 0; t < nt; t++) {
                for (int c = 0; c < 3; c++) {
                    int v = tris[3 * t + c];
                    for (int k = 0; k < 3; k++) {
                        lo[k] = Math.min(lo[k], pos[3 * v + k]);
                        hi[k] = Math.max(hi[k], pos[3 * v + k]);
                    }
                }
                areaSum += area(pos, tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]);
            }
            double extent = Math.max(hi[0] - lo[0], Math.max(hi[1] - lo[1], hi[2] - lo[2]));
            double size = Math.sqrt(2 * areaSum / nt);
            if (!(size > extent * 1e-6)) {
                size = Math.max(extent, 1e-30) / 16;
            }
            // Bound the cell count (a closed volume has many empty cells) to a few per triangle.
            long limit = 8L * nt + 64;
            while (cells(lo, hi, size) > limit) {
                size *= 1.25;
            }
            this.cell = size;
            this.minX = lo[0];
            this.minY = lo[1];
            this.minZ = lo[2];
            this.dimX = dim(hi[0] - lo[0], size);
            this.dimY = dim(hi[1] - lo[1], size);
            this.dimZ = dim(hi[2] - lo[2], size);
            int cellsCount = dimX * dimY * dimZ;
            int[] start = new int[cellsCount + 1];
            for (int t = 0; t < nt; t++) {
                int[] box = triangleCells(t);
                for (int z = box[2]; z <= box[5]; z++) {
                    for (int y = box[1]; y <= box[4]; y++) {
                        for (int x = box[0]; x <= box[3]; x++) {
                            start[(z * dimY + y) * dimX + x + 1]++;
                        }
                    }
                }
            }
            for (int c = 0; c < cellsCount; c++) {
                start[c + 1] += start[c];
            }
            int[] fill = Arrays.copyOf(start, cellsCount);
            int[] out = new int[start[cellsCount]];
            for (int t = 0; t < nt; t++) {
                int[] box = triangleCells(t);
                for (int z = box[2]; z <= box[5]; z++) {
                    for (int y = box[1]; y <= box[4]; y++) {
                        for (int x = box[0]; x <= box[3]; x++) {
                            out[fill[(z * dimY + y) * dimX + x]++] = t;
                        }
                    }
                }
            }
            this.cellStart = start;
            this.cellTris = out;
            this.stamp = new int[nt];
        }

        private static double gap(double bound, boolean open, double distance) {
            return open ? Math.min(bound, distance) : bound;
        }

        private static long cells(double[] lo, double[] hi, double size) {
            return (long) dim(hi[0] - lo[0], size)
                    * dim(hi[1] - lo[1], size)
                    * dim(hi[2] - lo[2], size);
        }

        private static int dim(double extent, double size) {
            return (int) Math.min(1 << 20, Math.max(1, (long) Math.ceil(extent / size)));
        }

        private int clampCell(double v, double min, int dim) {
            int c = (int) Math.floor((v - min) / cell);
            return c < 0 ? 0 : (c >= dim ? dim - 1 : c);
        }

        private int[] triangleCells(int t) {
            int[] box = {
                Integer.MAX_VALUE,
                Integer.MAX_VALUE,
                Integer.MAX_VALUE,
                Integer.MIN_VALUE,
                Integer.MIN_VALUE,
                Integer.MIN_VALUE
            };
            for (int c = 0; c < 3; c++) {
                int v = tris[3 * t + c];
                int x = clampCell(pos[3 * v], minX, dimX);
                int y = clampCell(pos[3 * v + 1], minY, dimY);
                int z = clampCell(pos[3 * v + 2], minZ, dimZ);
                box[0] = Math.min(box[0], x);
                box[1] = Math.min(box[1], y);
                box[2] = Math.min(box[2], z);
                box[3] = Math.max(box[3], x);
                box[4] = Math.max(box[4], y);
                box[5] = Math.max(box[5], z);
            }
            return box;
        }

        /** Squared distance from (x, y, z) to the closest point of any triangle. */
        double distanceSquared(double x, double y, double z) {
            query++;
            if (query == 0) {
                Arrays.fill(stamp, 0);
                query = 1;
            }
            int cx = clampCell(x, minX, dimX);
            int cy = clampCell(y, minY, dimY);
            int cz = clampCell(z, minZ, dimZ);
            double best = Double.MAX_VALUE;
            nearest = -1;
            int maxShell = Math.max(dimX, Math.max(dimY, dimZ));
            for (int r = 0; r <= maxShell; r++) {
                int x0 = Math.max(cx - r, 0), x1 = Math.min(cx + r, dimX - 1);
                int y0 = Math.max(cy - r, 0), y1 = Math.min(cy + r, dimY - 1);
                int z0 = Math.max(cz - r, 0), z1 = Math.min(cz + r, dimZ - 1);
                for (int gz = z0; gz <= z1; gz++) {
                    for (int gy = y0; gy <= y1; gy++) {
                        if (Math.abs(gz - cz) == r || Math.abs(gy - cy) == r) {
                            for (int gx = x0; gx <= x1; gx++) {
                                best = visit(gx, gy, gz, x, y, z, best);
                            }
                        } else {
                            // inside the shell's z/y range only its two x faces are new
                            if (cx - r >= 0) {
                                best = visit(cx - r, gy, gz, x, y, z, best);
                            }
                            if (r > 0 && cx + r < dimX) {
                                best = visit(cx + r, gy, gz, x, y, z, best);
                            }
                        }
                    }
                }
                // Any cell outside this box differs on some axis by a whole gap from the point.
                double bound = Double.MAX_VALUE;
                bound = gap(bound, x0 > 0, x - (minX + x0 * cell));
                bound = gap(bound, x1 < dimX - 1, minX + (x1 + 1) * cell - x);
                bound = gap(bound, y0 > 0, y - (minY + y0 * cell));
                bound = gap(bound, y1 < dimY - 1, minY + (y1 + 1) * cell - y);
                bound = gap(bound, z0 > 0, z - (minZ + z0 * cell));
                bound = gap(bound, z1 < dimZ - 1, minZ + (z1 + 1) * cell - z);
                if (bound == Double.MAX_VALUE || (bound > 0 && best <= bound * bound)) {
                    break;
                }
            }
            return best;
        }

        private double visit(int gx, int gy, int gz, double x, double y, double z, double best) {
            int c = (gz * dimY + gy) * dimX + gx;
            for (int k = cellStart[c]; k < cellStart[c + 1]; k++) {
                int t = cellTris[k];
                if (stamp[t] != query) {
                    stamp[t] = query;
                    double d = triangleDistanceSquared(t, x, y, z);
                    if (d < best) {
                        best = d;
                        nearest = t;
                    }
                }
            }
            return best;
        }

        /**
         * The triangle closest to (x, y, z), with the closest point's barycentric weights of its
         * three corners in {@code bary[0..2]}.
         */
        int closest(double x, double y, double z, double[] bary) {
            distanceSquared(x, y, z);
            closestPoint(nearest, x, y, z, bary);
            return nearest;
        }

        /** Squared distance to triangle t. */
        double triangleDistanceSquared(int t, double px, double py, double pz) {
            return closestPoint(t, px, py, pz, null);
        }

        /** {@link MeshDistance#closestPoint} for triangle t. */
        private double closestPoint(int t, double px, double py, double pz, double[] out) {
            return MeshDistance.closestPoint(
                    pos, tris[3 * t], tris[3 * t + 1], tris[3 * t + 2], px, py, pz, out);
        }
    }

    /** {@link #closestPoint} for the triangle of vertices ia, ib and ic of {@code pos}. */
    static double closestPoint(
            float[] pos, int ia, int ib, int ic, double px, double py, double pz, double[] out) {
        return closestPoint(
                pos[3 * ia],
                pos[3 * ia + 1],
                pos[3 * ia + 2],
                pos[3 * ib],
                pos[3 * ib + 1],
                pos[3 * ib + 2],
                pos[3 * ic],
                pos[3 * ic + 1],
                pos[3 * ic + 2],
                px,
                py,
                pz,
                out);
    }

    /**
     * Squared distance from p to triangle abc, by Ericson's Voronoi-region closest point; where
     * {@code out} is not null, the closest point's barycentric coordinates (weights of a, b and c,
     * summing to 1) in {@code out[0..2]}.
     */
    static double closestPoint(
            double ax,
            double ay,
            double az,
            double bx,
            double by,
            double bz,
            double cx,
            double cy,
            double cz,
            double px,
            double py,
            double pz,
            double[] out) {
        double abx = bx - ax, aby = by - ay, abz = bz - az;
        double acx = cx - ax, acy = cy - ay, acz = cz - az;
        double apx = px - ax, apy = py - ay, apz = pz - az;
        double d1 = abx * apx + aby * apy + abz * apz;
        double d2 = acx * apx + acy * apy + acz * apz;
        double qx, qy, qz;
        if (d1 <= 0 && d2 <= 0) {
            return weights(out, 1, 0, sq(px - ax, py - ay, pz - az));
        }
        double bpx = px - bx, bpy = py - by, bpz = pz - bz;
        double d3 = abx * bpx + aby * bpy + abz * bpz;
        double d4 = acx * bpx + acy * bpy + acz * bpz;
        if (d3 >= 0 && d4 <= d3) {
            return weights(out, 0, 1, sq(px - bx, py - by, pz - bz));
        }
        double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0) {
            double v = d1 / (d1 - d3);
            qx = ax + v * abx;
            qy = ay + v * aby;
            qz = az + v * abz;
            return weights(out, 1 - v, v, sq(px - qx, py - qy, pz - qz));
        }
        double cpx = px - cx, cpy = py - cy, cpz = pz - cz;
        double d5 = abx * cpx + aby * cpy + abz * cpz;
        double d6 = acx * cpx + acy * cpy + acz * cpz;
        if (d6 >= 0 && d5 <= d6) {
            return weights(out, 0, 0, sq(px - cx, py - cy, pz - cz));
        }
        double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0) {
            double w = d2 / (d2 - d6);
            qx = ax + w * acx;
            qy = ay + w * acy;
            qz = az + w * acz;
            return weights(out, 1 - w, 0, sq(px - qx, py - qy, pz - qz));
        }
        double va = d3 * d6 - d5 * d4;
        if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
            double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
            qx = bx + w * (cx - bx);
            qy = by + w * (cy - by);
            qz = bz + w * (cz - bz);
            return weights(out, 0, 1 - w, sq(px - qx, py - qy, pz - qz));
        }
        double denom = va + vb + vc;
        if (!(denom > 0)) {
            // degenerate triangle: nearest of its vertices is a safe over-estimate
            double da = sq(px - ax, py - ay, pz - az);
            double db = sq(px - bx, py - by, pz - bz);
            double dc = sq(px - cx, py - cy, pz - cz);
            double best = Math.min(da, Math.min(db, dc));
            return weights(out, best == da ? 1 : 0, best == da || best != db ? 0 : 1, best);
        }
        double v = vb / denom, w = vc / denom;
        qx = ax + abx * v + acx * w;
        qy = ay + aby * v + acy * w;
        qz = az + abz * v + acz * w;
        return weights(out, 1 - v - w, v, sq(px - qx, py - qy, pz - qz));
    }

    /** Writes the barycentric weights (wa, wb, 1 - wa - wb) to out, if any; returns d2. */
    private static double weights(double[] out, double wa, double wb, double d2) {
        if (out != null) {
            out[0] = wa;
            out[1] = wb;
            out[2] = 1 - wa - wb;
        }
        return d2;
    }

    private static double sq(double x, double y, double z) {
        return x * x + y * y + z * z;
    }
}
