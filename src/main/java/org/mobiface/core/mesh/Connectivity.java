package org.mobiface.core.mesh;

import java.util.Arrays;

/**
 * The simplifier's mesh connectivity: each triangle's corners (vertex indices) and part, which
 * triangles are alive, each vertex index's position vertex and the other vertex indices at the same
 * position (its wedges), and per position vertex the live triangles that touch it; plus the ring
 * helpers that read them.
 *
 * <p>{@link MorphAwareSimplifier}'s {@code buildAdjacency} makes it, {@code weldTexturePoles}
 * rewrites the corners of welded poles (same position vertices, so the triangle lists hold), and
 * after that only {@link #collapse} changes it. Every other method only reads. Not thread-safe: one
 * per simplification.
 */
final class Connectivity {
    final int vertexCount;

    /** The vertex index of each corner, three per triangle; collapses rewrite u's corners. */
    final int[] tri;

    /** Each triangle's part, an index into the base mesh's parts. */
    final int[] triPart;

    /** False for triangles dropped (degenerate, left-out part) or removed by a collapse. */
    final boolean[] triAlive;

    /** The first triangle of each part, and the triangle count at the end. */
    final int[] partStart;

    /** The parts left out ({@code Options.dropParts}), by part index. */
    final boolean[] droppedPart;

    /** Degenerate input triangles dropped ({@code dropDegenerateTriangles}). */
    final int degenerateTriangles;

    /** Triangles of the parts left out. */
    final int droppedPartTriangles;

    /** The smallest vertex index with the same position in every pose: the position vertex. */
    final int[] rep;

    /** Circular list of the vertex indices sharing a position vertex (its wedges). */
    final int[] wedgeNext;

    /** By position vertex: the live triangles touching it, the first {@link #vertexTriCount}. */
    final int[][] vertexTris;

    final int[] vertexTriCount;

    /** By position vertex: removed by a collapse. */
    final boolean[] removed;

    int liveTriangles;

    /** Takes the arrays over and lists each position vertex's live triangles, in triangle order. */
    Connectivity(
            int[] tri,
            int[] triPart,
            boolean[] triAlive,
            int[] partStart,
            boolean[] droppedPart,
            int degenerateTriangles,
            int droppedPartTriangles,
            int[] rep,
            int[] wedgeNext) {
        this.vertexCount = rep.length;
        this.tri = tri;
        this.triPart = triPart;
        this.triAlive = triAlive;
        this.partStart = partStart;
        this.droppedPart = droppedPart;
        this.degenerateTriangles = degenerateTriangles;
        this.droppedPartTriangles = droppedPartTriangles;
        this.rep = rep;
        this.wedgeNext = wedgeNext;
        this.vertexTris = new int[vertexCount][];
        this.vertexTriCount = new int[vertexCount];
        this.removed = new boolean[vertexCount];
        for (int t = 0; t < triAlive.length; t++) {
            if (!triAlive[t]) {
                continue;
            }
            liveTriangles++;
            for (int c = 0; c < 3; c++) {
                addTriangle(rep[tri[3 * t + c]], t);
            }
        }
    }

    /** Whether u is a position vertex with live triangles. */
    boolean isLivePosition(int u) {
        return rep[u] == u && vertexTriCount[u] > 0;
    }

    /** The position vertices with live triangles, ascending. */
    int[] livePositionVertices() {
        int n = 0;
        for (int i = 0; i < vertexCount; i++) {
            if (isLivePosition(i)) {
                n++;
            }
        }
        int[] list = new int[n];
        n = 0;
        for (int i = 0; i < vertexCount; i++) {
            if (isLivePosition(i)) {
                list[n++] = i;
            }
        }
        return list;
    }

    /** Fills {@code r} with the one-ring of position vertex u from its live triangles. */
    void ring(int u, VertexRing r) {
        r.clear();
        int[] list = vertexTris[u];
        for (int k = 0; k < vertexTriCount[u]; k++) {
            int t = list[k];
            // u's corner (the first at u, as cornerOf finds it), then the next and the previous
            int a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
            int ra = rep[a], rb = rep[b], rc = rep[c];
            int part = triPart[t];
            if (ra == u) {
                r.add(rb, part, a, b, true);
                r.add(rc, part, a, c, false);
            } else if (rb == u) {
                r.add(rc, part, b, c, true);
                r.add(ra, part, b, a, false);
            } else {
                r.add(ra, part, c, a, true);
                r.add(rb, part, c, b, false);
            }
        }
        r.finish();
    }

    /** The corner of triangle t at position vertex r, or -1. */
    int cornerOf(int t, int r) {
        for (int c = 0; c < 3; c++) {
            if (rep[tri[3 * t + c]] == r) {
                return c;
            }
        }
        return -1;
    }

    /** Whether the triangles around u form one edge-connected fan (no bow-tie vertex). */
    boolean singleFan(int u) {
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

    /** The live triangles on edge (u, v). */
    int trianglesOnEdge(int u, int v) {
        int n = 0;
        for (int k = 0; k < vertexTriCount[u]; k++) {
            if (cornerOf(vertexTris[u][k], v) >= 0) {
                n++;
            }
        }
        return n;
    }

    /** Whether w is the apex of a live triangle on edge (u, v). */
    boolean isApex(int u, int v, int w) {
        for (int k = 0; k < vertexTriCount[u]; k++) {
            int t = vertexTris[u][k];
            if (cornerOf(t, v) >= 0 && cornerOf(t, w) >= 0) {
                return true;
            }
        }
        return false;
    }

    /**
     * Removes position vertex u into v: the triangles on the edge die, u's other corners take the
     * vertex index the wedge map gives, and v's triangle list takes them over.
     */
    void collapse(int u, int v, WedgeMap wedges) {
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
}
