package org.mobiface.core.head;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Growable vertex and triangle arrays used while the default head is assembled: positions, texture
 * coordinates, a {@link FaceRegions} label per vertex, triangles per named part, and groups of
 * vertices that are one point of the surface (texture seams, the crown pole) whose normals must be
 * averaged. Not thread-safe; one builder per generation.
 */
final class MeshBuilder {
    float[] pos = new float[3 * 4096];
    float[] uv = new float[2 * 4096];
    int[] region = new int[4096];
    int vertexCount;

    final List<String> partNames = new ArrayList<>();
    final List<String> partMaterials = new ArrayList<>();
    final List<int[]> partIndices = new ArrayList<>();
    final List<Integer> partSizes = new ArrayList<>();
    private int current = -1;

    /** Vertices that are the same surface point: normals averaged over each group. */
    final List<int[]> weldGroups = new ArrayList<>();

    int vertex(double x, double y, double z, double u, double v, int regionLabel) {
        if (vertexCount == region.length) {
            int cap = region.length * 2;
            pos = Arrays.copyOf(pos, cap * 3);
            uv = Arrays.copyOf(uv, cap * 2);
            region = Arrays.copyOf(region, cap);
        }
        int i = vertexCount++;
        pos[3 * i] = (float) x;
        pos[3 * i + 1] = (float) y;
        pos[3 * i + 2] = (float) z;
        uv[2 * i] = (float) u;
        uv[2 * i + 1] = (float) v;
        region[i] = regionLabel;
        return i;
    }

    void setPosition(int i, double x, double y, double z) {
        pos[3 * i] = (float) x;
        pos[3 * i + 1] = (float) y;
        pos[3 * i + 2] = (float) z;
    }

    /** Starts (or resumes) the named part; later triangles go to it. */
    void part(String name, String material) {
        int k = partNames.indexOf(name);
        if (k < 0) {
            partNames.add(name);
            partMaterials.add(material);
            partIndices.add(new int[3 * 512]);
            partSizes.add(0);
            k = partNames.size() - 1;
        }
        current = k;
    }

    /** A triangle, counter-clockwise seen from outside. */
    void triangle(int a, int b, int c) {
        int[] idx = partIndices.get(current);
        int n = partSizes.get(current);
        if (n + 3 > idx.length) {
            idx = Arrays.copyOf(idx, idx.length * 2);
            partIndices.set(current, idx);
        }
        idx[n] = a;
        idx[n + 1] = b;
        idx[n + 2] = c;
        partSizes.set(current, n + 3);
    }

    /** Quad a-b-c-d counter-clockwise, split along a-c. */
    void quad(int a, int b, int c, int d) {
        triangle(a, b, c);
        triangle(a, c, d);
    }

    int[] indicesOf(int part) {
        return Arrays.copyOf(partIndices.get(part), partSizes.get(part));
    }

    float[] positions() {
        return Arrays.copyOf(pos, vertexCount * 3);
    }

    /**
     * An ellipsoid with its poles on the Z axis (the front pole first, so a texture's top row is
     * the front: the pupil of an eye, the tip of a tongue). Returns the vertex index of the first
     * front-pole copy; the grid is (rings + 1) x (segments + 1) vertices, row-major from the front.
     */
    int ellipsoid(
            double cx,
            double cy,
            double cz,
            double rx,
            double ry,
            double rz,
            int rings,
            int segments,
            int regionLabel) {
        int first = vertexCount;
        for (int k = 0; k <= rings; k++) {
            double th = Math.PI * k / rings;
            for (int s = 0; s <= segments; s++) {
                double ph = 2 * Math.PI * s / segments;
                vertex(
                        cx + rx * StrictMath.sin(th) * StrictMath.cos(ph),
                        cy + ry * StrictMath.sin(th) * StrictMath.sin(ph),
                        cz + rz * StrictMath.cos(th),
                        s / (double) segments,
                        1 - k / (double) rings,
                        regionLabel);
            }
        }
        int w = segments + 1;
        for (int k = 0; k < rings; k++) {
            for (int s = 0; s < segments; s++) {
                int a = first + k * w + s;
                int b = a + 1;
                int c = a + w + 1;
                int d = a + w;
                if (k > 0) {
                    triangle(a, c, b);
                }
                if (k < rings - 1) {
                    triangle(a, d, c);
                }
            }
        }
        for (int k = 0; k <= rings; k++) {
            weldGroups.add(new int[] {first + k * w, first + k * w + segments});
        }
        int[] front = new int[w];
        int[] back = new int[w];
        for (int s = 0; s < w; s++) {
            front[s] = first + s;
            back[s] = first + rings * w + s;
        }
        weldGroups.add(front);
        weldGroups.add(back);
        return first;
    }
}
