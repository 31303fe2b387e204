package org.mobiface.core.viseme;

import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.MalformedInputException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.mobiface.core.InvalidInputException;

/**
 * Reads a viseme table (the line format of docs/visemes.md) into a {@link VisemeSet}.
 *
 * <p>One pass over the lines; every line is a directive with whitespace-separated arguments:
 *
 * <pre>
 * set NAME            the set's name (once)
 * version N           the table's version, 1..999999 (once)
 * silence VISEME      the viseme shown when nothing is said (once; declared by a viseme line)
 * viseme NAME TARGET  a viseme and the morph target it drives (before any map row using it)
 * map PHONE VISEME    one engine (CMU) phone's viseme; each phone once, case-insensitively
 * ipa PHONE VISEME    one IPA phone's viseme (espeak-ng's phones); each once, as for map
 * </pre>
 *
 * A {@code #} that starts a line or follows whitespace starts a comment to the end of the line (so
 * FreeTTS's phone {@code h#} is a name, not a comment). Every mistake is reported with the source,
 * line and column, and reading stops there: a table is small and hand-written, so the first error
 * is the useful one.
 *
 * <p>Stateless and thread-safe.
 */
final class VisemeTableReader {
    /** Tables are a few kB; anything this large is not a viseme table. */
    static final int MAX_BYTES = 256 * 1024;

    private static final int MAX_NAME_LENGTH = 64;
    private static final int MAX_VERSION = 999_999;

    private VisemeTableReader() {}

    /**
     * Decodes a table file's bytes as UTF-8 (a leading byte-order mark is dropped).
     *
     * @throws InvalidInputException if the bytes are too many or not UTF-8 text
     */
    static String decode(String source, byte[] bytes) {
        if (bytes.length > MAX_BYTES) {
            throw InvalidInputException.of(
                    source, "too large for a viseme table (more than " + MAX_BYTES + " bytes)");
        }
        CharsetDecoder decoder =
                StandardCharsets.UTF_8
                        .newDecoder()
                        .onMalformedInput(CodingErrorAction.REPORT)
                        .onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer in = ByteBuffer.wrap(bytes);
        try {
            CharBuffer chars = decoder.decode(in);
            return chars.toString();
        } catch (MalformedInputException e) {
            throw InvalidInputException.inField(
                            source,
                            "byte " + in.position(),
                            "not a text file: expected a UTF-8 viseme table")
                    .withCause(e);
        } catch (CharacterCodingException e) {
            throw InvalidInputException.of(source, "not a text file: expected a UTF-8 viseme table")
                    .withCause(e);
        }
    }

    /**
     * Reads a table's text.
     *
     * @throws InvalidInputException naming the source, line and column of the first mistake
     */
    static VisemeSet read(String source, String text) {
        if (text.length() > MAX_BYTES) {
            throw InvalidInputException.of(
                    source,
                    "too large for a viseme table (more than " + MAX_BYTES + " characters)");
        }
        return new Pass(source).run(text);
    }

    /** The state of one reading: what has been declared so far, and where. */
    private static final class Pass {
        private final String source;
        private String name;
        private int nameLine;
        private int version = -1;
        private int versionLine;
        private String silence;
        private int silenceLine;
        private int silenceColumn;
        private final Map<String, String> targetByViseme = new LinkedHashMap<>();
        private final Map<String, Integer> visemeLine = new HashMap<>();
        private final Map<String, String> visemeByPhone = new LinkedHashMap<>();
        private final Map<String, Integer> phoneLine = new HashMap<>();
        private final Map<String, String> visemeByIpa = new LinkedHashMap<>();
        private final Map<String, Integer> ipaLine = new HashMap<>();

        Pass(String source) {
            this.source = source;
        }

