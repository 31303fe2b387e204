package org.mobiface.core.meshopt;

/**
 * The post-decoding filters of {@code EXT_meshopt_compression} (Appendix B of the specification),
 * applied in place to {@code count} elements of decoded bytes. The specification fixes results to
 * one unit in the last place; these use float arithmetic as the specification's pseudocode does and
 * round half away from zero.
 *
 * <p>Inputs the specification calls unspecified (a zero "one" component, an exponent outside [-100,
 * 100]) give some value without failing; the output has the same size as the input, so no filter
 * can read or write outside it. Stateless and thread-safe; allocates nothing.
 */
final class MeshoptFilters {
    private MeshoptFilters() {}

    /** Octahedral unit vectors: stride 4 (four 8-bit components) or 8 (four 16-bit). */
    static void octahedral(byte[] b, int count, int stride) {
        boolean wide = stride == 8;
        float max = wide ? 32767f : 127f;
        for (int i = 0; i < count; i++) {
            int o = i * stride;
            float one = wide ? s16(b, o + 4) : b[o + 2];
            float x = (wide ? s16(b, o) : b[o]) / one;
            float y = (wide ? s16(b, o + 2) : b[o + 1]) / one;
            float z = 1f - Math.abs(x) - Math.abs(y);
            float t = Math.min(z, 0f); // fold the negative hemisphere back
            x -= Math.copySign(t, x);
            y -= Math.copySign(t, y);
            float len = (float) Math.sqrt(x * x + y * y + z * z);
            x /= len;
            y /= len;
            z /= len;
            int rx = round(x * max, max), ry = round(y * max, max), rz = round(z * max, max);
            if (wide) {
                put16(b, o, rx);
                put16(b, o + 2, ry);
                put16(b, o + 4, rz);
            } else {
                b[o] = (byte) rx;
                b[o + 1] = (byte) ry;
                b[o + 2] = (byte) rz;
            }
        }
    }

    /** Quaternions with the largest component dropped: stride 8 (four 16-bit components). */
    static void quaternion(byte[] b, int count) {
        float range = (float) (1.0 / Math.sqrt(2.0));
        for (int i = 0; i < count; i++) {
            int o = 8 * i;
            int last = s16(b, o + 6);
            float one = last | 3;
            float x = s16(b, o) / one * range;
            float y = s16(b, o + 2) / one * range;
            float z = s16(b, o + 4) / one * range;
            float w = (float) Math.sqrt(Math.max(0f, 1f - x * x - y * y - z * z));
            int maxComp = last & 3;
            put16(b, o + 2 * ((maxComp + 1) & 3), round(x * 32767f, 32767f));
            put16(b, o + 2 * ((maxComp + 2) & 3), round(y * 32767f, 32767f));
            put16(b, o + 2 * ((maxComp + 3) & 3), round(z * 32767f, 32767f));
            put16(b, o + 2 * maxComp, round(w * 32767f, 32767f));
        }
    }

    /** Floats as a signed 8-bit exponent over a signed 24-bit mantissa: any multiple of 4. */
    static void exponential(byte[] b, int count, int stride) {
        int words = count * (stride >>> 2);
        for (int i = 0; i < words; i++) {
            int o = 4 * i;
            int v =
                    (b[o] & 0xFF)
                            | (b[o + 1] & 0xFF) << 8
                            | (b[o + 2] & 0xFF) << 16
                            | b[o + 3] << 24;
            int e = v >> 24;
            int m = (v << 8) >> 8;
            int f = Float.floatToRawIntBits(Math.scalb((float) m, e));
            b[o] = (byte) f;
            b[o + 1] = (byte) (f >>> 8);
            b[o + 2] = (byte) (f >>> 16);
            b[o + 3] = (byte) (f >>> 24);
        }
    }

    private static int s16(byte[] b, int o) {
        return (short) ((b[o] & 0xFF) | (b[o + 1] << 8));
    }

    private static void put16(byte[] b, int o, int v) {
        b[o] = (byte) v;
        b[o + 1] = (byte) (v >>> 8);
    }

    /** Rounds half away from zero into [-max, max]; NaN (a zero "one") becomes 0. */
    private static int round(float v, float max) {
        if (!(v == v)) {
            return 0;
        }
        float c = Math.max(-max, Math.min(max, v));
        return (int) (c >= 0 ? c + 0.5f : c - 0.5f);
    }
}
