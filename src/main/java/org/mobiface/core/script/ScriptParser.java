package org.mobiface.core.script;

import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CharsetEncoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.xml.parsers.SAXParserFactory;
import org.mobiface.core.InvalidInputException;

/**
 * Reads a script: the paper's emotion markup ({@code <speech>} with {@code <joy>} and the other
 * emotion elements), an SSML-style {@code <speak>} with breaks, marks and EmotionML-style {@code
 * <emotion>}, or plain text. docs/markup.md is the user's reference; this class is its
 * implementation.
 *
 * <p>The order of the checks is the order a user's mistakes should be reported in: size first
 * (cheap, and it bounds everything after it), then binary garbage with its byte offset, then the
 * prolog (a DOCTYPE is refused before any XML parser sees it, so no DTD, entity or external file is
 * ever touched), then the markup itself through the SAX parser of {@code javax.xml}, configured to
 * refuse DTDs a second time ({@link MarkupReader}).
 *
 * <p>Stateless and thread-safe.
 */
public final class ScriptParser {
    /** The largest script accepted, in bytes of UTF-8. */
    public static final int MAX_BYTES = 1_000_000;

    /** The deepest element nesting accepted, the root element counting as 1. */
    public static final int MAX_DEPTH = 32;

    /** The longest single {@code <break>}, in seconds (the limit Amazon Polly uses too). */
    public static final double MAX_BREAK_SECONDS = 10.0;

    /**
     * The longest total of all breaks in one script, in seconds. Without it, 20 bytes of markup
     * could ask for 10 s of audio each and a 1 MB script for days of silence.
     */
    public static final double MAX_TOTAL_BREAK_SECONDS = 600.0;

    /** The longest mark name, in characters. */
    public static final int MAX_MARK_NAME_LENGTH = 256;

    private static final Pattern ENCODING =
            Pattern.compile("\\sencoding\\s*=\\s*([\"'])([^\"']*)\\1");

    private ScriptParser() {}

    /**
     * Parses a script from its bytes, which must be UTF-8 (a UTF-8 byte order mark is skipped).
     *
     * @param sourceName the file or stream name used in error messages, e.g. {@code paper.xml}
     * @throws InvalidInputException for anything wrong with the input, naming the place
     */
    public static Script parse(String sourceName, byte[] content) {
        Objects.requireNonNull(sourceName, "sourceName");
        Objects.requireNonNull(content, "content");
        return parseText(sourceName, decode(sourceName, content));
    }

    /**
     * Parses a script from text; the same rules as for bytes apply to its UTF-8 encoding (byte
     * offsets in messages are offsets in that encoding).
     *
     * @throws InvalidInputException for anything wrong with the input, naming the place
     */
    public static Script parse(String sourceName, String content) {
        Objects.requireNonNull(sourceName, "sourceName");
        Objects.requireNonNull(content, "content");
        if (content.length() > MAX_BYTES) {
            // Every character is at least one byte: no need to encode 5 MB to refuse it.
            throw tooLarge(sourceName, "at least " + content.length());
        }
        return parse(sourceName, encode(sourceName, content));
    }

    private static Script parseText(String source, String text) {
        SourceText src = new SourceText(text);
        int first = src.skipSpace(0);
        if (first == src.length()) {
            throw InvalidInputException.of(
                    source,
                    "nothing to say: the input is "
                            + (text.isEmpty() ? "empty" : "only whitespace"));
        }
        if (!looksLikeMarkup(text, first)) {
            List<ScriptItem> items = new ArrayList<>();
            items.add(
                    new ScriptText(
                            collapse(text),
                            Emotion.NEUTRAL,
                            1.0,
                            null,
                            src.line(first),
                            src.column(first),
                            first));
            return new Script(source, items, src, false);
        }
        int root = checkProlog(source, src, first);
        if (root < 0) {
            throw InvalidInputException.of(
                    source, "nothing to say: there is no <speech> or <speak> element");
        }
        List<ScriptItem> items =
                MarkupReader.read(source, src, root, SAXParserFactory.newInstance());
        if (items.isEmpty()) {
            throw InvalidInputException.at(
                    source,
                    src.line(root),
                    src.column(root),
                    "nothing to say: the root element holds no text, break or mark");
        }
        return new Script(source, items, src, true);
    }

