package org.mobiface.core.head;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.mobiface.core.mesh.Mesh;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphAwareSimplifier;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.mesh.PoseDistances;

/**
 * The levels of detail of a head: the paper's 922, 552, 304, 193 and 137 triangles (PAPER.md,
 * "Models and simplification"), made with {@link MorphAwareSimplifier} from the master.
 *
 * <p>Allocation: the simplifier's global queue decides how many triangles each part keeps (a part
 * that no target moves and that the camera sees little of, like the teeth, gets cheap collapses
 * first). Where the queue cannot reach a level with every part (a closed part cannot go below 4
 * triangles, a tongue with its seams below about 40), the parts in {@link #OPTIONAL_PARTS} are left
 * out one after the other, in that order, until it can: first the eye sockets (seen only through
 * the lid gap), then the tongue, then the teeth. The mouth cavity is never left out, so an open
 * mouth always shows its dark lining and never a hole. On the default head this happens only at 137
 * triangles (docs/simplification.md).
 *
 * <p>Stateless and thread-safe.
 */
public final class HeadLevels {
    /** The paper's levels, finest first. */
    public static final int[] PAPER_LEVELS = {922, 552, 304, 193, 137};

    /** Parts that may be left out, in the order they go. */
    public static final List<String> OPTIONAL_PARTS =
            java.util.Collections.unmodifiableList(Arrays.asList("eyeSockets", "tongue", "teeth"));

    private static final String EYES = "eyes";
    private static final String TEETH = "teeth";

    /**
     * Error weight of the eyeballs. Unweighted, the queue reduces each eye to a tetrahedron by 304
     * triangles (a small sphere costs little geometric error) while the tongue, hidden most of the
     * time, keeps 46; the weight keeps the eyes round as long as the budget allows.
     */
    static final double EYE_WEIGHT = 50;

    /**
     * Largest share of a level an optional part may keep. A part whose seams and closures stop it
     * above this (the tongue: about 44 triangles at 193) is left out instead, and its triangles go
     * to the face.
     */
    static final double OPTIONAL_SHARE = 0.15;

    /**
     * Radius around the upper incisors' edge, in f/v, of the lower lip that {@link #lipOverTeeth}
     * keeps (model units: 6 mm, five skin vertices on the default head). Coarser, that lip is a
     * chord the tooth edge pokes through at 304 and 193 triangles; the tooth itself cannot be
     * pulled back (it is feature point 9.10, and moving it in viseme8 only turns a coarse tooth
     * triangle over).
     */
    static final double LIP_TOOTH_RADIUS = 0.006;

    /**
     * How far a target must lower the chin (feature point 2.1, model units: 3 mm) to count as
     * opening the jaw for {@link #lipOverTeeth}.
     */
    static final double JAW_OPEN = 0.003;

    /**
     * Radius around the upper incisors' edge of the skin {@link #lipOverTeeth} keeps in the
     * jaw-open poses (model units: 10 mm). At 6 mm the upper lip over the edge was a chord the edge
     * poked through at 304 triangles in viseme1. In the swapped levels (24 December 2026) the teeth
     * stay inside at every level that keeps them with the lower lip's f/v locks alone, and the
     * levels at 922, 552 and 304 measure the same; at 193 the worst pose falls from 7.290 to 6.333
     * % without these, but target-blind's falls to 5.079 %, ahead of it, so they stay ({@code
     * ConstraintPrice}, test scope; docs/simplification.md, "What the animation constraints cost").
     */
    static final double UPPER_LIP_RADIUS = 0.010;

    private HeadLevels() {}

    /**
     * The head at {@code triangles} (within 1 %), leaving out optional parts only when that count
     * cannot be reached otherwise. The result's {@code reachedTarget()} is false when even without
     * every optional part the count is out of reach (its note says how far it got). The lower lip
     * over the upper teeth in f/v ({@link #lipOverTeeth}) is locked while the teeth are kept.
     */
    public static MorphAwareSimplifier.Result simplify(
            MorphMesh master, int triangles, boolean morphAware) {
        return simplify(master, triangles, morphAware, false);
    }

