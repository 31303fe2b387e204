package org.mobiface.core.format;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.TextureImage;
import org.mobiface.core.mesh.UvSphere;

/**
 * A procedural test head for the format tests: a UV sphere in two parts (a textured "skin" upper
 * half and a plain "mouth" lower half), three sparse targets and feature points; plus an in-memory
 * {@link ModelFolder}, a trivial {@link TextureCodec} and a model comparison.
 */
public final class TestHeads {
    private TestHeads() {}

    /**
     * A sphere of radius 0.1 centred 1.6 m up, with {@code rings} x {@code segments} quads: the
     * plain grid with degenerate pole triangles (see {@link UvSphere.Poles#DEGENERATE}), as a naive
     * exporter writes it. The upper half of the rings is the "skin" part, the lower the "mouth".
     */
    public static MorphMesh sphere(int rings, int segments) {
        UvSphere.Grid g =
                UvSphere.of(rings, segments)
                        .radius(0.1f)
                        .centre(0, 1.6f, 0)
                        .poles(UvSphere.Poles.DEGENERATE)
                        .build();
        int n = g.vertexCount();
        float[] p = g.positions;
        float[] nn = g.normals;
        int[] texture = new int[8 * 4];
        for (int i = 0; i < texture.length; i++) {
            texture[i] = 0xFF000000 | (i * 0x070503);
        }
        Mesh base =
                new Mesh(
                        p,
                        nn,
                        g.texCoords,
                        List.of(
                                new MeshPart("skin", "skinMat", g.triangles(0, rings / 2)),
                                new MeshPart("mouth", "mouthMat", g.triangles(rings / 2, rings))),
                        List.of(
                                new Material(
                                        "skinMat",
                                        new float[] {1f, 0.85f, 0.7f, 1f},
                                        new float[] {0.2f, 0.2f, 0.2f},
                                        12.5f,
                                        "skin.png"),
                                new Material(
                                        "mouthMat",
                                        new float[] {0.6f, 0.1f, 0.1f, 1f},
                                        new float[] {0.5f, 0.4f, 0.3f},
                                        64f,
                                        null)),
                        List.of(new TextureImage("skin.png", 8, 4, texture)));
        List<MorphTarget> targets = new ArrayList<>();
        targets.add(target("joy", nn, v -> p[3 * v + 1] < 1.6f && p[3 * v] > 0, 0.004f));
        targets.add(target("blink", nn, v -> p[3 * v + 1] > 1.65f, -0.003f));
        targets.add(target("viseme3", nn, v -> v % 7 == 0, 0.002f));
        List<FeaturePoint> fps =
                List.of(
                        new FeaturePoint("8.1", segments / 4),
                        new FeaturePoint("2.2", n - 1),
                        new FeaturePoint("3.5", n / 2));
        return new MorphMesh(base, targets, fps);
    }

    interface VertexTest {
        boolean test(int v);
    }

    private static MorphTarget target(String name, float[] nn, VertexTest moves, float d) {
        int n = nn.length / 3;
        List<Integer> vs = new ArrayList<>();
        for (int v = 0; v < n; v++) {
            if (moves.test(v)) {
                vs.add(v);
            }
        }
        int[] v = ints(vs);
        float[] dp = new float[3 * v.length];
        float[] dn = new float[3 * v.length];
        for (int i = 0; i < v.length; i++) {
            dp[3 * i] = d * (1 + (v[i] % 3));
            dp[3 * i + 1] = -d;
            dp[3 * i + 2] = d * 0.5f;
            // The moved normal stays unit length, as an exporter's would.
            double x = nn[3 * v[i]], y = nn[3 * v[i] + 1], z = nn[3 * v[i] + 2] + 20 * d;
            double len = Math.sqrt(x * x + y * y + z * z);
            dn[3 * i] = (float) (x / len) - nn[3 * v[i]];
            dn[3 * i + 1] = (float) (y / len) - nn[3 * v[i] + 1];
            dn[3 * i + 2] = (float) (z / len) - nn[3 * v[i] + 2];
        }
        return new MorphTarget(name, v, dp, dn);
    }

    static int[] ints(List<Integer> l) {
        int[] a = new int[l.size()];
        for (int i = 0; i < a.length; i++) {
            a[i] = l.get(i);
        }
        return a;
    }

