package org.mobiface.core.mpeg4;

import java.util.LinkedHashMap;
import java.util.Map;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;

/**
 * How open and how wide a face's mouth is, in MPEG-4 FAPU-normalised units, as the timeline's
 * {@code mouth{open,width}} reports it:
 *
 * <pre>
 *   open  = |2.2 − 2.3| / MNS0   (inner lip midpoints; negative if the lower lip is above the upper)
 *   width = |8.3 − 8.4| / MW0    (outer lip corners; 1 on the neutral face)
 * </pre>
 *
 * MNS0 and MW0 are the raw neutral distances of {@link Fapu}. The per-frame methods read only the
 * feature point map and the given array: no allocation. Thread-safe.
 */
public final class MouthMetrics {
    private MouthMetrics() {}

    /** Mouth opening of a posed mesh (positions: x,y,z per vertex of {@code model}). */
    public static double open(MorphMesh model, float[] positions) {
        int up = vertex(model, "2.2");
        int low = vertex(model, "2.3");
        float[] base = model.base().positionsView();
        double mns = Fapu.distance(base, vertex(model, "9.15"), up);
        double d = Fapu.distance(positions, up, low);
        return positions[3 * up + 1] >= positions[3 * low + 1] ? d / mns : -d / mns;
    }

    /** Mouth width of a posed mesh: lip-corner distance over the neutral's. */
    public static double width(MorphMesh model, float[] positions) {
        int l = vertex(model, "8.3");
        int r = vertex(model, "8.4");
        return Fapu.distance(positions, l, r) / Fapu.distance(model.base().positionsView(), l, r);
    }

    /** A target's mouth at weight 1 on its own. */
    public static Shape measure(MorphMesh model, String target) {
        MorphTarget t = model.target(target);
        if (t == null) {
            throw new IllegalArgumentException("model has no target " + target);
        }
        float[] p = model.base().positions();
        int[] v = t.verticesView();
        float[] d = t.positionDeltasView();
        for (int i = 0; i < v.length; i++) {
            p[3 * v[i]] += d[3 * i];
            p[3 * v[i] + 1] += d[3 * i + 1];
            p[3 * v[i] + 2] += d[3 * i + 2];
        }
        return new Shape(open(model, p), width(model, p));
    }

    /** Every target's mouth at weight 1, in target order. */
    public static Map<String, Shape> measureAll(MorphMesh model) {
        Map<String, Shape> out = new LinkedHashMap<>();
        for (MorphTarget t : model.targets()) {
            out.put(t.name(), measure(model, t.name()));
        }
        return out;
    }

    private static int vertex(MorphMesh model, String id) {
        FeaturePoint f = model.featurePoints().get(id);
        if (f == null) {
            throw new IllegalArgumentException("model has no feature point " + id);
        }
        return f.vertex();
    }

    /** A mouth's opening and width, FAPU-normalised. Immutable. */
    public static final class Shape {
        private final double open;
        private final double width;

        public Shape(double open, double width) {
            this.open = open;
            this.width = width;
        }

        public double open() {
            return open;
        }

        public double width() {
            return width;
        }

        @Override
        public String toString() {
            return String.format(java.util.Locale.ROOT, "open %.3f width %.3f", open, width);
        }
    }
}
