package org.mobiface.core.head;

/**
 * The smooth shaping functions the head is sculpted and painted with. They use only IEEE arithmetic
 * (no library transcendental functions), so results are bit-identical on every JVM, and they are
 * cheap enough to run for every texel. Stateless and thread-safe.
 */
final class Falloff {
    private Falloff() {}

    /** Hermite step: 0 below e0, 1 above e1 (e0 > e1 allowed: a falling step). */
    static double smoothstep(double e0, double e1, double x) {
        double t = (x - e0) / (e1 - e0);
        if (t <= 0) {
            return 0;
        }
        if (t >= 1) {
            return 1;
        }
        return t * t * (3 - 2 * t);
    }

    /**
     * A bell with the shape of exp(-r²), given r²: (1 − r²/16)^16, within about 1% of the Gaussian
     * where it matters and exactly 0 from r² = 16 on.
     */
    static double bell(double r2) {
        if (r2 >= 16) {
            return 0;
        }
        double a = 1 - r2 / 16;
        a *= a;
        a *= a;
        a *= a;
        return a * a;
    }

    /** bell(r²) of one offset. */
    static double gauss(double r) {
        return bell(r * r);
    }

    /** bell of two offsets. */
    static double gauss2(double a, double b) {
        return bell(a * a + b * b);
    }
}
