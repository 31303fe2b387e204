package org.mobiface.core.script;

import java.util.Arrays;

/**
 * The decoded text of a script with the start of each line, so that an offset into it can be told
 * to a user as a 1-based line and column, the way the XML parser counts them.
 *
 * <p>Line breaks are LF, CR LF and a lone CR (XML normalises all three to LF, so the parser counts
 * them as one line each too). Columns count UTF-16 characters from 1, as the JDK's parser does: a
 * character outside the Basic Multilingual Plane takes two columns and a tab takes one.
 *
 * <p>Immutable and thread-safe.
 */
final class SourceText {
    private final String text;
    private final int[] lineStarts;
    private final int lineCount;

    SourceText(String text) {
        this.text = text;
        int[] starts = new int[64];
        int n = 1;
        int length = text.length();
        for (int i = 0; i < length; i++) {
            char c = text.charAt(i);
            boolean lineBreak =
                    c == '\n' || (c == '\r' && (i + 1 == length || text.charAt(i + 1) != '\n'));
            if (lineBreak) {
                if (n == starts.length) {
                    starts = Arrays.copyOf(starts, n * 2);
                }
                starts[n++] = i + 1;
            }
        }
        this.lineStarts = starts;
        this.lineCount = n;
    }

    String text() {
        return text;
    }

    int length() {
        return text.length();
    }

    char charAt(int offset) {
        return text.charAt(offset);
    }

    /**
     * The 1-based line of an offset (an offset at the very end belongs to the last line). An offset
     * before the text, which {@link #offset} gives when the parser's locator knows no position,
     * counts as the start of the text.
     */
    int line(int offset) {
        int i = Arrays.binarySearch(lineStarts, 0, lineCount, Math.max(0, offset));
        return i >= 0 ? i + 1 : -i - 1;
    }

    /** The 1-based column of an offset (clamped as for {@link #line}). */
    int column(int offset) {
        int o = Math.max(0, offset);
        return o - lineStarts[line(o) - 1] + 1;
    }

    /** The offset of a 1-based line and column as a parser's locator reports them, or -1. */
    int offset(int line, int column) {
        if (line < 1 || column < 1) {
            return -1;
        }
        int start = lineStarts[Math.min(line, lineCount) - 1];
        return Math.min(start + column - 1, text.length());
    }

    /**
     * Whitespace for the purpose of collapsing text: the four XML whitespace characters and every
     * Unicode space or separator (no-break space included), since a speech engine reads all of them
     * as a pause between words.
     */
    static boolean isSpace(char c) {
        return c == ' '
                || c == '\n'
                || c == '\t'
                || c == '\r'
                || Character.isWhitespace(c)
                || Character.isSpaceChar(c);
    }

    /** The first offset at or after {@code from} that is not {@link #isSpace whitespace}. */
    int skipSpace(int from) {
        int i = from;
        while (i < text.length() && isSpace(text.charAt(i))) {
            i++;
        }
        return i;
    }

    /**
     * The first offset at or after {@code from} that holds a character a reader would see as
     * content: skips whitespace, comments, processing instructions and the brackets of CDATA
     * sections. Used to find where a text item starts, since the parser's locator tells where an
     * event ends, not where its first word is. An unterminated construct stops the skip at its
     * start.
     */
    int skipSpaceAndMarkup(int from) {
        int i = from;
        int length = text.length();
        while (i < length) {
            char c = text.charAt(i);
            if (isSpace(c)) {
                i++;
            } else if (text.startsWith("<!--", i)) {
                int end = text.indexOf("-->", i + 4);
                if (end < 0) {
                    return i;
                }
                i = end + 3;
            } else if (text.startsWith("<?", i)) {
                int end = text.indexOf("?>", i + 2);
                if (end < 0) {
                    return i;
                }
                i = end + 2;
            } else if (text.startsWith("<![CDATA[", i)) {
                i += 9;
            } else if (text.startsWith("]]>", i)) {
                i += 3;
            } else {
                return i;
            }
        }
        return i;
    }

    /**
     * The offset just after the {@code >} that ends the tag starting at {@code tagStart}, honouring
     * quoted attribute values (which may hold a {@code >}), or the text's length if it never ends.
     */
    int tagEnd(int tagStart) {
        char quote = 0;
        for (int i = tagStart + 1; i < text.length(); i++) {
            char c = text.charAt(i);
            if (quote != 0) {
                if (c == quote) {
                    quote = 0;
                }
            } else if (c == '"' || c == '\'') {
                quote = c;
            } else if (c == '>') {
                return i + 1;
            }
        }
        return text.length();
    }
}
