package org.mobiface.core.anim;

import java.util.Arrays;

/**
 * Coarticulated viseme weights ({@link InterpolationMode#COARTICULATED}): every phone exerts a
 * dominance over time and each viseme target's weight is its phones' share of the total dominance
 * (Cohen &amp; Massaro 1993, "Modeling coarticulation in synthetic visual speech"), followed by
 * contact constraints that guarantee the closures a viewer checks.
 *
 * <p>Stages, all evaluated at the requested time:
 *
 * <ol>
 *   <li><b>Dominance.</b> Segment s with class parameters α, θ⁻, θ⁺ (see {@link PhoneClass}) has
 *       D_s(t) = α·exp(−θ·τ), τ the distance from t to the segment's core, θ = θ⁻ before the core
 *       (anticipation) and θ⁺ after it (carry-over). The core is the segment's centre, widened to
 *       end {@link #CORE_MARGIN_SECONDS} inside each edge for segments longer than twice that.
 *       Cohen &amp; Massaro measure from the centre; for a two-second pause that would let the
 *       previous vowel hold the mouth open for a second, so long segments get a plateau. The
 *       exponential is truncated at {@link #WINDOW_SECONDS} and shifted down so it reaches 0 there
 *       without a jump: each evaluation visits only the segments within the window.
 *   <li><b>Normalisation.</b> w_v(t) = Σ_{s: target(s)=v} D_s(t) / Σ_s D_s(t). Rest segments count
 *       in the denominator and drive no target, so the weights sum to at most 1.
 *   <li><b>Contact.</b> {@link ContactGates}: each b/m/p/em or f/v phone holds its target at
 *       exactly 1 (every other viseme 0) from its start to its end, easing in and out over at most
 *       the class's ramp outside the phone, never past a neighbouring centre.
 * </ol>
 *
 * <p>Limits: the rates are chosen by eye, not fitted to motion capture; the gate overrides the
 * dominance model near closures, so a very short closure between two long open vowels is a fast,
 * eased snap rather than a physically timed one.
 *
 * <p>Immutable and thread-safe; {@link #evaluate} allocates nothing.
 */
final class CoarticulatedVisemeTrack implements VisemeTrack {
    /** Segments longer than twice this hold full dominance except this close to their edges. */
    static final double CORE_MARGIN_SECONDS = 0.05;

    /**
     * Dominance beyond this distance from a core is 0 (exp(−12·0.5) ≈ 0.25 % at the slowest rate).
     */
    static final double WINDOW_SECONDS = 0.5;

    private final int visemeCount;
    private final VisemeSegments seg;
    private final double[] coreLo;
    private final double[] coreHi;
    private final double[] alpha;
    private final double[] rateBefore;
    private final double[] rateAfter;
    private final double[] floorBefore;
    private final double[] floorAfter;
    private final double[] scaleBefore; // α / (1 − floor), so that D(core) = α
    private final double[] scaleAfter;
    private final int[] influenceLo; // segments that can reach into segment i: influenceLo..Hi
    private final int[] influenceHi;
    private final ContactGates gates;

    CoarticulatedVisemeTrack(VisemeSegments segments, int visemeCount) {
        this.visemeCount = visemeCount;
        this.seg = segments;
        int n = segments.count;
        coreLo = new double[n];
        coreHi = new double[n];
        alpha = new double[n];
        rateBefore = new double[n];
        rateAfter = new double[n];
        floorBefore = new double[n];
        floorAfter = new double[n];
        scaleBefore = new double[n];
        scaleAfter = new double[n];
        influenceLo = new int[n];
        influenceHi = new int[n];
        for (int i = 0; i < n; i++) {
            dominanceOf(i);
        }
        gates = new ContactGates(segments);
        // A segment's dominance lies within [start − W, end + W]; both bounds increase with the
        // index, so two cursors find, for each segment, the range of segments reaching into it.
        int lo = 0;
        int hi = 0;
        for (int i = 0; i < n; i++) {
            lo = firstReaching(segments, lo, i);
            hi = lastReaching(segments, hi, i);
            influenceLo[i] = lo;
            influenceHi[i] = Math.max(hi, i);
        }
    }

    /**
     * Segment i's dominance parameters. The per-segment work is in methods of their own: a loop run
     * once per utterance stays in the interpreter for about a hundred utterances (see
     * VisemeSegments), a method called per segment is compiled within the first one or two.
     */
    private void dominanceOf(int i) {
        PhoneClass c = seg.phoneClass[i];
        double centre = seg.centre(i);
        double half = Math.max(0, 0.5 * (seg.end[i] - seg.start[i]) - CORE_MARGIN_SECONDS);
        coreLo[i] = centre - half;
        coreHi[i] = centre + half;
        alpha[i] = c.dominance;
        rateBefore[i] = c.anticipationRate;
        rateAfter[i] = c.carryOverRate;
        floorBefore[i] = StrictMath.exp(-c.anticipationRate * WINDOW_SECONDS);
        floorAfter[i] = StrictMath.exp(-c.carryOverRate * WINDOW_SECONDS);
        scaleBefore[i] = c.dominance / (1 - floorBefore[i]);
        scaleAfter[i] = c.dominance / (1 - floorAfter[i]);
    }

    /** From {@code lo} on, the first segment whose window reaches segment i. */
    private static int firstReaching(VisemeSegments segments, int lo, int i) {
        while (segments.end[lo] + WINDOW_SECONDS <= segments.start[i]) {
            lo++;
        }
        return lo;
    }

    /** From {@code hi} on, the last segment whose window reaches back into segment i. */
    private static int lastReaching(VisemeSegments segments, int hi, int i) {
        int n = segments.count;
        while (hi + 1 < n && segments.start[hi + 1] - WINDOW_SECONDS < segments.end[i]) {
            hi++;
        }
        return hi;
    }

    @Override
    public float evaluate(double t, float[] out) {
        Arrays.fill(out, 0, visemeCount, 0f);
        int n = seg.count;
        if (n == 0) {
            return 0f;
        }
        int i = seg.indexAt(t);
        double total = 0;
        for (int s = influenceLo[i], last = influenceHi[i]; s <= last; s++) {
            double d = dominance(s, t);
            if (d > 0) {
                total += d;
                int v = seg.target[s];
                if (v >= 0) {
                    out[v] += (float) d;
                }
            }
        }
        // total > 0: segment i itself lies within CORE_MARGIN of t's core, far inside the window.
        float inv = (float) (1 / total);
        for (int v = 0; v < visemeCount; v++) {
            out[v] = Math.min(1f, out[v] * inv);
        }
        // A contact gate reaches at most to the neighbouring centres, so only i-1..i+1 can apply.
        return gates.apply(t, i, out, visemeCount);
    }

    private double dominance(int s, double t) {
        double tau;
        if (t < coreLo[s]) {
            tau = coreLo[s] - t;
            return tau >= WINDOW_SECONDS
                    ? 0
                    : scaleBefore[s] * (StrictMath.exp(-rateBefore[s] * tau) - floorBefore[s]);
        }
        if (t > coreHi[s]) {
            tau = t - coreHi[s];
            return tau >= WINDOW_SECONDS
                    ? 0
                    : scaleAfter[s] * (StrictMath.exp(-rateAfter[s] * tau) - floorAfter[s]);
        }
        return alpha[s];
    }
}
