package org.mobiface.emulator.gl;

import java.util.ArrayList;
import java.util.List;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.TextureImage;
import org.mobiface.core.mesh.UvSphere;

/**
 * A stand-in head for renderer tests, built in code: a textured ellipsoid "skin" (+Y up, facing +Z,
 * metres) and a second part of two glossy untextured eyeballs, with two relative targets: {@code
 * jawDrop} stretches the lower half downwards, {@code cheekLeft} pushes the model's left side (+X)
 * outwards. Deterministic.
 */
public final class ProceduralHead {
    public static final float RX = 0.08f;
    public static final float RY = 0.11f;
    public static final float RZ = 0.09f;

    /** How far {@code jawDrop} at weight 1 moves the chin down. */
    public static final float JAW_DROP = 0.03f;

    private ProceduralHead() {}

    public static MorphMesh build() {
        UvSphere.Grid skin = ellipsoid(0, 0, 0, RX, RY, RZ, 32, 48);
        UvSphere.Grid left = ellipsoid(0.03f, 0.025f, 0.076f, 0.013f, 0.013f, 0.013f, 10, 16);
        UvSphere.Grid right = ellipsoid(-0.03f, 0.025f, 0.076f, 0.013f, 0.013f, 0.013f, 10, 16);
        UvSphere.Grid[] balls = {skin, left, right};
        int n = 0;
        for (UvSphere.Grid b : balls) {
            n += b.vertexCount();
        }
        float[] p = new float[n * 3];
        float[] nn = new float[n * 3];
        float[] t = new float[n * 2];
        int[][] tris = new int[balls.length][];
        int first = 0;
        for (int k = 0; k < balls.length; k++) {
            UvSphere.Grid b = balls[k];
            System.arraycopy(b.positions, 0, p, first * 3, b.positions.length);
            System.arraycopy(b.normals, 0, nn, first * 3, b.normals.length);
            System.arraycopy(b.texCoords, 0, t, first * 2, b.texCoords.length);
            tris[k] = b.triangles.clone();
            for (int i = 0; i < tris[k].length; i++) {
                tris[k][i] += first;
            }
            first += b.vertexCount();
        }
        int[] eyes = new int[tris[1].length + tris[2].length];
        System.arraycopy(tris[1], 0, eyes, 0, tris[1].length);
        System.arraycopy(tris[2], 0, eyes, tris[1].length, tris[2].length);
        int skinVertices = skin.vertexCount();
        Mesh mesh =
                new Mesh(
                        p,
                        nn,
                        t,
                        List.of(
                                new MeshPart("skin", "skin", tris[0]),
                                new MeshPart("eyes", "eye", eyes)),
                        List.of(
                                new Material(
                                        "skin",
                                        new float[] {1f, 0.92f, 0.86f, 1f},
                                        new float[] {0.25f, 0.25f, 0.25f},
                                        20f,
                                        "skinTexture"),
                                new Material(
                                        "eye",
                                        new float[] {0.15f, 0.25f, 0.45f, 1f},
                                        new float[] {0.6f, 0.6f, 0.6f},
                                        40f,
                                        null)),
                        List.of(texture()));
        return new MorphMesh(
                mesh,
                List.of(jawDrop(p, skinVertices), cheekLeft(p, skinVertices)),
                List.of(new FeaturePoint("2.1", 0)));
    }

    private static MorphTarget jawDrop(float[] p, int skinVertices) {
        List<Integer> v = new ArrayList<>();
        List<Float> d = new ArrayList<>();
        for (int i = 0; i < skinVertices; i++) {
            float y = p[i * 3 + 1];
            if (y < 0) {
                v.add(i);
                d.add(0f);
                d.add(-JAW_DROP * (-y / RY));
                d.add(0f);
            }
        }
        return target("jawDrop", v, d);
    }

    private static MorphTarget cheekLeft(float[] p, int skinVertices) {
        List<Integer> v = new ArrayList<>();
        List<Float> d = new ArrayList<>();
        for (int i = 0; i < skinVertices; i++) {
            float x = p[i * 3];
            if (x > 0.02f) {
                v.add(i);
                d.add(0.03f * (x - 0.02f) / (RX - 0.02f));
                d.add(0f);
                d.add(0f);
            }
        }
        return target("cheekLeft", v, d);
    }

    private static MorphTarget target(String name, List<Integer> v, List<Float> d) {
        int[] vi = new int[v.size()];
        float[] dp = new float[d.size()];
        for (int i = 0; i < vi.length; i++) {
            vi[i] = v.get(i);
        }
        for (int i = 0; i < dp.length; i++) {
            dp[i] = d.get(i);
        }
        return new MorphTarget(name, vi, dp, new float[dp.length]);
    }

    /** A warm skin tone with a darker band for brows and a red one for lips, on the front half. */
    private static TextureImage texture() {
        int w = 64;
        int h = 64;
        int[] argb = new int[w * h];
        for (int y = 0; y < h; y++) {
            double v = 1 - (y + 0.5) / h; // v = 0 is the bottom row
            for (int x = 0; x < w; x++) {
                double u = (x + 0.5) / w;
                int r = 228;
                int g = 186;
                int b = 158;
                boolean front = Math.abs(u - 0.25) < 0.09; // longitude 90 degrees faces +Z
                if (front && Math.abs(v - 0.34) < 0.025) {
                    r = 180;
                    g = 60;
                    b = 60;
                } else if (Math.abs(u - 0.25) < 0.14 && Math.abs(v - 0.66) < 0.018) {
                    r = 110;
                    g = 80;
                    b = 60;
                }
                argb[y * w + x] = 0xFF000000 | r << 16 | g << 8 | b;
            }
        }
        return new TextureImage("skinTexture", w, h, argb);
    }

    /**
     * A UV ellipsoid from the -Y pole up, pinched poles, counter-clockwise seen from outside, so
     * each ball is closed once the seam and pole vertices are welded by position.
     */
    private static UvSphere.Grid ellipsoid(
            float cx, float cy, float cz, float rx, float ry, float rz, int lat, int lon) {
        return UvSphere.of(lat, lon)
                .centre(cx, cy, cz)
                .radii(rx, ry, rz)
                .firstPole(UvSphere.Axis.MINUS_Y)
                .poles(UvSphere.Poles.PINCHED)
                .build();
    }
}
