package org.mobiface.core.mesh;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;

/**
 * Procedural morph meshes for tests: a {@link UvSphere} (the plain grid, with a duplicated seam
 * column as textured heads have) and random sparse targets, each moving a spherical cap around a
 * random vertex with a smooth falloff and tilting the normals there. Seeded, so every test sees the
 * same meshes.
 */
public final class TestMorphMeshes {
    private TestMorphMeshes() {}

    /**
     * @param radius sphere radius in model units
     * @param stacks latitude bands (triangles = 2 · stacks · slices)
     * @param targetCount number of random targets
     * @param capRadius angular radius (radians) of the region a target moves
     */
    public static MorphMesh sphere(
            long seed, float radius, int stacks, int slices, int targetCount, double capRadius) {
        Random rnd = new Random(seed);
        // Wound inward, as this fixture always was: nothing that uses it looks at facing, and
        // keeping it keeps every test's expectation as it was.
        UvSphere.Grid g =
                UvSphere.of(stacks, slices)
                        .radius(radius)
                        .poles(UvSphere.Poles.DEGENERATE)
                        .facing(UvSphere.Facing.INWARD)
                        .build();
        int n = g.vertexCount();
        float[] pos = g.positions;
        float[] nrm = g.normals;
        int[] idx = g.triangles;
        int half = idx.length / 6 * 3; // split into two parts on a triangle boundary
        List<MeshPart> parts = new ArrayList<>();
        parts.add(new MeshPart("skin", "skinMat", Arrays.copyOfRange(idx, 0, half)));
        parts.add(new MeshPart("lips", "lipMat", Arrays.copyOfRange(idx, half, idx.length)));
        List<Material> materials = new ArrayList<>();
        materials.add(
                new Material(
                        "skinMat",
                        new float[] {0.9f, 0.7f, 0.6f, 1f},
                        new float[] {0.2f, 0.2f, 0.2f},
                        12f,
                        "skinTex"));
        materials.add(
                new Material(
                        "lipMat",
                        new float[] {0.8f, 0.3f, 0.3f, 1f},
                        new float[] {0.1f, 0.1f, 0.1f},
                        30f,
                        null));
        List<TextureImage> textures = new ArrayList<>();
        textures.add(checker("skinTex", 16, 8));
        textures.add(noise("noiseTex", 5, 3, rnd));
        Mesh base = new Mesh(pos, nrm, g.texCoords, parts, materials, textures);

        List<MorphTarget> targets = new ArrayList<>();
        for (int t = 0; t < targetCount; t++) {
            targets.add(randomTarget("target" + t, rnd, pos, nrm, radius, capRadius));
        }
        List<FeaturePoint> fps = new ArrayList<>();
        fps.add(new FeaturePoint("8.1", 0));
        fps.add(new FeaturePoint("2.2", n / 2));
        fps.add(new FeaturePoint("3.5", n - 1));
        return new MorphMesh(base, targets, fps);
    }

    private static MorphTarget randomTarget(
            String name, Random rnd, float[] pos, float[] nrm, float radius, double capRadius) {
        int n = pos.length / 3;
        int centre = rnd.nextInt(n);
        double cx = nrm[3 * centre];
        double cy = nrm[3 * centre + 1];
        double cz = nrm[3 * centre + 2];
        double cosCap = Math.cos(capRadius);
        double amplitude = radius * (0.05 + 0.15 * rnd.nextDouble());
        double[] dir = {rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian()};
        List<Integer> moved = new ArrayList<>();
        List<float[]> dp = new ArrayList<>();
        List<float[]> dn = new ArrayList<>();
        for (int v = 0; v < n; v++) {
            double c = nrm[3 * v] * cx + nrm[3 * v + 1] * cy + nrm[3 * v + 2] * cz;
            if (c < cosCap) {
                continue;
            }
            double f = (c - cosCap) / (1 - cosCap); // 0 at the rim, 1 at the centre
            double s = amplitude * f * f;
            float[] d = {(float) (s * dir[0]), (float) (s * dir[1]), (float) (s * dir[2])};
            // Tilt the normal towards dir and renormalise; the delta is new − old.
            double nx = nrm[3 * v] + 0.3 * f * dir[0];
            double ny = nrm[3 * v + 1] + 0.3 * f * dir[1];
            double nz = nrm[3 * v + 2] + 0.3 * f * dir[2];
            double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
            float[] e = {
                (float) (nx / len - nrm[3 * v]),
                (float) (ny / len - nrm[3 * v + 1]),
                (float) (nz / len - nrm[3 * v + 2])
            };
            moved.add(v);
            dp.add(d);
            dn.add(e);
        }
        int[] vs = new int[moved.size()];
        float[] p = new float[vs.length * 3];
        float[] q = new float[vs.length * 3];
        for (int i = 0; i < vs.length; i++) {
            vs[i] = moved.get(i);
            System.arraycopy(dp.get(i), 0, p, 3 * i, 3);
            System.arraycopy(dn.get(i), 0, q, 3 * i, 3);
        }
        return new MorphTarget(name, vs, p, q);
    }

    /** The same model with every target listed densely (zero deltas where it moves nothing). */
    public static MorphMesh densified(MorphMesh m) {
        int n = m.base().vertexCount();
        List<MorphTarget> dense = new ArrayList<>();
        for (MorphTarget t : m.targets()) {
            int[] all = new int[n];
            float[] p = new float[n * 3];
            float[] q = new float[n * 3];
            for (int v = 0; v < n; v++) {
                all[v] = v;
            }
            int[] vs = t.verticesView();
            for (int j = 0; j < vs.length; j++) {
                System.arraycopy(t.positionDeltasView(), 3 * j, p, 3 * vs[j], 3);
                System.arraycopy(t.normalDeltasView(), 3 * j, q, 3 * vs[j], 3);
            }
            dense.add(new MorphTarget(t.name(), all, p, q));
        }
        return new MorphMesh(m.base(), dense, new ArrayList<>(m.featurePoints().values()));
    }

    /** Absolute dense target meshes M_i (positions or normals), as FaceGen would export them. */
    public static float[][] absoluteTargets(MorphMesh m, boolean positions) {
        float[] base = positions ? m.base().positionsView() : m.base().normalsView();
        float[][] out = new float[m.targets().size()][];
        for (int t = 0; t < out.length; t++) {
            MorphTarget mt = m.targets().get(t);
            float[] d = positions ? mt.positionDeltasView() : mt.normalDeltasView();
            out[t] = base.clone();
            int[] vs = mt.verticesView();
            for (int j = 0; j < vs.length; j++) {
                for (int c = 0; c < 3; c++) {
                    out[t][3 * vs[j] + c] += d[3 * j + c];
                }
            }
        }
        return out;
    }

    private static TextureImage checker(String name, int w, int h) {
        int[] px = new int[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                px[y * w + x] = ((x / 4 + y / 4) % 2 == 0) ? 0xFFCC9988 : 0xFF442211;
            }
        }
        return new TextureImage(name, w, h, px);
    }

    private static TextureImage noise(String name, int w, int h, Random rnd) {
        int[] px = new int[w * h];
        for (int i = 0; i < px.length; i++) {
            px[i] = rnd.nextInt();
        }
        return new TextureImage(name, w, h, px);
    }
}
