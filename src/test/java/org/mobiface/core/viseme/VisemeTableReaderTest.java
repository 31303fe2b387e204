package org.mobiface.core.viseme;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.mobiface.core.InvalidInputException;

/** Every way a user's table can be wrong is one line naming the file, line and column. */
class VisemeTableReaderTest {
    private static final String HEADER =
            """
            set t
            version 1
            silence rest
            viseme rest R
            viseme open O
            """;

    static Stream<Arguments> badTables() {
        return Stream.of(
                Arguments.of(
                        "unknown directive",
                        HEADER + "map pau rest\nalias x open\n",
                        "my.visemes:7:1: unknown directive 'alias'; expected set, version,"
                                + " silence, viseme, map or ipa"),
                Arguments.of(
                        "duplicate phone",
                        HEADER + "map aa open\nmap pau rest\nmap AA rest\n",
                        "my.visemes:8:5: phone 'AA' already mapped at line 6"),
                Arguments.of(
                        "row without viseme",
                        HEADER + "map aa   # forgot the viseme\n",
                        "my.visemes:6:1: 'map' needs a phone and its viseme (2 names)"),
                Arguments.of(
                        "row with too much",
                        HEADER + "map aa open wide\n",
                        "my.visemes:6:13: 'map' takes a phone and its viseme, found more:"
                                + " 'wide' (a comment starts with ' #')"),
                Arguments.of(
                        "viseme not declared",
                        HEADER + "map aa wide\n",
                        "my.visemes:6:8: viseme 'wide' is not declared; declare it first with"
                                + " 'viseme wide TARGET'"),
                Arguments.of(
                        "viseme used before its declaration",
                        "set t\nversion 1\nsilence rest\nmap aa rest\nviseme rest R\n",
                        "my.visemes:4:8: viseme 'rest' is not declared; declare it first with"
                                + " 'viseme rest TARGET'"),
                Arguments.of(
                        "viseme declared twice",
                        HEADER + "viseme open O2\nmap aa open\n",
                        "my.visemes:6:8: viseme 'open' already declared at line 5"),
                Arguments.of(
                        "viseme without target",
                        "set t\nversion 1\nsilence rest\nviseme rest\n",
                        "my.visemes:4:1: 'viseme' needs a viseme name and its morph target (2"
                                + " names)"),
                Arguments.of(
                        "missing silence",
                        "set t\nversion 1\nviseme rest R\nmap pau rest\n",
                        "my.visemes:4: table ends without a 'silence VISEME' line"),
                Arguments.of(
                        "silence not declared",
                        "set t\nversion 1\nsilence quiet\nviseme rest R\nmap pau rest\n",
                        "my.visemes:3:9: silence viseme 'quiet' is not declared by a 'viseme"
                                + " quiet TARGET' line"),
                Arguments.of(
                        "silence twice",
                        HEADER + "silence open\n",
                        "my.visemes:6:1: duplicate 'silence' (first at line 3)"),
                Arguments.of(
                        "missing set",
                        "version 1\nsilence rest\nviseme rest R\nmap pau rest\n",
                        "my.visemes:4: table ends without a 'set NAME' line"),
                Arguments.of(
                        "missing version",
                        "set t\nsilence rest\nviseme rest R\nmap pau rest\n",
                        "my.visemes:4: table ends without a 'version N' line"),
                Arguments.of(
                        "bad version",
                        "set t\nversion 1.0\n",
                        "my.visemes:2:9: version '1.0': expected a whole number 1..999999"),
                Arguments.of(
                        "zero version",
                        "set t\nversion 0\n",
                        "my.visemes:2:9: version '0': expected a whole number 1..999999"),
                Arguments.of(
                        "no rows",
                        HEADER,
                        "my.visemes:5: table maps no phones (no 'map PHONE VISEME' or 'ipa PHONE VISEME' line)"),
                Arguments.of(
                        "empty file", "", "my.visemes:1: table ends without a 'set NAME' line"),
                Arguments.of(
                        "control character",
                        HEADER + "map aa\u001bopen\n",
                        "my.visemes:6:7: not a text file: control character U+001B; expected a"
                                + " viseme table"),
                Arguments.of(
                        "overlong name",
                        HEADER + "map " + "x".repeat(65) + " open\n",
                        "my.visemes:6:5: name longer than 64 characters"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("badTables")
    void badTableIsOneLineWithFileAndLine(String what, String text, String message) {
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class, () -> VisemeSets.parse("my.visemes", text));
        assertEquals(message, e.getMessage());
        assertEquals("my.visemes", e.source());
        assertEquals(-1, message.indexOf('\n'));
    }

    @Test
    void tooLargeTextIsRefused() {
        String text = "#".repeat(VisemeTableReader.MAX_BYTES + 1);
        InvalidInputException e =
                assertThrows(InvalidInputException.class, () -> VisemeSets.parse("big", text));
        assertEquals(
                "big: too large for a viseme table (more than 262144 characters)", e.getMessage());
    }

    @Test
    void commentsBlankLinesCrLfAndTabsAreFine() {
        VisemeSet set =
                VisemeSets.parse(
                        "crlf",
                        "# a comment\r\n\r\n\tset\tt # trailing\r\nversion 7\r\nsilence r\r\n"
                                + "viseme r R\r\nviseme a#b AB\r\nmap h# a#b # comment\r\n"
                                + "map pau r");
        assertEquals("t", set.name());
        assertEquals(7, set.version());
        // '#' starts a comment only at the start of a word: "h#" and "a#b" are names.
        assertEquals("a#b", set.visemeOf("h#"));
        assertEquals("AB", set.targetName("a#b"));
        assertEquals("r", set.visemeOf("pau"));
    }
}
