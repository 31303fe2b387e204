package org.mobiface.core.mesh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.UvSphere.Axis;
import org.mobiface.core.mesh.UvSphere.Facing;
import org.mobiface.core.mesh.UvSphere.Poles;

/** The test fixtures' ball keeps what its class comment promises, for every choice. */
class UvSphereTest {
    private static final int R = 7;
    private static final int S = 9;

    private static UvSphere.Grid grid(Axis a, Poles p, Facing f) {
        return UvSphere.of(R, S)
                .centre(0.5f, -1f, 2f)
                .radii(0.08f, 0.11f, 0.09f)
                .firstPole(a)
                .poles(p)
                .facing(f)
                .build();
    }

    @Test
    void countsFollowThePoleChoice() {
        UvSphere.Grid d = grid(Axis.PLUS_Y, Poles.DEGENERATE, Facing.OUTWARD);
        assertEquals((R + 1) * (S + 1), d.vertexCount());
        assertEquals(3 * 2 * R * S, d.triangles.length);
        UvSphere.Grid p = grid(Axis.PLUS_Y, Poles.PINCHED, Facing.OUTWARD);
        assertEquals((R + 1) * (S + 1), p.vertexCount());
        assertEquals(3 * 2 * (R - 1) * S, p.triangles.length);
        UvSphere.Grid s = grid(Axis.PLUS_Y, Poles.SHARED, Facing.OUTWARD);
        assertEquals((R - 1) * (S + 1) + 2, s.vertexCount());
        assertEquals(3 * 2 * (R - 1) * S, s.triangles.length);
        assertEquals(s.vertex(0, 0), s.vertex(0, S));
        assertEquals(s.vertexCount() - 1, s.vertex(R, 3));
        int[] all = new int[0];
        for (int r = 0; r < R; r++) {
            int[] ring = p.triangles(r, r + 1);
            int[] joined = java.util.Arrays.copyOf(all, all.length + ring.length);
            System.arraycopy(ring, 0, joined, all.length, ring.length);
            all = joined;
        }
        assertArrayEquals(p.triangles, all, "rings in order");
    }

    @Test
    void onTheEllipsoidWithItsNormalsAndVUpThePoleAxis() {
        for (Axis a : Axis.values()) {
            UvSphere.Grid g = grid(a, Poles.PINCHED, Facing.OUTWARD);
            float[] p = g.positions;
            float[] n = g.normals;
            for (int v = 0; v < g.vertexCount(); v++) {
                double x = (p[3 * v] - 0.5) / 0.08, y = (p[3 * v + 1] + 1) / 0.11;
                double z = (p[3 * v + 2] - 2) / 0.09;
                assertEquals(1, x * x + y * y + z * z, 1e-5, a + " vertex " + v);
                // the gradient of the implicit form, normalised
                double gx = x / 0.08, gy = y / 0.11, gz = z / 0.09;
                double l = Math.sqrt(gx * gx + gy * gy + gz * gz);
                assertEquals(gx / l, n[3 * v], 1e-5);
                assertEquals(gy / l, n[3 * v + 1], 1e-5);
                assertEquals(gz / l, n[3 * v + 2], 1e-5);
            }
            int up = a == Axis.PLUS_Z ? 2 : 1;
            for (int s = 0; s <= S; s++) {
                int low = a == Axis.MINUS_Y ? g.vertex(0, s) : g.vertex(R, s);
                int high = a == Axis.MINUS_Y ? g.vertex(R, s) : g.vertex(0, s);
                assertTrue(p[3 * low + up] < p[3 * high + up], a + " ring order");
                assertEquals(0f, g.texCoords[2 * low + 1], a + " v at the lower pole");
                assertEquals(1f, g.texCoords[2 * high + 1], a + " v at the upper pole");
                assertEquals((float) s / S, g.texCoords[2 * g.vertex(3, s)]);
            }
        }
    }

    @Test
    void seamAndPinchedPolesCoincideExactly() {
        for (Axis a : Axis.values()) {
            UvSphere.Grid g = grid(a, Poles.PINCHED, Facing.OUTWARD);
            for (int r = 0; r <= R; r++) {
                for (int c = 0; c < 3; c++) {
                    int first = 3 * g.vertex(r, 0), seam = 3 * g.vertex(r, S);
                    assertEquals(g.positions[first + c], g.positions[seam + c], 0f);
                    assertEquals(g.normals[first + c], g.normals[seam + c], 0f);
                    if (r == 0 || r == R) {
                        for (int s = 1; s < S; s++) {
                            float q = g.positions[3 * g.vertex(r, s) + c];
                            assertEquals(g.positions[first + c], q, 0f, a + " pole");
                        }
                    }
                }
            }
        }
    }

    /**
     * Closed once welded by position (every edge in exactly two triangles, once each way), and
     * every triangle counter-clockwise seen from the side {@link Facing} names.
     */
    @Test
    void closedAndFacingAsAsked() {
        for (Axis a : Axis.values()) {
            for (Poles poles : new Poles[] {Poles.PINCHED, Poles.SHARED}) {
                for (Facing f : Facing.values()) {
                    UvSphere.Grid g = grid(a, poles, f);
                    String what = a + " " + poles + " " + f;
                    int[] weld = weld(g.positions);
                    Map<Long, Integer> edges = new HashMap<>();
                    int[] t = g.triangles;
                    for (int k = 0; k < t.length; k += 3) {
                        for (int e = 0; e < 3; e++) {
                            long from = weld[t[k + e]], to = weld[t[k + (e + 1) % 3]];
                            edges.merge(from * 1_000_000 + to, 1, Integer::sum);
                        }
                        double side = facing(g.positions, t[k], t[k + 1], t[k + 2]);
                        assertTrue(f == Facing.OUTWARD ? side > 0 : side < 0, what + " " + k);
                    }
                    for (Map.Entry<Long, Integer> e : edges.entrySet()) {
                        long from = e.getKey() / 1_000_000, to = e.getKey() % 1_000_000;
                        assertEquals(1, e.getValue(), what + " edge used twice one way");
                        assertEquals(1, edges.getOrDefault(to * 1_000_000 + from, 0), what);
                    }
                }
            }
        }
    }

    private static int[] weld(float[] p) {
        Map<String, Integer> first = new HashMap<>();
        int[] out = new int[p.length / 3];
        for (int v = 0; v < out.length; v++) {
            String key = p[3 * v] + "," + p[3 * v + 1] + "," + p[3 * v + 2];
            out[v] = first.computeIfAbsent(key, k -> first.size());
        }
        return out;
    }

    /**
     * det(a, b, c) about the centre, which is ((b − a) × (c − a)) · a: positive when the triangle
     * is counter-clockwise seen from outside.
     */
    private static double facing(float[] p, int a, int b, int c) {
        double[] u = relative(p, a), v = relative(p, b), w = relative(p, c);
        return u[0] * (v[1] * w[2] - v[2] * w[1])
                + u[1] * (v[2] * w[0] - v[0] * w[2])
                + u[2] * (v[0] * w[1] - v[1] * w[0]);
    }

    private static double[] relative(float[] p, int v) {
        return new double[] {p[3 * v] - 0.5, p[3 * v + 1] + 1.0, p[3 * v + 2] - 2.0};
    }
}