    /**
     * {@link #simplify(MorphMesh, int, boolean)} with {@link
     * MorphAwareSimplifier.Options.Builder#interiorError} as given and {@link
     * MorphAwareSimplifier.Options.Builder#optimalPlacement} in {@code placedParts} (off and none
     * for the shipped levels: docs/simplification.md says why).
     */
    public static MorphAwareSimplifier.Result simplify(
            MorphMesh master,
            int triangles,
            boolean morphAware,
            boolean interiorError,
            String... placedParts) {
        return simplify(
                master, triangles, morphAware, interiorError, lipOverTeeth(master), placedParts);
    }

    /**
     * {@link #simplify(MorphMesh, int, boolean, boolean, String...)} with {@code lipLocks} (skin
     * vertices of {@code master}) locked while the teeth are kept, instead of {@link
     * #lipOverTeeth}'s: the shipped levels never take another set; {@code ConstraintPrice} (test
     * scope) measures what the locks cost.
     */
    static MorphAwareSimplifier.Result simplify(
            MorphMesh master,
            int triangles,
            boolean morphAware,
            boolean interiorError,
            int[] lipLocks,
            String... placedParts) {
        List<String> present = new ArrayList<>();
        for (var part : master.base().parts()) {
            present.add(part.name());
        }
        List<String> drop = new ArrayList<>();
        MorphAwareSimplifier.Result r =
                run(master, triangles, morphAware, interiorError, drop, lipLocks, placedParts);
        MorphAwareSimplifier.Result best = r;
        for (String part : OPTIONAL_PARTS) {
            if (r.reachedTarget() && !tooLarge(r, part)) {
                continue;
            }
            if (!present.contains(part) || drop.size() + 1 >= present.size()) {
                continue;
            }
            drop.add(part);
            r = run(master, triangles, morphAware, interiorError, drop, lipLocks, placedParts);
            if (r.reachedTarget() || r.triangleCount() < best.triangleCount()) {
                best = r;
            }
        }
        return r.reachedTarget() ? r : best;
    }

    /**
     * {@code r}, a level of {@code master}, with its vertices fitted to the master's surface in
     * every pose ({@link MorphAwareSimplifier.Result#fit}; in the neutral where {@code morphAware}
     * is false, as a target-blind level is made), the teeth kept behind the skin: a tooth vertex
     * the fit takes outside the skin in some pose stays where the simplifier left it (and the fit
     * is solved again), and if that does not keep every tooth inside, the level is left unfitted.
     * Tuck the eyes afterwards ({@link #tuckEyes}).
     */
    public static MorphAwareSimplifier.Result fitted(
            MorphMesh master, MorphAwareSimplifier.Result r, boolean morphAware) {
        java.util.Set<Integer> inside = inEveryPose(r.mesh(), TEETH);
        java.util.TreeSet<Integer> fixed = new java.util.TreeSet<>();
        for (int round = 0; round < 4; round++) {
            MorphAwareSimplifier.Result f =
                    r.fit(master, morphAware, fixed.stream().mapToInt(Integer::intValue).toArray());
            java.util.Set<Integer> out = new java.util.TreeSet<>(inside);
            out.removeAll(inEveryPose(f.mesh(), TEETH));
            if (out.isEmpty()) {
                return f;
            }
            if (!fixed.addAll(out)) {
                break;
            }
        }
        return r;
    }

    /** The vertices of part {@code inner} inside the skin in every pose of {@code level}. */
    static java.util.Set<Integer> inEveryPose(MorphMesh level, String inner) {
        java.util.Set<Integer> in = new java.util.TreeSet<>();
        MeshPart skin = level.base().part("skin");
        MeshPart q = level.base().part(inner);
        if (skin == null || q == null) {
            return in;
        }
        for (int i = 0; i < q.indexCount(); i++) {
            in.add(q.index(i));
        }
        for (int pose = 0; pose <= level.targets().size() && !in.isEmpty(); pose++) {
            float[] p =
                    PoseDistances.posed(
                            level.base(), pose == 0 ? null : level.targets().get(pose - 1));
            in.removeIf(v -> !InsideTest.inside(p, skin, v));
        }
        return in;
    }

