package org.mobiface.core.head;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.Material;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.TextureImage;
import org.mobiface.core.mesh.VertexNormals;
import org.mobiface.core.mpeg4.Fapu;

/**
 * The project's own default head, generated in code: skin (with lips, brows and cropped hair
 * painted on), eyeballs, teeth, tongue and mouth cavity, the MPEG-4 feature points, and the morph
 * targets of DESIGN.md (neutral, viseme1..16, six emotions, blink, blinkLeft, blinkRight) built
 * from the FAP recipes of {@link FacialTargets}. Metres, Y up, facing +Z, about 0.23 m from chin to
 * crown.
 *
 * <p>Pipeline: {@link HeadSculptor} (skin), {@link MouthInterior}, eyeballs, feature points, {@link
 * Fapu}, {@link HeadTextures}, then each target through {@link FeaturePointDeformer} with normals
 * recomputed by {@link SurfaceNormals}; deltas are stored sparsely.
 *
 * <p>Deterministic: two calls give identical arrays. Takes a few hundred milliseconds; callers
 * should cache the result. Thread-safe (no shared state).
 */
public final class DefaultHead {
    /** Rings and segments of each eyeball. */
    private static final int EYE_RINGS = 18;

    private static final int EYE_SEGMENTS = 28;

    /** Deltas smaller than this (metres, or unit-normal components) are left out of a target. */
    private static final float POSITION_EPSILON = 1e-7f;

    private static final float NORMAL_EPSILON = 1e-4f;

    private DefaultHead() {}

    /** Builds the head with the built-in target table. */
    public static MorphMesh generate() {
        return generate(FacialTargets.builtIn());
    }

    /** Builds the head with the given target recipes. */
    public static MorphMesh generate(FacialTargets recipes) {
        return generate(recipes, true);
    }

    /**
     * The head without its textures (its materials name textures the model does not hold): the same
     * positions, normals, texture coordinates, parts, targets and feature points as {@link
     * #generate()}, in about half the time, because painting the skin texture is half the work. For
     * what measures the head and never draws it: the timeline's mouth metrics.
     */
    public static MorphMesh generateUntextured() {
        return generate(FacialTargets.builtIn(), false);
    }

    private static MorphMesh generate(FacialTargets recipes, boolean textured) {
        MeshBuilder b = new MeshBuilder();
        HeadSculptor head = new HeadSculptor();
        head.build(b);
        MouthInterior mouth = new MouthInterior();
        mouth.build(b, head);
        int[] pupils = new int[2];
        b.part("eyes", "eye");
        for (int e = 0; e < 2; e++) {
            double[] c = head.layout.eyeCentre[e];
            double r = FaceLayout.EYE_RADIUS;
            pupils[e] =
                    b.ellipsoid(
                            c[0], c[1], c[2], r, r, r, EYE_RINGS, EYE_SEGMENTS, FaceRegions.EYE);
        }
        b.part("eyeSockets", "socket");
        for (int e = 0; e < 2; e++) {
            socket(b, head.layout.eyeCentre[e]);
            socketUnderLids(b, head, e);
        }
        float[] pos = b.positions();
        Map<String, Integer> fp = placeFeaturePoints(head, mouth, pupils, pos, b.region);
        List<int[]> triangles = new ArrayList<>();
        for (int p = 0; p < b.partNames.size(); p++) {
            triangles.add(b.indicesOf(p));
        }
        float[] normals = new float[pos.length];
        VertexNormals.compute(pos, triangles, b.weldGroups, normals);

        Fapu fapu =
                Fapu.of(
                        pos,
                        fp.get("3.5"),
                        fp.get("3.6"),
                        fp.get("3.1"),
                        fp.get("3.3"),
                        fp.get("3.2"),
                        fp.get("3.4"),
                        fp.get("9.15"),
                        fp.get("2.2"),
                        fp.get("8.3"),
                        fp.get("8.4"));
        FeaturePointDeformer deformer =
                new FeaturePointDeformer(
                        head, pos, java.util.Arrays.copyOf(b.region, b.vertexCount), fp, fapu);
        List<MorphTarget> targets = new ArrayList<>();
        float[] posed = new float[pos.length];
        float[] posedNormals = new float[pos.length];
        for (String name : recipes.names()) {
            deformer.pose(recipes.recipe(name), posed);
            VertexNormals.compute(posed, triangles, b.weldGroups, posedNormals);
            targets.add(sparseTarget(name, pos, normals, posed, posedNormals));
        }

        List<MeshPart> parts = new ArrayList<>();
        for (int p = 0; p < b.partNames.size(); p++) {
            parts.add(new MeshPart(b.partNames.get(p), b.partMaterials.get(p), triangles.get(p)));
        }
        List<TextureImage> textures = new ArrayList<>();
        if (textured) {
            HeadTextures paint = new HeadTextures(head, pos);
            textures.add(paint.skin());
            textures.add(HeadTextures.eye());
            textures.add(HeadTextures.teeth());
            textures.add(HeadTextures.tongue());
        }
        Mesh mesh =
                new Mesh(
                        pos,
                        normals,
                        java.util.Arrays.copyOf(b.uv, b.vertexCount * 2),
                        parts,
                        materials(),
                        textures);
        List<FeaturePoint> points = new ArrayList<>();
        for (Map.Entry<String, Integer> e : fp.entrySet()) {
            points.add(new FeaturePoint(e.getKey(), e.getValue()));
        }
        return new MorphMesh(mesh, targets, points);
    }