    /** An in-memory folder over a file map. */
    public static ModelFolder folder(Map<String, byte[]> files) {
        return new ModelFolder() {
            @Override
            public String name() {
                return "<memory>";
            }

            @Override
            public List<String> list() {
                List<String> l = new ArrayList<>(files.keySet());
                l.sort(null);
                return l;
            }

            @Override
            public byte[] read(String fileName) throws IOException {
                byte[] b = files.get(fileName);
                return b == null ? null : b.clone();
            }
        };
    }

    /** A trivial lossless "image format" for core tests: "RAW" w h, then ARGB ints big-endian. */
    public static final TextureCodec RAW =
            new TextureCodec() {
                @Override
                public TextureImage decode(String name, byte[] data) {
                    if (data.length < 11 || data[0] != 'R' || data[1] != 'A' || data[2] != 'W') {
                        throw InvalidInputException.of(name, "not a RAW image");
                    }
                    java.nio.ByteBuffer b = java.nio.ByteBuffer.wrap(data, 3, data.length - 3);
                    int w = b.getInt(), h = b.getInt();
                    if (w <= 0 || h <= 0 || (long) w * h * 4 != b.remaining()) {
                        throw InvalidInputException.of(name, "bad RAW size");
                    }
                    int[] px = new int[w * h];
                    b.asIntBuffer().get(px);
                    return new TextureImage(name, w, h, px);
                }

                @Override
                public byte[] encode(TextureImage image) {
                    java.nio.ByteBuffer b =
                            java.nio.ByteBuffer.allocate(11 + 4 * image.width() * image.height());
                    b.put((byte) 'R')
                            .put((byte) 'A')
                            .put((byte) 'W')
                            .putInt(image.width())
                            .putInt(image.height());
                    b.asIntBuffer().put(image.pixels());
                    return b.array();
                }
            };

    /** Dense target positions (base + delta), for comparisons independent of sparsity. */
    public static float[] shape(MorphMesh m, MorphTarget t) {
        float[] p = m.base().positions();
        int[] v = t.verticesView();
        for (int i = 0; i < v.length; i++) {
            for (int k = 0; k < 3; k++) {
                p[3 * v[i] + k] += t.positionDeltasView()[3 * i + k];
            }
        }
        return p;
    }

    /** Same topology exactly, geometry and materials within {@code eps}. */
    public static void assertSameModel(MorphMesh a, MorphMesh b, float eps) {
        Mesh x = a.base(), y = b.base();
        assertEquals(x.vertexCount(), y.vertexCount(), "vertex count");
        assertEquals(x.parts().size(), y.parts().size(), "parts");
        for (int i = 0; i < x.parts().size(); i++) {
            assertEquals(x.parts().get(i).name(), y.parts().get(i).name());
            assertEquals(x.parts().get(i).material(), y.parts().get(i).material());
            assertArrayEquals(x.parts().get(i).indices(), y.parts().get(i).indices(), "part " + i);
        }
        assertArrayEquals(x.positions(), y.positions(), eps, "positions");
        assertArrayEquals(x.normals(), y.normals(), eps, "normals");
        assertArrayEquals(x.texCoords(), y.texCoords(), eps, "texcoords");
        assertEquals(x.materials().keySet(), y.materials().keySet());
        for (Material m : x.materials().values()) {
            Material o = y.materials().get(m.name());
            assertArrayEquals(m.diffuse(), o.diffuse(), eps, m.name());
            assertArrayEquals(m.specular(), o.specular(), eps, m.name());
            assertEquals(
                    m.shininess(), o.shininess(), 1e-4f * Math.max(1f, m.shininess()), m.name());
            assertEquals(m.texture() == null, o.texture() == null, m.name() + " texture");
            if (m.texture() != null) {
                TextureImage ti = x.textures().get(m.texture()), to = y.textures().get(o.texture());
                assertEquals(ti.width(), to.width());
                assertArrayEquals(ti.pixels(), to.pixels(), "texture pixels");
            }
        }
        assertEquals(a.targets().size(), b.targets().size(), "targets");
        for (int i = 0; i < a.targets().size(); i++) {
            MorphTarget t = a.targets().get(i), u = b.targets().get(i);
            assertEquals(t.name(), u.name());
            assertArrayEquals(shape(a, t), shape(b, u), eps, "target " + t.name());
        }
        Map<String, Integer> fa = new LinkedHashMap<>(), fb = new LinkedHashMap<>();
        a.featurePoints().values().forEach(f -> fa.put(f.id(), f.vertex()));
        b.featurePoints().values().forEach(f -> fb.put(f.id(), f.vertex()));
        assertEquals(fa, fb, "feature points");
    }
}
