package org.mobiface.core.format;

import org.mobiface.core.InvalidInputException;

/**
 * Tokens of the line-oriented text formats (OBJ, MTL, role tables) as their parsers check them: a
 * number that must be finite, a token cut short for the one-line error message. Stateless.
 */
public final class TextTokens {
    private TextTokens() {}

    /**
     * A decimal number as OBJ writes them ({@code -1.5}, {@code 2e-3}); NaN, infinities, hex and
     * Java's {@code f}/{@code d} suffixes are refused.
     */
    public static float number(String t, String source, int line) {
        int len = t.length();
        boolean digits = false;
        boolean ok = len > 0 && len < 64;
        for (int i = 0; i < len && ok; i++) {
            char c = t.charAt(i);
            if (c >= '0' && c <= '9') {
                digits = true;
            } else if (!(c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E')) {
                ok = false;
            }
        }
        if (ok && digits) {
            try {
                float f = Float.parseFloat(t);
                if (!Float.isNaN(f) && !Float.isInfinite(f)) {
                    return f;
                }
            } catch (NumberFormatException e) {
                // fall through to the message below
            }
        }
        throw InvalidInputException.at(
                source, line, -1, "expected a finite number, got '" + clip(t) + "'");
    }

    /** A token cut to 40 characters for an error message. */
    public static String clip(String t) {
        return t.length() > 40 ? t.substring(0, 40) + "..." : t;
    }
}
