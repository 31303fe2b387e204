package org.mobiface.core.anim;

import java.util.Arrays;

/**
 * The paper's keyframe interpolation ({@link InterpolationMode#LINEAR}) and its eased variant
 * ({@link InterpolationMode#SMOOTH}). A keyframe sits at every phone start with the phone's viseme;
 * one more rest keyframe sits at the end of the last phone (or segment), so the mouth closes as the
 * speech ends, and stays at rest after it. Gaps between phones start with a rest keyframe (see
 * {@link VisemeSegments}).
 *
 * <p>Smooth also holds the lip contacts ({@link ContactGates}): smoothstep alone leaves a b/m/p
 * closed only at its phone start, and smooth is not the paper, so it keeps its contacts like
 * coarticulated does. Linear is equations 1 and 2 exactly, with no gate.
 *
 * <p>Keys are parallel arrays (time, target index); evaluation binary-searches the interval.
 * Immutable and thread-safe; {@link #evaluate} allocates nothing.
 */
final class KeyframeVisemeTrack implements VisemeTrack {
    private final int visemeCount;
    private final boolean smooth;
    private final double[] keyTime;
    private final int[] keyTarget;
    private final boolean[] keyContact;
    private final VisemeSegments segments;
    private final ContactGates gates; // smooth only: linear stays equations 1 and 2

    KeyframeVisemeTrack(VisemeSegments segments, int visemeCount, boolean smooth) {
        this.visemeCount = visemeCount;
        this.smooth = smooth;
        this.segments = segments;
        int n = segments.count;
        this.gates = smooth ? new ContactGates(segments) : null;
        if (n == 0) {
            keyTime = new double[0];
            keyTarget = new int[0];
            keyContact = new boolean[0];
            return;
        }
        keyTime = new double[n + 1];
        keyTarget = new int[n + 1];
        keyContact = new boolean[n + 1];
        System.arraycopy(segments.start, 0, keyTime, 0, n);
        System.arraycopy(segments.target, 0, keyTarget, 0, n);
        for (int i = 0; i < n; i++) {
            keyContact[i] = segments.phoneClass[i].guaranteesContact();
        }
        keyTime[n] = segments.end[n - 1];
        keyTarget[n] = VisemeSegments.REST;
    }

    @Override
    public float evaluate(double t, float[] out) {
        Arrays.fill(out, 0, visemeCount, 0f);
        int n = keyTime.length;
        if (n == 0 || t < keyTime[0]) {
            return 0f;
        }
        int k = Arrays.binarySearch(keyTime, t);
        if (k < 0) {
            k = -k - 2; // keyTime[k] < t < keyTime[k + 1]; key times strictly increase
        }
        if (k >= n - 1) {
            if (keyTarget[n - 1] >= 0) {
                out[keyTarget[n - 1]] = 1f;
            }
            return 0f; // the closing rest key
        }
        // Paper, equations 1 and 2: v(t) = v(t0)·(1 − ω) + v(t1)·ω, ω = (t − t0) / (t1 − t0).
        // With one weight per viseme target, v(t0)'s target gets 1 − ω and v(t1)'s gets ω; the rest
        // viseme is M0 itself and adds nothing. Smooth eases ω, keeping its end points.
        double omega = (t - keyTime[k]) / (keyTime[k + 1] - keyTime[k]);
        if (smooth) {
            omega = EnvelopeTrack.smoothstep(omega);
        }
        int from = keyTarget[k];
        int to = keyTarget[k + 1];
        if (from >= 0) {
            out[from] += (float) (1 - omega);
        }
        if (to >= 0) {
            out[to] += (float) omega;
        }
        if (gates != null) {
            return gates.apply(t, segments.indexAt(t), out, visemeCount);
        }
        // Linear: the contact share is the keyframe weight of the contact phones, so the lips are
        // as closed as equations 1 and 2 close them and no emotion holds them apart there.
        return (float) ((keyContact[k] ? 1 - omega : 0) + (keyContact[k + 1] ? omega : 0));
    }
}