    /**
     * The back of an eye socket: a band of a sphere between the eyeball and the lids, from just in
     * front of the eye's equator to the back. It only shows at the eye corners, where the slit is
     * wider than the eyeball and a view through the gap between lid and eye would otherwise reach
     * the back of the lid skin (pink there, like the conjunctiva).
     */
    private static void socket(MeshBuilder b, double[] c) {
        int rings = 6;
        int segments = 20;
        double r = FaceLayout.EYE_RADIUS + 0.45 * FaceLayout.LID_GAP;
        double from = StrictMath.toRadians(62);
        int first = b.vertexCount;
        for (int k = 0; k <= rings; k++) {
            double th = from + (Math.PI - from) * k / rings;
            for (int s = 0; s <= segments; s++) {
                double ph = 2 * Math.PI * s / segments;
                b.vertex(
                        c[0] + r * StrictMath.sin(th) * StrictMath.cos(ph),
                        c[1] + r * StrictMath.sin(th) * StrictMath.sin(ph),
                        c[2] + r * StrictMath.cos(th),
                        s / (double) segments,
                        k / (double) rings,
                        FaceRegions.EYE);
            }
        }
        int w = segments + 1;
        for (int k = 0; k < rings; k++) {
            for (int s = 0; s < segments; s++) {
                int a = first + k * w + s;
                if (k < rings - 1) {
                    b.triangle(a, a + w, a + w + 1);
                }
                b.triangle(a, a + w + 1, a + 1);
            }
        }
        for (int k = 0; k <= rings; k++) {
            b.weldGroups.add(new int[] {first + k * w, first + k * w + segments});
        }
        int[] back = new int[w];
        for (int s = 0; s < w; s++) {
            back[s] = first + rings * w + s;
        }
        b.weldGroups.add(back);
    }