    /**
     * A level as the shipped assets are made ({@code simplify --swap}): {@link #simplify}, then
     * each quad's diagonal swapped where the other one follows the master more closely without
     * moving the texture ({@link MorphAwareSimplifier.Result#swap}; judged in every pose when
     * {@code morphAware}, else in the neutral). About 7 times the CPU of {@link #simplify} alone at
     * 922 triangles (docs/simplification.md, "Swapping, measured"), spent once when the assets are
     * built; tuck the eyes afterwards ({@link #tuckEyes}).
     */
    public static MorphAwareSimplifier.Result shipped(
            MorphMesh master, int triangles, boolean morphAware) {
        return simplify(master, triangles, morphAware).swap(master, morphAware);
    }

    /** The level the shipped assets hold: {@link #shipped} with the eyeballs tucked in. */
    public static MorphMesh level(MorphMesh master, int triangles) {
        return tuckEyes(shipped(master, triangles, true).mesh());
    }

    /**
     * The level with its eyeballs and teeth tucked behind the skin. A coarse lid is a chord over
     * the eye, and a few eyeball vertices near the lid margin end up in front of it in some pose; a
     * coarse upper lip in f/v (the lower lip tucked under the upper teeth) lets a tooth corner
     * through (a handful of vertices per level on the default head; none in the master). Each such
     * vertex is moved toward the centre of its half of the part (left or right of x = 0), 3 % of
     * the way at a time, at most 21 times, until it is inside the skin in every pose (parity of a
     * ray's crossings with the skin). The base position moves and the deltas stay, so the move
     * holds in every pose; the part loses a little roundness where the skin cuts.
     */
    public static MorphMesh tuckEyes(MorphMesh level) {
        return tuckInside(level, EYES);
    }

