package org.mobiface.core.anim;

/**
 * The lip contacts as constraints on the viseme weights: for each b/m/p/em or f/v segment a gate
 * g(t) is 1 over its held share of the phone (the whole phone for both classes, see {@link
 * PhoneClass}) and eases (smoothstep) to 0 over at most the class's ramp outside it, never past the
 * centre of a neighbouring segment. The weights become (1 − g)·w + g·e, e the one-hot vector of the
 * phone's target.
 *
 * <p>The gates of the two neighbours are applied first and the gate of the segment holding t last,
 * so inside a contact phone its own target is exactly 1 and every other viseme 0, even when the
 * neighbour is a contact too; ramps stop at neighbouring centres, so two ramps never overlap. Two
 * adjacent contacts with different targets (m f, p v) hand over directly within {@link
 * #HANDOVER_SECONDS} of their boundary, one target easing into the other (the lips go from closed
 * to the teeth without a jump; those few milliseconds are neither contact in full). Convex mixing
 * keeps each weight in [0,1] and the sum at most 1. Used by the coarticulated and the smooth
 * tracks; linear stays the paper's equations.
 *
 * <p>Immutable and thread-safe; {@link #apply} allocates nothing.
 */
final class ContactGates {
    private final VisemeSegments seg;
    private final boolean[] contact;
    private final double[] holdLo;
    private final double[] holdHi;
    private final double[] rampIn;
    private final double[] rampOut;
    private final double[] crossNext; // half-width of the hand-over to a next contact, or 0

    /**
     * Two contacts in a row with different targets (m f, p v) hand over directly, one target to the
     * other, over at most this on each side of their shared boundary (and at most a quarter of
     * either phone), so the lips move from closed to the teeth without a jump in the weights.
     */
    static final double HANDOVER_SECONDS = 0.015;

    ContactGates(VisemeSegments segments) {
        this.seg = segments;
        int n = segments.count;
        contact = new boolean[n];
        holdLo = new double[n];
        holdHi = new double[n];
        rampIn = new double[n];
        rampOut = new double[n];
        crossNext = new double[n];
        for (int i = 0; i < n; i++) {
            gate(i);
        }
    }

    /**
     * Segment i's gate, if it is a contact phone: a method of its own, as a loop run once per
     * utterance stays in the interpreter for about a hundred utterances (see VisemeSegments).
     */
    private void gate(int i) {
        VisemeSegments segments = seg;
        PhoneClass c = segments.phoneClass[i];
        if (!c.guaranteesContact()) {
            return;
        }
        int n = segments.count;
        double centre = segments.centre(i);
        double hold = 0.5 * c.contactShare * (segments.end[i] - segments.start[i]);
        double prevCentre = i > 0 ? segments.centre(i - 1) : Double.NEGATIVE_INFINITY;
        double nextCentre = i + 1 < n ? segments.centre(i + 1) : Double.POSITIVE_INFINITY;
        contact[i] = true;
        holdLo[i] = centre - hold;
        holdHi[i] = centre + hold;
        rampIn[i] = Math.min(c.contactRampSeconds, holdLo[i] - prevCentre);
        rampOut[i] = Math.min(c.contactRampSeconds, nextCentre - holdHi[i]);
        if (i > 0 && contact[i - 1] && segments.target[i - 1] != segments.target[i]) {
            crossNext[i - 1] =
                    Math.min(
                            HANDOVER_SECONDS,
                            0.25
                                    * Math.min(
                                            segments.end[i - 1] - segments.start[i - 1],
                                            segments.end[i] - segments.start[i]));
        }
    }

    /** Whether segment i is a contact phone. */
    boolean isContact(int i) {
        return contact[i];
    }

    /**
     * Applies the gates that reach t (segment i holds t) to {@code out[0..visemeCount)} and returns
     * the share of the weights the contacts now own, 1 − Π(1 − g): 1 inside a contact phone, 0 away
     * from every contact.
     */
    float apply(double t, int i, float[] out, int visemeCount) {
        double free = 1;
        int n = seg.count;
        if (i > 0) {
            free *= gate(i - 1, t, out, visemeCount);
        }
        if (i + 1 < n) {
            free *= gate(i + 1, t, out, visemeCount);
        }
        free *= gate(i, t, out, visemeCount);
        if (i > 0 && crossNext[i - 1] > 0 && t - seg.start[i] < crossNext[i - 1]) {
            handOver(i - 1, t, out, visemeCount);
            return 1f;
        }
        if (crossNext[i] > 0 && seg.end[i] - t < crossNext[i]) {
            handOver(i, t, out, visemeCount);
            return 1f;
        }
        return (float) (1 - free);
    }

    /**
     * Between contact a and contact a + 1: (1 − s)·e_a + s·e_(a+1), s eased across the boundary.
     */
    private void handOver(int a, double t, float[] out, int visemeCount) {
        double x = crossNext[a];
        double s = EnvelopeTrack.smoothstep((t - (seg.end[a] - x)) / (2 * x));
        for (int v = 0; v < visemeCount; v++) {
            out[v] = 0f;
        }
        if (seg.target[a] >= 0) {
            out[seg.target[a]] = (float) (1 - s);
        }
        if (seg.target[a + 1] >= 0) {
            out[seg.target[a + 1]] += (float) s;
        }
    }

    /** Mixes segment s's gate into the weights; returns 1 − g. */
    private double gate(int s, double t, float[] out, int visemeCount) {
        if (!contact[s]) {
            return 1;
        }
        double g = value(s, t);
        if (g <= 0) {
            return 1;
        }
        float keep = (float) (1 - g);
        for (int v = 0; v < visemeCount; v++) {
            out[v] *= keep;
        }
        int v = seg.target[s];
        if (v >= 0) {
            out[v] = Math.min(1f, out[v] + (float) g);
        }
        return 1 - g;
    }

    private double value(int s, double t) {
        if (t < holdLo[s]) {
            double d = holdLo[s] - t;
            return d >= rampIn[s] ? 0 : EnvelopeTrack.smoothstep(1 - d / rampIn[s]);
        }
        if (t > holdHi[s]) {
            double d = t - holdHi[s];
            return d >= rampOut[s] ? 0 : EnvelopeTrack.smoothstep(1 - d / rampOut[s]);
        }
        return 1;
    }
}
