package org.mobiface.core.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.Random;
import org.junit.jupiter.api.Test;

class MeshDistanceTest {
    /** A grid of (n x n) cells on z = offset, spanning [0, size]². */
    static float[] plane(int n, double size, double offset) {
        float[] p = new float[(n + 1) * (n + 1) * 3];
        for (int j = 0; j <= n; j++) {
            for (int i = 0; i <= n; i++) {
                int v = j * (n + 1) + i;
                p[3 * v] = (float) (size * i / n);
                p[3 * v + 1] = (float) (size * j / n);
                p[3 * v + 2] = (float) offset;
            }
        }
        return p;
    }

    static int[] planeTris(int n) {
        int[] t = new int[n * n * 6];
        int k = 0;
        for (int j = 0; j < n; j++) {
            for (int i = 0; i < n; i++) {
                int a = j * (n + 1) + i;
                int[] q = {a, a + 1, a + n + 2, a, a + n + 2, a + n + 1};
                for (int x : q) {
                    t[k++] = x;
                }
            }
        }
        return t;
    }

    @Test
    void identicalMeshesAreZeroApart() {
        MeshDistance.Distance d =
                MeshDistance.between(
                        plane(10, 1, 0), planeTris(10), plane(10, 1, 0), planeTris(10), 5000, 1);
        assertEquals(0, d.hausdorff(), 1e-12);
        assertEquals(0, d.rms(), 1e-12);
    }

    @Test
    void planeOffsetByDIsDApart() {
        double off = 0.25;
        // different tessellations, same square: the distance is the offset everywhere
        MeshDistance.Distance d =
                MeshDistance.between(
                        plane(7, 1, 0), planeTris(7), plane(20, 1, off), planeTris(20), 5000, 3);
        assertEquals(off, d.hausdorff(), 1e-6);
        assertEquals(off, d.rms(), 1e-6);
        assertEquals(d.maxAToB(), d.maxBToA(), 1e-6);
    }

    @Test
    void smallerSquareHasTheGapAsHausdorff() {
        // B covers half of A: the far edge of A is 0.5 from B; B is on A (one-sided 0)
        MeshDistance.Distance d =
                MeshDistance.between(
                        plane(8, 1, 0), planeTris(8), plane(4, 0.5, 0), planeTris(4), 20000, 5);
        assertEquals(Math.sqrt(0.5), d.maxAToB(), 1e-6); // corner (1,1) to corner (0.5,0.5)
        assertEquals(0, d.maxBToA(), 1e-9);
        assertEquals(Math.sqrt(0.5), d.hausdorff(), 1e-6);
    }

    @Test
    void gridSearchAgreesWithBruteForce() {
        Random r = new Random(42);
        int nt = 300;
        float[] pos = new float[nt * 9];
        int[] tris = new int[nt * 3];
        for (int t = 0; t < nt; t++) {
            double cx = r.nextDouble() * 4, cy = r.nextDouble(), cz = r.nextDouble() * 2;
            for (int c = 0; c < 3; c++) {
                pos[9 * t + 3 * c] = (float) (cx + r.nextGaussian() * 0.1);
                pos[9 * t + 3 * c + 1] = (float) (cy + r.nextGaussian() * 0.1);
                pos[9 * t + 3 * c + 2] = (float) (cz + r.nextGaussian() * 0.1);
                tris[3 * t + c] = 3 * t + c;
            }
        }
        MeshDistance.TriangleGrid grid = new MeshDistance.TriangleGrid(pos, tris);
        for (int q = 0; q < 2000; q++) {
            double x = r.nextDouble() * 6 - 1,
                    y = r.nextDouble() * 3 - 1,
                    z = r.nextDouble() * 4 - 1;
            double brute = Double.MAX_VALUE;
            for (int t = 0; t < nt; t++) {
                brute = Math.min(brute, grid.triangleDistanceSquared(t, x, y, z));
            }
            assertEquals(brute, grid.distanceSquared(x, y, z), 1e-12);
        }
    }