    /**
     * The front of the socket, on the same sphere as {@link #socket}, where the neutral lids cover
     * it: seen only through the gap between a lid and the eye at a grazing angle, where it stands
     * in for the lid's thickness. Cells are kept only if all their corners are at least 0.5 mm
     * behind a neutral lid, so the band's jagged edge never shows in the opening. It is fixed to
     * the skull: when a lid opens wider than neutral (surprise) a strip of it shows like the lid's
     * inner margin.
     */
    private static void socketUnderLids(MeshBuilder b, HeadSculptor head, int e) {
        FaceLayout f = head.layout;
        double[] c = f.eyeCentre[e];
        int rings = 12;
        int segments = 36;
        double r = FaceLayout.EYE_RADIUS + 0.45 * FaceLayout.LID_GAP;
        double to = StrictMath.toRadians(62);
        int je = head.eyeRow;
        int lo = Math.min(head.eyeInnerCol[e], head.eyeOuterCol[e]);
        int hi = Math.max(head.eyeInnerCol[e], head.eyeOuterCol[e]);
        double[][] grid = new double[(rings + 1) * (segments + 1)][];
        boolean[] covered = new boolean[grid.length];
        for (int k = 0; k <= rings; k++) {
            double th = to * k / rings;
            for (int s = 0; s <= segments; s++) {
                double ph = 2 * Math.PI * s / segments;
                double x = c[0] + r * StrictMath.sin(th) * StrictMath.cos(ph);
                double y = c[1] + r * StrictMath.sin(th) * StrictMath.sin(ph);
                double z = c[2] + r * StrictMath.cos(th);
                int g = k * (segments + 1) + s;
                grid[g] = new double[] {x, y, z};
                covered[g] = underLid(b, head.upper[je], head.lower[je], lo, hi, x, y, 0.0005);
            }
        }
        int[] vertex = new int[grid.length];
        java.util.Arrays.fill(vertex, -1);
        for (int k = 0; k < rings; k++) {
            for (int s = 0; s < segments; s++) {
                int a = k * (segments + 1) + s;
                int[] cell = {a, a + segments + 1, a + segments + 2, a + 1};
                if (!(covered[cell[0]]
                        && covered[cell[1]]
                        && covered[cell[2]]
                        && covered[cell[3]])) {
                    continue;
                }
                for (int q : cell) {
                    if (vertex[q] < 0) {
                        double[] p = grid[q];
                        vertex[q] = b.vertex(p[0], p[1], p[2], 0, 0, FaceRegions.EYE);
                    }
                }
                if (k > 0) {
                    b.triangle(vertex[cell[0]], vertex[cell[1]], vertex[cell[2]]);
                }
                b.triangle(vertex[cell[0]], vertex[cell[2]], vertex[cell[3]]);
            }
        }
    }

    /** True if (x, y) seen from the front is behind the neutral upper or lower lid by margin. */
    private static boolean underLid(
            MeshBuilder b,
            int[] upperRow,
            int[] lowerRow,
            int lo,
            int hi,
            double x,
            double y,
            double margin) {
        float[] p = b.pos;
        for (int i = lo; i < hi; i++) {
            double x0 = p[3 * upperRow[i]];
            double x1 = p[3 * upperRow[i + 1]];
            if ((x - x0) * (x - x1) > 0) {
                continue;
            }
            double t = x1 == x0 ? 0 : (x - x0) / (x1 - x0);
            double top =
                    p[3 * upperRow[i] + 1]
                            + (p[3 * upperRow[i + 1] + 1] - p[3 * upperRow[i] + 1]) * t;
            double bottom =
                    p[3 * lowerRow[i] + 1]
                            + (p[3 * lowerRow[i + 1] + 1] - p[3 * lowerRow[i] + 1]) * t;
            return y > top + margin || y < bottom - margin;
        }
        return true;
    }

    /**
     * The materials, each single-sided ({@link Material#doubleSided()} false) only where its
     * surface is seen from its front side alone, so renderers may cull the back faces:
     *
     * <ul>
     *   <li>skin: one surface wound outwards, neck capped; its openings (the eye slits, the mouth
     *       slit continued inwards by the inner lips, which face into the mouth) are filled by the
     *       eyeballs, sockets and mouth cavity, so its back side shows only through itself. It is
     *       three quarters of the triangles, and its back faces were most of the frame's work.
     *   <li>eye, tongue: closed ellipsoids (the renderers would cull them anyway; said here so a
     *       glTF export says it too).
     *   <li>teeth: double-sided. Each row is a thin band (6 mm) open at the gum line and at both
     *       ends of the arch, so its inside can show through the ends of a wide-open mouth.
     *   <li>mouth (the cavity), socket: double-sided. Both are seen from inside, through an
     *       opening, at grazing angles (the socket only in the eye corners), and the jaw stretches
     *       the cavity in every viseme; they are a few hundred triangles mostly behind the skin, so
     *       culling them would save nothing measurable and risk holes.
     * </ul>
     */
    private static List<Material> materials() {
        List<Material> m = new ArrayList<>();
        float[] white = {1f, 1f, 1f, 1f};
        m.add(new Material("skin", white, new float[] {0.10f, 0.09f, 0.08f}, 10f, "skin", false));
        m.add(new Material("eye", white, new float[] {0.6f, 0.6f, 0.6f}, 64f, "eye", false));
        m.add(new Material("teeth", white, new float[] {0.30f, 0.30f, 0.28f}, 32f, "teeth", true));
        m.add(
                new Material(
                        "tongue", white, new float[] {0.25f, 0.22f, 0.22f}, 24f, "tongue", false));
        m.add(
                new Material(
                        "socket",
                        new float[] {0.86f, 0.58f, 0.55f, 1f},
                        new float[] {0.2f, 0.2f, 0.2f},
                        30f,
                        null,
                        true));
        m.add(
                new Material(
                        "mouth",
                        new float[] {0.20f, 0.055f, 0.060f, 1f},
                        new float[] {0.04f, 0.03f, 0.03f},
                        6f,
                        null,
                        true));
        return m;
    }

