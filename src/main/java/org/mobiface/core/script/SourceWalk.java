package org.mobiface.core.script;

/**
 * Finds the source offset of one character of a text item by walking the source and the item's
 * collapsed text in step: whitespace runs in the source are one space in the text (or nothing at
 * its ends), tags, comments, processing instructions and CDATA brackets are skipped, and an entity
 * reference is the character it stands for. Used only to word an error message, so it gives up
 * (answers -1) rather than guess when the two disagree.
 *
 * <p>Stateless and thread-safe.
 */
final class SourceWalk {
    private SourceWalk() {}

    /**
     * @param from the source offset of the text's first character
     * @return the source offset of {@code text.charAt(index)}, or -1
     */
    static int offsetOf(String src, boolean markup, int from, String text, int index) {
        int i = from;
        int j = 0;
        boolean inCdata = false;
        while (i < src.length() && j < text.length()) {
            char c = src.charAt(i);
            if (markup && !inCdata && c == '<') {
                if (src.startsWith("<![CDATA[", i)) {
                    inCdata = true;
                    i += 9;
                } else {
                    i = skipMarkup(src, i);
                }
                continue;
            }
            if (inCdata && src.startsWith("]]>", i)) {
                inCdata = false;
                i += 3;
                continue;
            }
            if (SourceText.isSpace(c)) {
                i++;
                if (text.charAt(j) == ' ') {
                    if (j == index) {
                        return i - 1;
                    }
                    j++;
                }
                continue;
            }
            int width = 1;
            char decoded = c;
            if (markup && !inCdata && c == '&') {
                int semi = src.indexOf(';', i);
                if (semi < 0) {
                    return -1;
                }
                String entity = decode(src.substring(i + 1, semi));
                if (entity == null) {
                    return -1;
                }
                width = semi + 1 - i;
                if (j == index) {
                    return i;
                }
                if (!text.startsWith(entity, j)) {
                    return -1;
                }
                j += entity.length();
                i += width;
                continue;
            }
            if (text.charAt(j) == ' ') {
                j++; // a space the parser put between items of one text (a gap across a tag)
                continue;
            }
            if (text.charAt(j) != decoded) {
                return -1;
            }
            if (j == index) {
                return i;
            }
            j++;
            i++;
        }
        return -1;
    }

    private static int skipMarkup(String src, int i) {
        String end = src.startsWith("<!--", i) ? "-->" : src.startsWith("<?", i) ? "?>" : ">";
        int e = src.indexOf(end, i + 1);
        return e < 0 ? src.length() : e + end.length();
    }

    /**
     * The text of an entity reference's name ({@code amp}, {@code #233}, {@code #xE9}), or null.
     */
    private static String decode(String name) {
        switch (name) {
            case "amp":
                return "&";
            case "lt":
                return "<";
            case "gt":
                return ">";
            case "apos":
                return "'";
            case "quot":
                return "\"";
            default:
                break;
        }
        try {
            if (name.startsWith("#x") || name.startsWith("#X")) {
                return new String(Character.toChars(Integer.parseInt(name.substring(2), 16)));
            }
            if (name.startsWith("#")) {
                return new String(Character.toChars(Integer.parseInt(name.substring(1))));
            }
        } catch (IllegalArgumentException e) {
            return null;
        }
        return null;
    }
}
