package org.mobiface.export.gltf;

import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * A morph-weight animation as glTF stores it: key times (seconds, strictly increasing) and, per
 * key, one weight per morph target of the model (keyframe-major: {@code k0: w0 .. wn, k1: ...}),
 * interpolated LINEAR. {@link GltfWriter} writes it as one animation with a {@code weights} channel
 * for every node whose mesh has the targets.
 *
 * <p>{@link #sparse} drops keys a linear interpolation of the kept ones reproduces: glTF's weights
 * sampler has one time axis for all targets of a mesh, so a key stays when any target needs it.
 *
 * <p>Immutable and thread-safe (arrays are copied in and out).
 */
public final class MorphAnimation {
    private final String name;
    private final float[] times;
    private final float[] weights;
    private final int targetCount;
    private final ObjectNode extras;

    /**
     * @param times key times, seconds, strictly increasing, at least one
     * @param weights {@code times.length × targetCount} values, keyframe-major
     * @param extras the animation's {@code extras} (audio, words, ...), or null
     */
    public MorphAnimation(
            String name, float[] times, float[] weights, int targetCount, ObjectNode extras) {
        if (times.length == 0 || weights.length != times.length * targetCount) {
            throw new IllegalArgumentException(
                    times.length + " keys × " + targetCount + " targets ≠ " + weights.length);
        }
        for (int k = 1; k < times.length; k++) {
            if (!(times[k] > times[k - 1])) {
                throw new IllegalArgumentException("key times must increase at key " + k);
            }
        }
        this.name = name;
        this.times = times.clone();
        this.weights = weights.clone();
        this.targetCount = targetCount;
        this.extras = extras == null ? null : extras.deepCopy();
    }

    public String name() {
        return name;
    }

    public int keyCount() {
        return times.length;
    }

    public int targetCount() {
        return targetCount;
    }

    public float[] times() {
        return times.clone();
    }

    /** Keyframe-major weights. */
    public float[] weights() {
        return weights.clone();
    }

    /** Weight of target {@code t} at key {@code k}. */
    public float weight(int k, int t) {
        return weights[k * targetCount + t];
    }

    public ObjectNode extras() {
        return extras == null ? null : extras.deepCopy();
    }

    /**
     * Weight of target {@code t} at time {@code time} as a glTF player computes it: LINEAR between
     * the keys around it, the first or last key's value outside them.
     */
    public float sample(double time, int t) {
        int hi = Arrays.binarySearch(times, (float) time);
        if (hi >= 0) {
            return weight(hi, t);
        }
        hi = -hi - 1;
        if (hi == 0) {
            return weight(0, t);
        }
        if (hi == times.length) {
            return weight(times.length - 1, t);
        }
        int lo = hi - 1;
        double u = (time - times[lo]) / (times[hi] - times[lo]);
        return (float) (weight(lo, t) + u * (weight(hi, t) - weight(lo, t)));
    }

    /**
     * The same animation with only the keys needed so that, at every dropped key's time, the linear
     * interpolation of the kept keys is within {@code maxError} of every weight (the first and last
     * keys always stay). Greedy: from a kept key, the next kept key is the farthest one whose
     * straight segment reproduces all keys in between; not the fewest keys possible, but the bound
     * holds at every time, not only at key times: between two neighbouring dense keys both curves
     * are straight, so their difference is too, and it is largest at an end.
     */
    public MorphAnimation sparse(double maxError) {
        int n = times.length;
        List<Integer> kept = new ArrayList<>();
        kept.add(0);
        int anchor = 0;
        while (anchor < n - 1) {
            int next = anchor + 1;
            while (next + 1 < n && fits(anchor, next + 1, maxError)) {
                next++;
            }
            kept.add(next);
            anchor = next;
        }
        float[] t = new float[kept.size()];
        float[] w = new float[kept.size() * targetCount];
        for (int i = 0; i < kept.size(); i++) {
            int k = kept.get(i);
            t[i] = times[k];
            System.arraycopy(weights, k * targetCount, w, i * targetCount, targetCount);
        }
        return new MorphAnimation(name, t, w, targetCount, extras);
    }

    /** Whether the segment from key a to key b reproduces every key strictly between them. */
    private boolean fits(int a, int b, double maxError) {
        double span = times[b] - times[a];
        for (int k = a + 1; k < b; k++) {
            double u = (times[k] - times[a]) / span;
            for (int t = 0; t < targetCount; t++) {
                double wa = weights[a * targetCount + t];
                double wb = weights[b * targetCount + t];
                double lerp = wa + u * (wb - wa);
                if (Math.abs(lerp - weights[k * targetCount + t]) > maxError) {
                    return false;
                }
            }
        }
        return true;
    }
}