    private static MorphTarget sparseTarget(
            String name, float[] pos, float[] normals, float[] posed, float[] posedNormals) {
        int n = pos.length / 3;
        int count = 0;
        int[] vertices = new int[n];
        float[] dp = new float[pos.length];
        float[] dn = new float[pos.length];
        for (int v = 0; v < n; v++) {
            float px = posed[3 * v] - pos[3 * v];
            float py = posed[3 * v + 1] - pos[3 * v + 1];
            float pz = posed[3 * v + 2] - pos[3 * v + 2];
            float nx = posedNormals[3 * v] - normals[3 * v];
            float ny = posedNormals[3 * v + 1] - normals[3 * v + 1];
            float nz = posedNormals[3 * v + 2] - normals[3 * v + 2];
            boolean moved =
                    Math.abs(px) > POSITION_EPSILON
                            || Math.abs(py) > POSITION_EPSILON
                            || Math.abs(pz) > POSITION_EPSILON;
            boolean turned =
                    Math.abs(nx) > NORMAL_EPSILON
                            || Math.abs(ny) > NORMAL_EPSILON
                            || Math.abs(nz) > NORMAL_EPSILON;
            if (!moved && !turned) {
                continue;
            }
            vertices[count] = v;
            dp[3 * count] = px;
            dp[3 * count + 1] = py;
            dp[3 * count + 2] = pz;
            dn[3 * count] = nx;
            dn[3 * count + 1] = ny;
            dn[3 * count + 2] = nz;
            count++;
        }
        return new MorphTarget(
                name,
                java.util.Arrays.copyOf(vertices, count),
                java.util.Arrays.copyOf(dp, count * 3),
                java.util.Arrays.copyOf(dn, count * 3));
    }

