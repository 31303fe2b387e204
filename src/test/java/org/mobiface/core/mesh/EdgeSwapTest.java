package org.mobiface.core.mesh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.mobiface.core.mesh.MorphAwareSimplifier.Options;
import org.mobiface.core.mesh.MorphAwareSimplifier.Result;

/**
 * {@link EdgeSwap}: on a tent (a ridge between two planes, finely triangulated) a level of four
 * vertices whose diagonal crosses the ridge gets the diagonal along it, in the neutral or, judged
 * morph-aware, in the pose that raises the ridge; a diagonal on a texture seam, or one whose swap
 * would turn a texture triangle over or move the texture, stays. On the procedural face: only the
 * triangles change (and the normals, recomputed from them), each part keeps its count, no triangle
 * turns over, the level is no farther from the face, and the option swaps as {@link Result#swap}
 * does.
 */
class EdgeSwapTest {
    // the level's corners: the ridge's ends A and B, the feet C and D
    static final float[][] CORNERS = {{0, -1, 0}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 0}};
    static final int A = 0, B = 1, C = 2, D = 3;

    static final int[] LEVELS = {600, 304};
    static ProceduralFace face;
    static Map<Integer, Result> plain;
    static final Map<Integer, Result> swapped = new HashMap<>();

    @BeforeAll
    static void simplifyAndSwap() {
        face = ProceduralFace.build();
        plain = face.levels(LEVELS);
        plain.forEach((n, r) -> swapped.put(n, r.swap(face.mesh, true)));
    }

    /** The tent z = height (1 - |x|) over the diamond ABCD, each half cut into n² triangles. */
    static MorphMesh tent(double height, double raised, int n) {
        return tent(height, raised, n, 0);
    }

    /** The tent with texture coordinates {@link #sheared} by {@code shear}. */
    static MorphMesh tent(double height, double raised, int n, double shear) {
        List<float[]> points = new ArrayList<>();
        Map<String, Integer> index = new HashMap<>();
        List<Integer> tris = new ArrayList<>();
        for (int[] f : new int[][] {{A, B, C}, {B, A, D}}) {
            int[][] at = new int[n + 1][n + 1];
            for (int i = 0; i <= n; i++) {
                for (int j = 0; i + j <= n; j++) {
                    float[] p = new float[3];
                    for (int k = 0; k < 2; k++) {
                        float o = CORNERS[f[0]][k];
                        p[k] = o + (CORNERS[f[1]][k] - o) * i / n + (CORNERS[f[2]][k] - o) * j / n;
                    }
                    String key = Math.round(p[0] * 1e4) + "," + Math.round(p[1] * 1e4);
                    at[i][j] =
                            index.computeIfAbsent(
                                    key,
                                    x -> {
                                        points.add(p);
                                        return points.size() - 1;
                                    });
                }
            }
            for (int i = 0; i < n; i++) {
                for (int j = 0; i + j < n; j++) {
                    Collections.addAll(tris, at[i][j], at[i + 1][j], at[i][j + 1]);
                    if (i + j + 1 < n) {
                        Collections.addAll(tris, at[i + 1][j], at[i + 1][j + 1], at[i][j + 1]);
                    }
                }
            }
        }
        float[] pos = new float[3 * points.size()];
        for (int v = 0; v < points.size(); v++) {
            pos[3 * v] = points.get(v)[0];
            pos[3 * v + 1] = points.get(v)[1];
        }
        return model(
                pos,
                sheared(pos, shear),
                tris.stream().mapToInt(Integer::intValue).toArray(),
                height,
                raised);
    }

    /**
     * Texture coordinates (x, y + k |y|): the texture stretched above CD (y = 0) and squeezed below
     * it, linear on each side, so a level split along CD spreads it as the tent does and one split
     * along AB does not.
     */
    static float[] sheared(float[] pos, double k) {
        float[] uv = uvOf(pos);
        for (int v = 0; v < uv.length / 2; v++) {
            uv[2 * v + 1] += (float) (k * Math.abs(uv[2 * v + 1]));
        }
        return uv;
    }

    /** The level: corners A, B, C, D with the diagonal CD across the ridge. */
    static MorphMesh crossing(double height, double raised, float[] uv) {
        float[] pos = new float[12];
        for (int v = 0; v < 4; v++) {
            System.arraycopy(CORNERS[v], 0, pos, 3 * v, 3);
        }
        return model(
                pos, uv != null ? uv : uvOf(pos), new int[] {C, D, B, D, C, A}, height, raised);
    }

    static float[] uvOf(float[] pos) {
        float[] uv = new float[pos.length / 3 * 2];
        for (int v = 0; v < uv.length / 2; v++) {
            uv[2 * v] = pos[3 * v];
            uv[2 * v + 1] = pos[3 * v + 1];
        }
        return uv;
    }

    /**
     * pos (z ignored) on the tent of the given height, with one target, "raise", lifting it by
     * {@code raised} more.
     */
    static MorphMesh model(float[] pos, float[] uv, int[] tris, double height, double raised) {
        int nv = pos.length / 3;
        float[] normals = new float[3 * nv];
        int[] moved = new int[nv];
        float[] delta = new float[3 * nv];
        for (int v = 0; v < nv; v++) {
            double up = 1 - Math.abs(pos[3 * v]);
            pos[3 * v + 2] = (float) (height * up);
            normals[3 * v + 2] = 1;
            moved[v] = v;
            delta[3 * v + 2] = (float) (raised * up);
        }
        Mesh base =
                new Mesh(
                        pos,
                        normals,
                        uv,
                        List.of(new MeshPart("skin", "m", tris)),
                        List.of(new Material("m", new float[] {1, 1, 1, 1}, new float[3], 1, null)),
                        List.of());
        MorphTarget raise = new MorphTarget("raise", moved, delta, new float[3 * nv]);
        return new MorphMesh(base, List.of(raise), List.of());
    }

    /** Each level corner's vertex in the full model, by position. */
    static int[] origins(MorphMesh full, MorphMesh level) {
        float[] f = full.base().positionsView(), l = level.base().positionsView();
        int[] origin = new int[level.base().vertexCount()];
        Arrays.fill(origin, -1);
        for (int v = 0; v < origin.length; v++) {
            for (int u = 0; u < f.length / 3; u++) {
                if (f[3 * u] == l[3 * v] && f[3 * u + 1] == l[3 * v + 1]) {
                    origin[v] = u;
                }
            }
        }
        return origin;
    }

    static boolean hasEdge(MorphMesh m, int u, int v) {
        int[] t = PoseDistances.triangles(m.base());
        for (int i = 0; i < t.length; i += 3) {
            for (int e = 0; e < 3; e++) {
                int p = t[i + e], q = t[i + (e + 1) % 3];
                if ((p == u && q == v) || (p == v && q == u)) {
                    return true;
                }
            }
        }
        return false;
    }

    static double worst(MorphMesh full, MorphMesh level) {
        return PoseDistances.worstHausdorff(PoseDistances.measure(full, level, 2000, 1));
    }

    @Test
    void theDiagonalAcrossARidgeTurnsToFollowIt() {
        MorphMesh full = tent(0.5, 0, 8);
        MorphMesh level = crossing(0.5, 0, null);
        MorphMesh out = EdgeSwap.swap(full, level, false, origins(full, level));
        assertTrue(hasEdge(out, A, B) && !hasEdge(out, C, D), "the diagonal runs along the ridge");
        assertTrue(worst(full, level) > 10, "crossing: " + worst(full, level) + " %");
        assertTrue(worst(full, out) < 1e-3, "swapped: " + worst(full, out) + " %");
        assertEquals(2, out.base().triangleCount());
        // recomputed from the new triangles: up on the ridge, the plane's at each foot
        float[] normals = out.base().normalsView();
        assertEquals(1, normals[3 * A + 2], 1e-6);
        assertEquals(1, normals[3 * B + 2], 1e-6);
        assertEquals(-0.5 / Math.sqrt(1.25), normals[3 * C], 1e-6);
        assertEquals(0.5 / Math.sqrt(1.25), normals[3 * D], 1e-6);
    }

    /** Flat in the neutral: only the error judged in every pose sees the ridge "raise" makes. */
    @Test
    void aRidgeOnlyATargetRaisesIsSeenMorphAware() {
        MorphMesh full = tent(0, 0.5, 8);
        MorphMesh level = crossing(0, 0.5, null);
        int[] origin = origins(full, level);
        assertSame(level, EdgeSwap.swap(full, level, false, origin), "target-blind: flat");
        MorphMesh out = EdgeSwap.swap(full, level, true, origin);
        assertTrue(hasEdge(out, A, B), "morph-aware: along the raised ridge");
        assertTrue(worst(full, out) < 1e-3, worst(full, out) + " %");
        // the raised pose's normals come from the swapped triangles: C's tilts off the ridge
        MorphTarget raise = out.target("raise");
        assertTrue(raise.normalDeltasView()[3 * C] < -0.1, "C's normal in the raised pose");
    }

    /** A diagonal whose two triangles use different copies of its corners is a seam: it stays. */
    @Test
    void aDiagonalOnATextureSeamStays() {
        MorphMesh full = tent(0.5, 0, 8);
        float[] pos = new float[18];
        for (int v = 0; v < 4; v++) {
            System.arraycopy(CORNERS[v], 0, pos, 3 * v, 3);
        }
        System.arraycopy(CORNERS[C], 0, pos, 12, 3); // 4: C's copy, 5: D's, on A's side
        System.arraycopy(CORNERS[D], 0, pos, 15, 3);
        float[] uv = uvOf(pos);
        uv[8] += 2; // the copies sit elsewhere in the texture
        uv[10] += 2;
        MorphMesh level = model(pos, uv, new int[] {C, D, B, 5, 4, A}, 0.5, 0);
        MorphMesh out = EdgeSwap.swap(full, level, true, origins(full, level));
        assertSame(level, out);
    }

    /** The swap that would fold the texture (the quad is not convex there) is refused. */
    @Test
    void aSwapThatTurnsATextureTriangleOverIsRefused() {
        MorphMesh full = tent(0.5, 0, 8);
        float[] uv = {0, -1, 1.5f, 0.1f, -1, 0, 1, 0}; // B's texture point past D's
        MorphMesh level = crossing(0.5, 0, uv);
        assertSame(level, EdgeSwap.swap(full, level, true, origins(full, level)));
        uv[2] = 0; // B back above the diagonal: the same quad swaps
        uv[3] = 1;
        assertTrue(
                hasEdge(
                        EdgeSwap.swap(full, crossing(0.5, 0, uv), true, origins(full, level)),
                        A,
                        B));
    }

    /**
     * A low ridge along AB, but a texture laid out along CD: the swap to AB would follow the
     * surface and move the texture (the level's point at a full vertex's texture coordinates 0.1
     * from it, against 0.05 with CD), so it is refused; with the texture laid flat it is made.
     */
    @Test
    void aSwapThatWouldMoveTheTextureIsRefused() {
        MorphMesh full = tent(0.05, 0, 8, 0.5);
        float[] corners = new float[12];
        for (int v = 0; v < 4; v++) {
            System.arraycopy(CORNERS[v], 0, corners, 3 * v, 3);
        }
        MorphMesh level = crossing(0.05, 0, sheared(corners, 0.5));
        assertTrue(worst(full, level) > 1, "the ridge is cut: " + worst(full, level) + " %");
        assertSame(level, EdgeSwap.swap(full, level, true, origins(full, level)));
        assertSame(level, EdgeSwap.swap(full, level, false, origins(full, level)));
        MorphMesh flat = tent(0.05, 0, 8);
        MorphMesh out = EdgeSwap.swap(flat, crossing(0.05, 0, null), true, origins(flat, level));
        assertTrue(hasEdge(out, A, B), "the flat texture lets it follow the ridge");
    }

    @Test
    void onlyTheTrianglesAndNormalsChange() {
        for (int n : LEVELS) {
            MorphMesh before = plain.get(n).mesh();
            MorphMesh after = swapped.get(n).mesh();
            assertFalse(
                    Arrays.equals(
                            PoseDistances.triangles(before.base()),
                            PoseDistances.triangles(after.base())),
                    n + ": nothing swapped");
            assertArrayEquals(before.base().positionsView(), after.base().positionsView());
            assertArrayEquals(before.base().texCoordsView(), after.base().texCoordsView());
            for (int p = 0; p < before.base().parts().size(); p++) {
                assertEquals(
                        before.base().parts().get(p).triangleCount(),
                        after.base().parts().get(p).triangleCount());
            }
            for (int t = 0; t < before.targets().size(); t++) {
                assertArrayEquals(
                        ProceduralFace.pose(before, t), ProceduralFace.pose(after, t), n + "");
            }
            assertEquals(before.featurePoints().keySet(), after.featurePoints().keySet());
            assertArrayEquals(plain.get(n).vertexMap(), swapped.get(n).vertexMap());
        }
    }

    @Test
    void noTriangleTurnsOverAndTheLevelComesNoFarther() {
        for (int n : LEVELS) {
            ProceduralFace.assertNoTriangleTurnsOver(swapped.get(n).mesh(), n + " swapped");
            double before = worst(face.mesh, plain.get(n).mesh());
            double after = worst(face.mesh, swapped.get(n).mesh());
            System.out.printf(
                    java.util.Locale.ROOT,
                    "EdgeSwapTest: %d triangles, worst pose %.3f -> %.3f %%%n",
                    n,
                    before,
                    after);
            assertTrue(after <= before * 1.001, n + ": " + before + " -> " + after);
        }
    }

    @Test
    void theOptionSwapsAsTheResultDoesAndTheResultIsDeterministic() {
        assertFalse(Options.builder().targetTriangles(10).build().swapEdges());
        Result r =
                MorphAwareSimplifier.simplify(
                        face.mesh, Options.builder().targetTriangles(304).swapEdges(true).build());
        int[] expected = PoseDistances.triangles(swapped.get(304).mesh().base());
        assertArrayEquals(expected, PoseDistances.triangles(r.mesh().base()));
        assertArrayEquals(
                expected,
                PoseDistances.triangles(plain.get(304).swap(face.mesh, true).mesh().base()));
        assertArrayEquals(
                swapped.get(304).mesh().base().normalsView(), r.mesh().base().normalsView());
    }
}