    /**
     * Markup if the first visible character opens a tag, or if a tag appears anywhere (then the
     * text before it is text outside the root, an error, rather than words to speak with the tags
     * read aloud). A {@code <} followed by a space or a digit ("I <3 you") is plain text.
     */
    private static boolean looksLikeMarkup(String text, int first) {
        if (text.charAt(first) == '<') {
            return true;
        }
        for (int i = text.indexOf('<', first); i >= 0; i = text.indexOf('<', i + 1)) {
            if (i + 1 < text.length()) {
                char c = text.charAt(i + 1);
                if (Character.isLetter(c)
                        || c == '_'
                        || c == ':'
                        || c == '/'
                        || c == '!'
                        || c == '?') {
                    return true;
                }
            }
        }
        return false;
    }

    /**
     * Walks the prolog (XML declaration, comments, processing instructions) up to the root element,
     * refusing a DOCTYPE, an encoding other than UTF-8 and any text before the root.
     *
     * @return the offset of the root element's {@code <}, or -1 if there is none; a construct this
     *     walk cannot follow (an unterminated comment) is left to the XML parser to report
     */
    private static int checkProlog(String source, SourceText src, int first) {
        String text = src.text();
        int i = first;
        while (i < text.length()) {
            if (text.startsWith("<?xml", i)
                    && i + 5 < text.length()
                    && (SourceText.isSpace(text.charAt(i + 5)) || text.charAt(i + 5) == '?')) {
                int end = text.indexOf("?>", i);
                if (end < 0) {
                    return i;
                }
                checkEncoding(source, src, i, text.substring(i, end));
                i = end + 2;
            } else if (text.startsWith("<?", i)) {
                int end = text.indexOf("?>", i + 2);
                if (end < 0) {
                    return i;
                }
                i = end + 2;
            } else if (text.startsWith("<!--", i)) {
                int end = text.indexOf("-->", i + 4);
                if (end < 0) {
                    return i;
                }
                i = end + 3;
            } else if (text.regionMatches(true, i, "<!DOCTYPE", 0, 9)) {
                throw InvalidInputException.at(
                        source,
                        src.line(i),
                        src.column(i),
                        "a DOCTYPE is not allowed: scripts take no DTD, entity declarations or"
                                + " external files");
            } else if (text.charAt(i) == '<') {
                return i;
            } else if (SourceText.isSpace(text.charAt(i))) {
                i++;
                continue;
            } else {
                throw InvalidInputException.at(
                        source,
                        src.line(i),
                        src.column(i),
                        "text outside the root element: a script with tags must start with"
                                + " <speech> or <speak> and hold all its words inside it");
            }
            i = src.skipSpace(i);
        }
        return -1;
    }

    private static void checkEncoding(
            String source, SourceText src, int offset, String declaration) {
        Matcher m = ENCODING.matcher(declaration);
        if (!m.find()) {
            return;
        }
        String name = m.group(2).toUpperCase(Locale.ROOT);
        if (!name.equals("UTF-8")
                && !name.equals("UTF8")
                && !name.equals("US-ASCII")
                && !name.equals("ASCII")) {
            throw InvalidInputException.at(
                    source,
                    src.line(offset),
                    src.column(offset),
                    "the XML declaration says encoding=\""
                            + m.group(2)
                            + "\", but scripts are read as UTF-8: save the file as UTF-8");
        }
    }

    /** Collapses every run of whitespace to one space and trims both ends. */
    static String collapse(CharSequence raw) {
        StringBuilder sb = new StringBuilder(raw.length());
        boolean pendingSpace = false;
        for (int i = 0; i < raw.length(); i++) {
            char c = raw.charAt(i);
            if (SourceText.isSpace(c)) {
                pendingSpace = sb.length() > 0;
            } else {
                if (pendingSpace) {
                    sb.append(' ');
                    pendingSpace = false;
                }
                sb.append(c);
            }
        }
        return sb.toString();
    }