        VisemeSet run(String text) {
            int start = text.startsWith("\uFEFF") ? 1 : 0;
            int lineNo = 0;
            while (start < text.length()) {
                int end = text.indexOf('\n', start);
                if (end < 0) {
                    end = text.length();
                }
                lineNo++;
                String line = text.substring(start, end);
                if (line.endsWith("\r")) {
                    line = line.substring(0, line.length() - 1);
                }
                line(lineNo, line);
                start = end + 1;
            }
            return finish(Math.max(1, lineNo));
        }

        private void line(int lineNo, String line) {
            checkText(lineNo, line);
            List<Token> tokens = tokens(line);
            if (tokens.isEmpty()) {
                return;
            }
            Token directive = tokens.get(0);
            List<Token> args = tokens.subList(1, tokens.size());
            for (Token t : args) {
                if (t.text.length() > MAX_NAME_LENGTH) {
                    throw error(lineNo, t, "name longer than " + MAX_NAME_LENGTH + " characters");
                }
            }
            switch (directive.text) {
                case "set" -> set(lineNo, directive, args);
                case "version" -> version(lineNo, directive, args);
                case "silence" -> silence(lineNo, directive, args);
                case "viseme" -> viseme(lineNo, directive, args);
                case "map" -> map(lineNo, directive, args, visemeByPhone, phoneLine);
                case "ipa" -> map(lineNo, directive, args, visemeByIpa, ipaLine);
                default ->
                        throw error(
                                lineNo,
                                directive,
                                "unknown directive '"
                                        + directive.text
                                        + "'; expected set, version, silence, viseme, map or ipa");
            }
        }

        private void set(int lineNo, Token directive, List<Token> args) {
            arity(lineNo, directive, args, 1, "a set name");
            once(lineNo, directive, name != null, nameLine);
            name = args.get(0).text;
            nameLine = lineNo;
        }

        private void version(int lineNo, Token directive, List<Token> args) {
            arity(lineNo, directive, args, 1, "a version number");
            once(lineNo, directive, version >= 0, versionLine);
            Token t = args.get(0);
            int v = -1;
            if (t.text.length() <= 6 && allDigits(t.text)) {
                v = Integer.parseInt(t.text);
            }
            if (v < 1 || v > MAX_VERSION) {
                throw error(
                        lineNo,
                        t,
                        "version '" + t.text + "': expected a whole number 1.." + MAX_VERSION);
            }
            version = v;
            versionLine = lineNo;
        }

        private void silence(int lineNo, Token directive, List<Token> args) {
            arity(lineNo, directive, args, 1, "the silence viseme's name");
            once(lineNo, directive, silence != null, silenceLine);
            silence = args.get(0).text;
            silenceLine = lineNo;
            silenceColumn = args.get(0).column;
        }

        private void viseme(int lineNo, Token directive, List<Token> args) {
            arity(lineNo, directive, args, 2, "a viseme name and its morph target");
            Token v = args.get(0);
            Integer first = visemeLine.get(v.text);
            if (first != null) {
                throw error(lineNo, v, "viseme '" + v.text + "' already declared at line " + first);
            }
            targetByViseme.put(v.text, args.get(1).text);
            visemeLine.put(v.text, lineNo);
        }

        private void map(
                int lineNo,
                Token directive,
                List<Token> args,
                Map<String, String> visemeByPhone,
                Map<String, Integer> phoneLine) {
            arity(lineNo, directive, args, 2, "a phone and its viseme");
            Token phone = args.get(0);
            Token viseme = args.get(1);
            String key = VisemeSet.normalise(phone.text);
            Integer first = phoneLine.get(key);
            if (first != null) {
                throw error(
                        lineNo,
                        phone,
                        "phone '" + phone.text + "' already mapped at line " + first);
            }
            if (!targetByViseme.containsKey(viseme.text)) {
                throw error(
                        lineNo,
                        viseme,
                        "viseme '"
                                + viseme.text
                                + "' is not declared; declare it first with 'viseme "
                                + viseme.text
                                + " TARGET'");
            }
            visemeByPhone.put(key, viseme.text);
            phoneLine.put(key, lineNo);
        }