    @Test
    void closestPointCoversEveryVoronoiRegion() {
        float[] pos = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        MeshDistance.TriangleGrid g = new MeshDistance.TriangleGrid(pos, new int[] {0, 1, 2});
        assertEquals(4, g.triangleDistanceSquared(0, 0.2, 0.2, 2), 1e-12); // face
        assertEquals(2, g.triangleDistanceSquared(0, -1, -1, 0), 1e-12); // vertex a
        assertEquals(1, g.triangleDistanceSquared(0, 2, 0, 0), 1e-12); // vertex b
        assertEquals(1, g.triangleDistanceSquared(0, 0, 2, 0), 1e-12); // vertex c
        assertEquals(1, g.triangleDistanceSquared(0, 0.5, -1, 0), 1e-12); // edge ab
        assertEquals(1, g.triangleDistanceSquared(0, -1, 0.5, 0), 1e-12); // edge ac
        assertEquals(0.5, g.triangleDistanceSquared(0, 1, 1, 0), 1e-12); // edge bc
    }

    /** The closest point's weights in each region, and the grid's closest triangle. */
    @Test
    void closestPointGivesTheWeightsOfTheCorners() {
        float[] pos = {0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0};
        MeshDistance.TriangleGrid g =
                new MeshDistance.TriangleGrid(pos, new int[] {0, 1, 2, 3, 4, 5});
        double[][] cases = { // query x, y, z; weights of a, b, c
            {0.2, 0.3, 2, 0.5, 0.2, 0.3}, // face
            {-1, -1, 0, 1, 0, 0}, // vertex a
            {1.5, -0.5, 0, 0, 1, 0}, // vertex b
            {-0.5, 1.5, 0, 0, 0, 1}, // vertex c
            {0.25, -1, 0, 0.75, 0.25, 0}, // edge ab
            {-1, 0.25, 0, 0.75, 0, 0.25}, // edge ac
            {1, 1, 0, 0, 0.5, 0.5}, // edge bc
        };
        double[] w = new double[3];
        for (double[] c : cases) {
            assertEquals(0, g.closest(c[0], c[1], c[2], w));
            for (int k = 0; k < 3; k++) {
                assertEquals(c[3 + k], w[k], 1e-12, java.util.Arrays.toString(c));
            }
        }
        assertEquals(1, g.closest(5.2, 0.3, 1, w));
        assertEquals(0.5, w[0], 1e-12);
    }

    @Test
    void badArgumentsAreRefused() {
        assertThrows(
                IllegalArgumentException.class,
                () ->
                        MeshDistance.between(
                                new float[9],
                                new int[0],
                                new float[9],
                                new int[] {0, 1, 2},
                                10,
                                1));
        assertThrows(
                IllegalArgumentException.class,
                () ->
                        MeshDistance.between(
                                new float[9],
                                new int[] {0, 1, 5},
                                new float[9],
                                new int[] {0, 1, 2},
                                10,
                                1));
        assertThrows(
                IllegalArgumentException.class,
                () ->
                        MeshDistance.between(
                                new float[9],
                                new int[] {0, 1, 2},
                                new float[9],
                                new int[] {0, 1, 2},
                                -1,
                                1));
    }

    @Test
    void sameSeedSameResult() {
        float[] a = plane(9, 1, 0);
        float[] b = plane(5, 1, 0);
        for (int i = 2; i < b.length; i += 3) {
            b[i] = (float) Math.sin(b[i - 2] * 3) * 0.1f;
        }
        MeshDistance.Distance x = MeshDistance.between(a, planeTris(9), b, planeTris(5), 3000, 11);
        MeshDistance.Distance y = MeshDistance.between(a, planeTris(9), b, planeTris(5), 3000, 11);
        assertEquals(x.hausdorff(), y.hausdorff(), 0);
        assertEquals(x.rms(), y.rms(), 0);
    }
}