    /** MPEG-4 feature points (ISO/IEC 14496-2 Annex C), in a fixed order. */
    private static Map<String, Integer> placeFeaturePoints(
            HeadSculptor head, MouthInterior mouth, int[] pupils, float[] pos, int[] region) {
        Map<String, Integer> fp = new LinkedHashMap<>();
        FaceLayout f = head.layout;
        int mid = HeadSculptor.COLUMNS / 2;
        int jm = head.mouthRow;
        // chin
        fp.put("2.1", frontColumnVertex(head, pos, f.chinBottomY + 0.002));
        fp.put("2.10", frontColumnVertex(head, pos, -0.100));
        // inner lip contour: the two copies of the mouth slit
        fp.put("2.2", head.upper[jm][mid]);
        fp.put("2.3", head.lower[jm][mid]);
        fp.put("2.4", head.upper[jm][head.mouthLeftCol]);
        fp.put("2.5", head.upper[jm][head.mouthRightCol]);
        int lm = (mid + head.mouthLeftCol) / 2;
        int rm = (mid + head.mouthRightCol + 1) / 2;
        fp.put("2.6", head.upper[jm][lm]);
        fp.put("2.7", head.upper[jm][rm]);
        fp.put("2.8", head.lower[jm][lm]);
        fp.put("2.9", head.lower[jm][rm]);
        // eyes: lid middles on the slit copies, pupils on the eyeballs' front poles
        int[] lidMid = new int[2];
        for (int e = 0; e < 2; e++) {
            lidMid[e] = (head.eyeInnerCol[e] + head.eyeOuterCol[e]) / 2;
        }
        int je = head.eyeRow;
        fp.put("3.1", head.upper[je][lidMid[0]]);
        fp.put("3.2", head.upper[je][lidMid[1]]);
        fp.put("3.3", head.lower[je][lidMid[0]]);
        fp.put("3.4", head.lower[je][lidMid[1]]);
        fp.put("3.5", pupils[0]);
        fp.put("3.6", pupils[1]);
        fp.put("3.7", head.upper[je][head.eyeOuterCol[0]]);
        fp.put("3.8", head.upper[je][head.eyeInnerCol[1]]);
        fp.put("3.9", head.lower[je][lidMid[0]]);
        fp.put("3.10", head.lower[je][lidMid[1]]);
        fp.put("3.11", head.upper[je][head.eyeInnerCol[0]]);
        fp.put("3.12", head.upper[je][head.eyeOuterCol[1]]);
        fp.put("3.13", head.upper[je][lidMid[0]]);
        fp.put("3.14", head.upper[je][lidMid[1]]);
        // brows: inner, top, outer ends of each
        fp.put("4.1", nearestFront(pos, region, 0.015, 0.0215));
        fp.put("4.2", nearestFront(pos, region, -0.015, 0.0215));
        fp.put("4.3", nearestFront(pos, region, 0.036, 0.0275));
        fp.put("4.4", nearestFront(pos, region, -0.036, 0.0275));
        fp.put("4.5", nearestFront(pos, region, 0.057, 0.0235));
        fp.put("4.6", nearestFront(pos, region, -0.057, 0.0235));
        // cheeks
        fp.put("5.1", nearestFront(pos, region, 0.050, f.mouthY + 0.010));
        fp.put("5.2", nearestFront(pos, region, -0.050, f.mouthY + 0.010));
        fp.put("5.3", nearestFront(pos, region, 0.044, -0.016));
        fp.put("5.4", nearestFront(pos, region, -0.044, -0.016));
        // tongue
        fp.put("6.1", mouth.tongueTip);
        fp.put("6.2", mouth.tongueTop);
        // outer lip contour: the vermilion borders; the corners are the slit's ends
        fp.put("8.1", frontColumnVertex(head, pos, f.mouthY + 0.0075));
        fp.put("8.2", frontColumnVertex(head, pos, f.mouthY - 0.0100));
        fp.put("8.3", head.upper[jm][head.mouthLeftCol]);
        fp.put("8.4", head.upper[jm][head.mouthRightCol]);
        // nose
        fp.put("9.1", nearestFront(pos, region, 0.0135, f.mouthY + 0.029));
        fp.put("9.2", nearestFront(pos, region, -0.0135, f.mouthY + 0.029));
        fp.put("9.3", noseTip(head, pos));
        fp.put("9.10", mouth.upperIncisor);
        fp.put("9.11", mouth.lowerIncisor);
        fp.put("9.15", frontColumnVertex(head, pos, f.mouthY + 0.023));
        return fp;
    }

    /** The vertex of the front (midline) column nearest in height to y. */
    private static int frontColumnVertex(HeadSculptor head, float[] pos, double y) {
        int mid = HeadSculptor.COLUMNS / 2;
        int best = head.upper[0][mid];
        double bestD = Double.MAX_VALUE;
        for (int j = 0; j <= head.rows; j++) {
            int v = head.upper[j][mid];
            double d = Math.abs(pos[3 * v + 1] - y);
            if (d < bestD) {
                bestD = d;
                best = v;
            }
        }
        return best;
    }

    private static int noseTip(HeadSculptor head, float[] pos) {
        int mid = HeadSculptor.COLUMNS / 2;
        int best = head.upper[head.mouthRow][mid];
        for (int j = head.mouthRow; j <= head.eyeRow; j++) {
            int v = head.upper[j][mid];
            if (pos[3 * v + 2] > pos[3 * best + 2]) {
                best = v;
            }
        }
        return best;
    }

    /** The front-facing skin vertex nearest to (x, y) seen from the front. */
    private static int nearestFront(float[] pos, int[] region, double x, double y) {
        int best = -1;
        double bestD = Double.MAX_VALUE;
        for (int v = 0; v < pos.length / 3; v++) {
            if (!FaceRegions.isSkin(region[v]) || pos[3 * v + 2] < 0.03) {
                continue;
            }
            double dx = pos[3 * v] - x;
            double dy = pos[3 * v + 1] - y;
            double d = dx * dx + dy * dy - 0.01 * pos[3 * v + 2] * 1e-3;
            if (d < bestD) {
                bestD = d;
                best = v;
            }
        }
        return best;
    }
}