    /**
     * Checks the size, refuses binary data (NUL and other control bytes, UTF-16 byte order marks,
     * invalid UTF-8) by its byte offset, and decodes the rest. Control bytes can be checked byte by
     * byte because in UTF-8 a byte below 0x80 is always a character of its own.
     */
    private static String decode(String source, byte[] content) {
        if (content.length > MAX_BYTES) {
            throw tooLarge(source, Integer.toString(content.length));
        }
        int start = 0;
        if (content.length >= 3
                && content[0] == (byte) 0xEF
                && content[1] == (byte) 0xBB
                && content[2] == (byte) 0xBF) {
            start = 3;
        } else if (content.length >= 2
                && ((content[0] == (byte) 0xFE && content[1] == (byte) 0xFF)
                        || (content[0] == (byte) 0xFF && content[1] == (byte) 0xFE))) {
            throw InvalidInputException.inField(
                    source,
                    "byte 0",
                    "this is UTF-16 text (byte order mark "
                            + hex(content[0])
                            + " "
                            + hex(content[1])
                            + "); scripts must be UTF-8");
        }
        CharsetDecoder decoder =
                StandardCharsets.UTF_8
                        .newDecoder()
                        .onMalformedInput(CodingErrorAction.REPORT)
                        .onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer in = ByteBuffer.wrap(content, start, content.length - start);
        // UTF-8 never yields more UTF-16 characters than it has bytes.
        CharBuffer out = CharBuffer.allocate(content.length - start);
        CoderResult result = decoder.decode(in, out, true);
        if (!result.isError()) {
            result = decoder.flush(out);
        }
        // The first problem is the one reported: control bytes before a bad UTF-8 sequence.
        boolean malformed = result.isError();
        int bad = malformed ? in.position() : content.length;
        for (int i = start; i < bad; i++) {
            int b = content[i];
            if (b == 0) {
                throw InvalidInputException.inField(
                        source,
                        "byte " + i,
                        "NUL byte: this is binary data (or UTF-16), not a UTF-8 text script");
            }
            if (b > 0 && b < 0x20 && b != '\t' && b != '\n' && b != '\r') {
                throw InvalidInputException.inField(
                        source,
                        "byte " + i,
                        "control character "
                                + hex(content[i])
                                + " is not allowed in a script (binary data?)");
            }
        }
        if (malformed) {
            throw InvalidInputException.inField(
                    source,
                    "byte " + bad,
                    "invalid UTF-8 (byte " + hex(content[bad]) + "); scripts must be UTF-8 text");
        }
        return new String(out.array(), 0, out.position());
    }

    private static byte[] encode(String source, String content) {
        CharsetEncoder encoder =
                StandardCharsets.UTF_8
                        .newEncoder()
                        .onMalformedInput(CodingErrorAction.REPORT)
                        .onUnmappableCharacter(CodingErrorAction.REPORT);
        CharBuffer in = CharBuffer.wrap(content);
        ByteBuffer out = ByteBuffer.allocate(content.length() * 3);
        CoderResult result = encoder.encode(in, out, true);
        if (!result.isError()) {
            result = encoder.flush(out);
        }
        if (result.isError()) {
            throw InvalidInputException.inField(
                    source,
                    "character " + in.position(),
                    "an unpaired UTF-16 surrogate is not text");
        }
        return Arrays.copyOf(out.array(), out.position());
    }

    private static InvalidInputException tooLarge(String source, String size) {
        return InvalidInputException.of(
                source,
                "too large: "
                        + size
                        + " bytes; a script may have at most "
                        + MAX_BYTES
                        + " bytes (split it into several)");
    }

    private static String hex(byte b) {
        return String.format(Locale.ROOT, "0x%02X", b & 0xFF);
    }
}