        private VisemeSet finish(int lastLine) {
            if (name == null) {
                throw InvalidInputException.at(
                        source, lastLine, -1, "table ends without a 'set NAME' line");
            }
            if (version < 0) {
                throw InvalidInputException.at(
                        source, lastLine, -1, "table ends without a 'version N' line");
            }
            if (silence == null) {
                throw InvalidInputException.at(
                        source, lastLine, -1, "table ends without a 'silence VISEME' line");
            }
            if (!targetByViseme.containsKey(silence)) {
                throw InvalidInputException.at(
                        source,
                        silenceLine,
                        silenceColumn,
                        "silence viseme '"
                                + silence
                                + "' is not declared by a 'viseme "
                                + silence
                                + " TARGET' line");
            }
            if (visemeByPhone.isEmpty() && visemeByIpa.isEmpty()) {
                throw InvalidInputException.at(
                        source,
                        lastLine,
                        -1,
                        "table maps no phones (no 'map PHONE VISEME' or 'ipa PHONE VISEME' line)");
            }
            return new VisemeSet(
                    name,
                    version,
                    silence,
                    targetByViseme,
                    visemeByPhone,
                    visemeByIpa,
                    visemeByIpa.isEmpty() ? 0 : version);
        }

        private void arity(int lineNo, Token directive, List<Token> args, int n, String what) {
            if (args.size() < n) {
                throw error(
                        lineNo,
                        directive,
                        "'"
                                + directive.text
                                + "' needs "
                                + what
                                + (n == 1 ? "" : " (" + n + " names)"));
            }
            if (args.size() > n) {
                throw error(
                        lineNo,
                        args.get(n),
                        "'"
                                + directive.text
                                + "' takes "
                                + what
                                + ", found more: '"
                                + args.get(n).text
                                + "' (a comment starts with ' #')");
            }
        }

        private boolean allDigits(String s) {
            for (int i = 0; i < s.length(); i++) {
                if (s.charAt(i) < '0' || s.charAt(i) > '9') {
                    return false;
                }
            }
            return true;
        }

        private void once(int lineNo, Token directive, boolean seen, int firstLine) {
            if (seen) {
                throw error(
                        lineNo,
                        directive,
                        "duplicate '" + directive.text + "' (first at line " + firstLine + ")");
            }
        }

        /** A table is text: refuse control characters (NUL, escape, ...) before anything else. */
        private void checkText(int lineNo, String line) {
            for (int i = 0; i < line.length(); i++) {
                char c = line.charAt(i);
                if ((c < 0x20 && c != '\t') || c == 0x7F) {
                    throw InvalidInputException.at(
                            source,
                            lineNo,
                            i + 1,
                            String.format(
                                    Locale.ROOT,
                                    "not a text file: control character U+%04X; expected a"
                                            + " viseme table",
                                    (int) c));
                }
            }
        }

        private InvalidInputException error(int lineNo, Token at, String reason) {
            return InvalidInputException.at(source, lineNo, at.column, reason);
        }
    }

    /** A word of a line and its 1-based column. */
    private static final class Token {
        final String text;
        final int column;

        Token(String text, int column) {
            this.text = text;
            this.column = column;
        }
    }

    private static List<Token> tokens(String line) {
        List<Token> out = new ArrayList<>();
        int i = 0;
        int n = line.length();
        while (i < n) {
            char c = line.charAt(i);
            if (c == ' ' || c == '\t') {
                i++;
                continue;
            }
            if (c == '#') {
                break; // a comment: at the start of the line or after whitespace
            }
            int start = i;
            while (i < n && line.charAt(i) != ' ' && line.charAt(i) != '\t') {
                i++;
            }
            out.add(new Token(line.substring(start, i), start + 1));
        }
        return out;
    }
}