    private static MorphMesh tuckInside(MorphMesh level, String inner) {
        Mesh b = level.base();
        MeshPart skin = b.part("skin");
        MeshPart eyes = b.part(inner);
        if (skin == null || eyes == null) {
            return level;
        }
        float[] pos = b.positions();
        boolean[] isEye = new boolean[b.vertexCount()];
        for (int i = 0; i < eyes.indexCount(); i++) {
            isEye[eyes.index(i)] = true;
        }
        // each eye's centre: the mean of its vertices, the two eyes told apart by the sign of x
        double[][] centre = new double[2][3];
        int[] count = new int[2];
        for (int v = 0; v < isEye.length; v++) {
            if (isEye[v]) {
                int e = pos[3 * v] < 0 ? 0 : 1;
                count[e]++;
                for (int c = 0; c < 3; c++) {
                    centre[e][c] += pos[3 * v + c];
                }
            }
        }
        for (int e = 0; e < 2; e++) {
            for (int c = 0; c < 3; c++) {
                centre[e][c] /= Math.max(count[e], 1);
            }
        }
        List<float[]> poses = new ArrayList<>();
        boolean moved = false;
        for (int v = 0; v < isEye.length; v++) {
            if (!isEye[v]) {
                continue;
            }
            double[] c = centre[pos[3 * v] < 0 ? 0 : 1];
            double[] start = {pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]};
            for (int step = 0;
                    step <= 20 && outsideInSomePose(level, skin, pos, v, poses);
                    step++) {
                double f = 1 - 0.03 * (step + 1);
                for (int k = 0; k < 3; k++) {
                    pos[3 * v + k] = (float) (c[k] + (start[k] - c[k]) * f);
                }
                moved = true;
            }
        }
        if (!moved) {
            return level;
        }
        Mesh tucked =
                new Mesh(
                        pos,
                        b.normals(),
                        b.texCoords(),
                        b.parts(),
                        new ArrayList<>(b.materials().values()),
                        new ArrayList<>(b.textures().values()));
        return new MorphMesh(
                tucked, level.targets(), new ArrayList<>(level.featurePoints().values()));
    }

    private static boolean outsideInSomePose(
            MorphMesh m, MeshPart skin, float[] base, int v, List<float[]> cache) {
        if (cache.isEmpty()) {
            cache.add(null);
            for (MorphTarget t : m.targets()) {
                cache.add(PoseDistances.posed(m.base(), t));
            }
        }
        for (int p = 0; p < cache.size(); p++) {
            float[] pose = cache.get(p);
            float[] at = pose == null ? base : pose;
            if (pose != null) {
                // eyeball vertices have no deltas: the pose's copy takes the moved base position
                for (int k = 0; k < 3; k++) {
                    pose[3 * v + k] = base[3 * v + k] + delta(m, p - 1, v, k);
                }
            }
            if (!InsideTest.inside(at, skin, v)) {
                return true;
            }
        }
        return false;
    }

    private static float delta(MorphMesh m, int target, int v, int k) {
        MorphTarget t = m.targets().get(target);
        int[] tv = t.verticesView();
        for (int i = 0; i < tv.length; i++) {
            if (tv[i] == v) {
                return t.positionDeltasView()[3 * i + k];
            }
        }
        return 0;
    }

    private static boolean tooLarge(MorphAwareSimplifier.Result r, String part) {
        for (var p : r.mesh().base().parts()) {
            if (p.name().equals(part)) {
                return p.triangleCount() > OPTIONAL_SHARE * r.triangleCount();
            }
        }
        return false;
    }

    private static MorphAwareSimplifier.Result run(
            MorphMesh master,
            int triangles,
            boolean morphAware,
            boolean interiorError,
            List<String> drop,
            int[] lipLocks,
            String[] placedParts) {
        List<String> placed = new ArrayList<>(java.util.Arrays.asList(placedParts));
        placed.removeAll(drop); // a part left out of the level has nothing to place
        return MorphAwareSimplifier.simplify(
                master,
                MorphAwareSimplifier.Options.builder()
                        .targetTriangles(triangles)
                        .morphAware(morphAware)
                        .dropParts(drop.toArray(new String[0]))
                        .partWeight(EYES, EYE_WEIGHT)
                        .lockedVertices(drop.contains(TEETH) ? new int[0] : lipLocks)
                        .optimalPlacement(placed.toArray(new String[0]))
                        .interiorError(interiorError)
                        .build());
    }

    /**
     * The skin vertices within {@link #LIP_TOOTH_RADIUS} of the upper incisors' edge (feature point
     * 9.10) in f/v (viseme8), where the lower lip tucks under the upper teeth, and in every pose
     * that opens the jaw (the chin, 2.1, lowered by at least {@link #JAW_OPEN}), where the upper
     * lip is all that covers the teeth: locked while the teeth are part of the level, so the teeth
     * stay behind the lips in every pose. Empty when the head has no such point, target or skin.
     */
    static int[] lipOverTeeth(MorphMesh master) {
        return lipOverTeeth(master, true);
    }

    /**
     * {@link #lipOverTeeth(MorphMesh)}, or with {@code jawOpen} false the lower lip in f/v alone
     * (what the upper lip's locks in the jaw-open poses add is measured by {@code ConstraintPrice},
     * test scope).
     */
    static int[] lipOverTeeth(MorphMesh master, boolean jawOpen) {
        var fp = master.featurePoints().get("9.10");
        var chin = master.featurePoints().get("2.1");
        MorphTarget fv = master.target("viseme8");
        MeshPart skin = master.base().part("skin");
        if (fp == null || fv == null || skin == null) {
            return new int[0];
        }
        List<MorphTarget> poses = new ArrayList<>();
        poses.add(fv);
        for (int t = 0; jawOpen && chin != null && t < master.targets().size(); t++) {
            // the chin lowered (-Y) by the target
            if (master.targets().get(t) != fv && -delta(master, t, chin.vertex(), 1) >= JAW_OPEN) {
                poses.add(master.targets().get(t));
            }
        }
        int e = fp.vertex();
        java.util.TreeSet<Integer> near = new java.util.TreeSet<>();
        for (MorphTarget t : poses) {
            double r = t == fv ? LIP_TOOTH_RADIUS : UPPER_LIP_RADIUS;
            float[] p = PoseDistances.posed(master.base(), t);
            for (int i = 0; i < skin.indexCount(); i++) {
                int v = skin.index(i);
                double dx = p[3 * v] - p[3 * e], dy = p[3 * v + 1] - p[3 * e + 1];
                double dz = p[3 * v + 2] - p[3 * e + 2];
                if (dx * dx + dy * dy + dz * dz < r * r) {
                    near.add(v);
                }
            }
        }
        int[] out = new int[near.size()];
        int k = 0;
        for (int v : near) {
            out[k++] = v;
        }
        return out;
    }

    /** Every level of {@link #PAPER_LEVELS}, morph-aware, finest first. */
    public static List<MorphMesh> paperLevels(MorphMesh master) {
        List<MorphMesh> out = new ArrayList<>();
        for (int n : PAPER_LEVELS) {
            out.add(level(master, n));
        }
        return out;
    }
}
