package org.mobiface.core.head;

import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.TreeSet;
import org.mobiface.bench.ExternalSimplifierErrors;
import org.mobiface.bench.SimplifierComparison;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.mesh.MeshPart;
import org.mobiface.core.mesh.MorphAwareSimplifier;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.PoseDistances;

/**
 * What the animation constraints cost the default head's low levels (issue 15's simplifier row):
 * each level made as shipped ({@link HeadLevels#level}), then with constraints taken away, each
 * measured as {@code simplify --report} measures (worst pose, two-sided Hausdorff, % of the
 * diagonal) and checked for what the constraint was there for (teeth and eyeball vertices outside
 * the skin in some pose, {@code LevelChecks.eyesAndTeethStayInsideTheHead}). Every variant keeps
 * HeadLevels' part policy (optional parts left out only where the count needs it), the swap and the
 * eyes' tuck; none of them is shipped.
 *
 * <ul>
 *   <li>{@code shipped}: feature points and the lip locks ({@link HeadLevels#lipOverTeeth}: the
 *       lower lip in f/v and the upper lip in the jaw-open poses) locked.
 *   <li>{@code fv-lip-only}: the lower lip in f/v locked, not the upper lip.
 *   <li>{@code no-lip-locks}: the feature points alone locked.
 *   <li>{@code ...-blind}: the same, target-blind (ranked and swapped in the neutral), the report's
 *       baseline, which the shipped levels must stay ahead of.
 *   <li>{@code no-feature-points}: neither feature points nor lip locks (the lip locks hang on
 *       feature point 9.10); seams, part borders and closures still kept.
 *   <li>{@code no-feature-points-fit}: the same, fitted before the swap (as {@code simplify --fit
 *       --swap}, but without its guard that keeps the teeth behind the skin).
 * </ul>
 *
 * <p>Usage (test scope): {@code ConstraintPrice [--samples N] [--level 304,193,137]}; a bad
 * argument is one line on stderr and exit code 2. BENCHMARKS.md gives the run and its table.
 */
public final class ConstraintPrice {
    /** The variants in the order of the table. */
    static final List<String> VARIANTS =
            List.of(
                    "shipped",
                    "shipped-blind",
                    "fv-lip-only",
                    "fv-lip-only-blind",
                    "no-lip-locks",
                    "no-lip-locks-blind",
                    "no-feature-points",
                    "no-feature-points-fit");

    private ConstraintPrice() {}

    public static void main(String[] args) {
        try {
            int samples = 20000;
            int[] levels = {304, 193, 137};
            List<String> variants = VARIANTS;
            for (int i = 0; i < args.length; i++) {
                String a = args[i];
                if (i + 1 >= args.length) {
                    throw InvalidInputException.of(a, "needs a value (see the usage)");
                }
                String v = args[++i];
                switch (a) {
                    case "--samples" -> samples = ExternalSimplifierErrors.positive("--samples", v);
                    case "--level" -> {
                        String[] s = v.split(",");
                        levels = new int[s.length];
                        for (int k = 0; k < s.length; k++) {
                            levels[k] = ExternalSimplifierErrors.positive("--level", s[k]);
                        }
                    }
                    case "--variants" -> {
                        variants = List.of(v.split(","));
                        for (String name : variants) {
                            if (!VARIANTS.contains(name)) {
                                throw InvalidInputException.of(
                                        a,
                                        "unknown variant '"
                                                + name
                                                + "', expected one of "
                                                + VARIANTS);
                            }
                        }
                    }
                    default -> throw InvalidInputException.of(a, "unknown argument");
                }
            }
            MorphMesh master = DefaultHead.generate();
            System.out.println(
                    "| level | variant | triangles | locked vertices | worst pose | worst % |"
                            + " teeth / eye vertices outside the skin |");
            System.out.println("|---|---|---|---|---|---|---|");
            for (int n : levels) {
                for (String variant : variants) {
                    MorphAwareSimplifier.Result r = level(master, n, variant);
                    MorphMesh m = HeadLevels.tuckEyes(r.mesh());
                    PoseDistances.Pose worst = SimplifierComparison.worstPose(master, m, samples);
                    System.out.printf(
                            Locale.ROOT,
                            "| %d | %s | %d | %d | %s | %.3f | %d / %d |%n",
                            n,
                            variant,
                            m.base().triangleCount(),
                            r.lockedVertexCount(),
                            worst.name(),
                            worst.hausdorffPercent(),
                            outside(m, "teeth").size(),
                            outside(m, "eyes").size());
                }
            }
        } catch (InvalidInputException e) {
            System.err.println(e.getMessage());
            System.exit(2);
        }
    }

    /** One variant of {@link #VARIANTS} at {@code triangles}, swapped, eyes not yet tucked. */
    static MorphAwareSimplifier.Result level(MorphMesh master, int triangles, String variant) {
        boolean aware = !variant.endsWith("-blind");
        String base = aware ? variant : variant.substring(0, variant.length() - "-blind".length());
        MorphMesh input = master;
        MorphAwareSimplifier.Result r;
        switch (base) {
            case "shipped" -> r = HeadLevels.simplify(master, triangles, aware);
            case "fv-lip-only" ->
                    r =
                            HeadLevels.simplify(
                                    master,
                                    triangles,
                                    aware,
                                    false,
                                    HeadLevels.lipOverTeeth(master, false));
            case "no-lip-locks" ->
                    r = HeadLevels.simplify(master, triangles, aware, false, new int[0]);
            case "no-feature-points", "no-feature-points-fit" -> {
                input = new MorphMesh(master.base(), master.targets(), List.of());
                r = HeadLevels.simplify(input, triangles, aware);
                if (base.endsWith("-fit")) {
                    // without HeadLevels.fitted's teeth guard, which is a constraint too
                    r = r.fit(input, aware);
                }
            }
            default -> throw new IllegalArgumentException("unknown variant " + variant);
        }
        return r.swap(input, aware);
    }

    /** The vertices of part {@code inner} outside the skin in some pose (none if no such part). */
    static Set<Integer> outside(MorphMesh m, String inner) {
        Set<Integer> out = new TreeSet<>();
        MeshPart q = m.base().part(inner);
        if (q == null) {
            return out;
        }
        for (int i = 0; i < q.indexCount(); i++) {
            out.add(q.index(i));
        }
        out.removeAll(HeadLevels.inEveryPose(m, inner));
        return out;
    }
}
