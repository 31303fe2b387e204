package org.mobiface.core.mpeg4;

import java.util.Map;
import org.mobiface.core.mesh.FeaturePoint;
import org.mobiface.core.mesh.MorphMesh;

/**
 * MPEG-4 facial animation parameter units of a neutral face (ISO/IEC 14496-2, section on FAPU):
 * distances between feature points of the neutral mesh. A FAP amplitude of 1024 moves its feature
 * point by one such distance, i.e. the unit itself is {@code distance / 1024}; {@link #unit} gives
 * that, the getters the raw distances (which the mouth metrics divide by).
 *
 * <ul>
 *   <li>ES0, eye separation: pupil 3.5 to pupil 3.6;
 *   <li>IRISD0, iris diameter: in the neutral face the distance between upper and lower eyelid, 3.1
 *       to 3.3 (left) and 3.2 to 3.4 (right), averaged;
 *   <li>ENS0, eye-nose separation: midpoint of the pupils to 9.15 (base of the nose);
 *   <li>MNS0, mouth-nose separation: 9.15 to 2.2 (inner upper lip midpoint);
 *   <li>MW0, mouth width: lip corners 8.3 to 8.4.
 * </ul>
 *
 * All are Euclidean distances in model units. Immutable and thread-safe.
 */
public final class Fapu {
    /** The five units. */
    public enum Unit {
        ES,
        IRISD,
        ENS,
        MNS,
        MW
    }

    private final double es0;
    private final double irisd0;
    private final double ens0;
    private final double mns0;
    private final double mw0;

    private Fapu(double es0, double irisd0, double ens0, double mns0, double mw0) {
        this.es0 = es0;
        this.irisd0 = irisd0;
        this.ens0 = ens0;
        this.mns0 = mns0;
        this.mw0 = mw0;
    }

    /**
     * Measures the units on a model's neutral mesh.
     *
     * @throws IllegalArgumentException if a feature point the units need is missing
     */
    public static Fapu of(MorphMesh model) {
        Map<String, FeaturePoint> fp = model.featurePoints();
        float[] p = model.base().positionsView();
        int[] need = new int[11];
        String[] ids = {"3.5", "3.6", "3.1", "3.3", "3.2", "3.4", "9.15", "2.2", "8.3", "8.4"};
        for (int i = 0; i < ids.length; i++) {
            FeaturePoint f = fp.get(ids[i]);
            if (f == null) {
                throw new IllegalArgumentException("model has no feature point " + ids[i]);
            }
            need[i] = f.vertex();
        }
        return of(
                p, need[0], need[1], need[2], need[3], need[4], need[5], need[6], need[7], need[8],
                need[9]);
    }

    public static Fapu of(
            float[] p,
            int pupilL,
            int pupilR,
            int lidTL,
            int lidBL,
            int lidTR,
            int lidBR,
            int noseBase,
            int innerUpperLip,
            int cornerL,
            int cornerR) {
        double es = distance(p, pupilL, pupilR);
        double irisd = (distance(p, lidTL, lidBL) + distance(p, lidTR, lidBR)) / 2;
        double mx = (p[3 * pupilL] + p[3 * pupilR]) / 2 - p[3 * noseBase];
        double my = (p[3 * pupilL + 1] + p[3 * pupilR + 1]) / 2 - p[3 * noseBase + 1];
        double mz = (p[3 * pupilL + 2] + p[3 * pupilR + 2]) / 2 - p[3 * noseBase + 2];
        double ens = StrictMath.sqrt(mx * mx + my * my + mz * mz);
        double mns = distance(p, noseBase, innerUpperLip);
        double mw = distance(p, cornerL, cornerR);
        return new Fapu(es, irisd, ens, mns, mw);
    }

    public static double distance(float[] p, int a, int b) {
        double dx = p[3 * a] - p[3 * b];
        double dy = p[3 * a + 1] - p[3 * b + 1];
        double dz = p[3 * a + 2] - p[3 * b + 2];
        return StrictMath.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /** ES0 in model units. */
    public double es0() {
        return es0;
    }

    /** IRISD0 in model units. */
    public double irisd0() {
        return irisd0;
    }

    /** ENS0 in model units. */
    public double ens0() {
        return ens0;
    }

    /** MNS0 in model units. */
    public double mns0() {
        return mns0;
    }

    /** MW0 in model units. */
    public double mw0() {
        return mw0;
    }

    /** The raw distance behind a unit. */
    public double distance(Unit unit) {
        switch (unit) {
            case ES:
                return es0;
            case IRISD:
                return irisd0;
            case ENS:
                return ens0;
            case MNS:
                return mns0;
            default:
                return mw0;
        }
    }

    /** One FAP unit, MPEG-4 style: the distance divided by 1024. */
    public double unit(Unit unit) {
        return distance(unit) / 1024.0;
    }
}
