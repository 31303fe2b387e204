package org.mobiface.core.script;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.mobiface.core.InvalidInputException;

class ScriptParserTest {
    private static Script parse(String text) {
        return ScriptParser.parse("t.xml", text);
    }

    private static InvalidInputException refused(String text) {
        return assertThrows(InvalidInputException.class, () -> parse(text));
    }

    private static InvalidInputException refused(byte[] bytes) {
        return assertThrows(InvalidInputException.class, () -> ScriptParser.parse("t.xml", bytes));
    }

    private static void assertAt(InvalidInputException e, int line, int column, String reason) {
        assertTrue(
                e.getMessage().startsWith("t.xml:" + line + ":" + column + ": "),
                () -> "expected t.xml:" + line + ":" + column + " in: " + e.getMessage());
        assertEquals(line, e.line());
        assertEquals(column, e.column());
        assertTrue(
                e.getMessage().contains(reason),
                () -> "expected \"" + reason + "\" in: " + e.getMessage());
    }

    private static byte[] resource(String name) {
        try (InputStream in = ScriptParserTest.class.getResourceAsStream(name)) {
            if (in == null) {
                throw new IllegalStateException("missing test resource " + name);
            }
            return in.readAllBytes();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static ScriptText text(Script s, int i) {
        return (ScriptText) s.items().get(i);
    }

    // ---- the paper's markup ----

    @Test
    void paperSampleAsPrinted() {
        Script s = ScriptParser.parse("paper.xml", resource("paper.xml"));
        assertEquals("paper.xml", s.sourceName());
        assertEquals(
                List.of(
                        new ScriptText("Your message has been sent.", Emotion.NEUTRAL, 1, 2, 3),
                        new ScriptText("Thank you for using our service.", Emotion.JOY, 1, 4, 5)),
                s.items());
        assertEquals(2, text(s, 0).line());
        assertEquals(3, text(s, 0).column());
        assertEquals(4, text(s, 1).line());
        assertEquals(5, text(s, 1).column());
    }

    @Test
    void everyEmotionElement() {
        for (Emotion e : Emotion.values()) {
            String name = e.targetName();
            Script s = parse("<speech><" + name + ">words</" + name + "></speech>");
            assertEquals(List.of(new ScriptText("words", e, 1, 1, 1)), s.items(), name);
        }
    }

    @Test
    void innermostEmotionWinsWithItsOwnIntensity() {
        Script s =
                parse(
                        "<speech>\n"
                                + "<joy intensity=\"0.8\">Good news,\n"
                                + "  <anger>bad news,</anger>\n"
                                + "  <sadness intensity=\"0.25\">sad news,</sadness>\n"
                                + "  good again.</joy></speech>");
        assertEquals(
                List.of(
                        new ScriptText("Good news,", Emotion.JOY, 0.8, 2, 22),
                        new ScriptText("bad news,", Emotion.ANGER, 1.0, 3, 10),
                        new ScriptText("sad news,", Emotion.SADNESS, 0.25, 4, 29),
                        new ScriptText("good again.", Emotion.JOY, 0.8, 5, 3)),
                s.items());
        assertEquals(3, text(s, 1).line());
        assertEquals(10, text(s, 1).column());
        assertEquals(29, text(s, 2).column());
    }

    @Test
    void intensityDefaultAndExplicit() {
        assertEquals(1.0, text(parse("<speech><fear>a</fear></speech>"), 0).intensity());
        assertEquals(
                0.0, text(parse("<speech><fear intensity=\"0\">a</fear></speech>"), 0).intensity());
        assertEquals(
                1.0,
                text(parse("<speech><fear intensity=\"1.0\">a</fear></speech>"), 0).intensity());
        assertEquals(
                0.5,
                text(parse("<speech><fear intensity=\".5\">a</fear></speech>"), 0).intensity());
        assertEquals(
                0.3,
                text(parse("<speech><fear intensity=' 0.3 '>a</fear></speech>"), 0).intensity());
    }

    @Test
    void badIntensityNamesLineAndColumn() {
        for (String bad :
                new String[] {
                    "2", "-0.1", "1.01", "high", "", "NaN", "1e-1", "0x1", "Infinity", "0.5f"
                }) {
            InvalidInputException e =
                    refused("<speech>\n  <joy intensity=\"" + bad + "\">hi</joy>\n</speech>");
            assertAt(e, 2, 3, "intensity=\"" + bad + "\"");
            assertTrue(e.getMessage().contains("a number from 0 to 1"), e.getMessage());
        }
    }

    @Test
    void adjacentTextWithTheSameEmotionIsMerged() {
        assertEquals(
                List.of(new ScriptText("one two three", Emotion.JOY, 1, 1, 1)),
                parse(
                                "<speech><joy>one</joy> <joy>two</joy>\n<joy intensity='1'>three</joy></speech>")
                        .items());
        // No whitespace in the source, none in the text: a word split by tags stays one word.
        assertEquals(
                List.of(new ScriptText("Hello", Emotion.NEUTRAL, 1, 1, 1)),
                parse("<speech>Hel<neutral>lo</neutral></speech>").items());
        // A different intensity is a different item.
        assertEquals(
                2,
                parse("<speech><joy>one</joy> <joy intensity='0.5'>two</joy></speech>")
                        .items()
                        .size());
    }

    @Test
    void whitespaceIsCollapsedAndEntitiesAndCdataAreText() {
        Script s =
                parse(
                        "<speech>\n\t Fish &amp;\r\n  chips &lt;3 &#233;t&#xE9;"
                                + " <![CDATA[ <not a tag> ]]>\u00a0end </speech>");
        assertEquals(
                List.of(
                        new ScriptText(
                                "Fish & chips <3 \u00e9t\u00e9 <not a tag> end",
                                Emotion.NEUTRAL,
                                1,
                                2,
                                3)),
                s.items());
        assertEquals(2, text(s, 0).line());
        assertEquals(3, text(s, 0).column());
    }

    @Test
    void commentsAndProcessingInstructionsAreIgnored() {
        Script s =
                parse(
                        "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<!-- a script -->\n"
                                + "<?some-app hint?>\n<speech><!-- c --> <?pi x?> <joy>hi</joy>"
                                + "<!-- c --></speech>\n<!-- trailing -->\n");
        assertEquals(List.of(new ScriptText("hi", Emotion.JOY, 1, 4, 34)), s.items());
        assertEquals(34, text(s, 0).column());
    }

    // ---- SSML and EmotionML ----

    @Test
    void ssmlRootWithItsUsualAttributes() {
        Script s =
                parse(
                        "<speak version=\"1.0\" xmlns=\"http://www.w3.org/2001/10/synthesis\""
                                + " xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\""
                                + " xsi:schemaLocation=\"http://www.w3.org/2001/10/synthesis"
                                + " http://www.w3.org/TR/speech-synthesis/synthesis.xsd\""
                                + " xml:lang=\"en-US\">Hello <joy>there</joy></speak>");
        assertEquals(
                List.of(
                        new ScriptText("Hello", Emotion.NEUTRAL, 1, "en-us", 1, 1),
                        new ScriptText("there", Emotion.JOY, 1, "en-us", 1, 1)),
                s.items());
        assertEquals(
                List.of(new ScriptText("x", Emotion.NEUTRAL, 1, 1, 1)),
                parse("<speak>x</speak>").items());
    }

    @Test
    void ssmlRootAttributeValuesAreChecked() {
        assertAt(refused("<speak version=\"2.0\">x</speak>"), 1, 1, "version must be 1.0 or 1.1");
        assertAt(
                refused("<speak xmlns=\"urn:other\">x</speak>"),
                1,
                1,
                "http://www.w3.org/2001/10/synthesis");
        assertAt(refused("<speak xml:lang=\"en US\">x</speak>"), 1, 1, "language tag");
        assertAt(refused("<speech xml:lang=\"en US\">x</speech>"), 1, 1, "language tag");
        assertAt(refused("<speech version=\"1.0\">x</speech>"), 1, 1, "it takes xml:lang");
    }

    @Test
    void breakTimesInMillisecondsAndSeconds() {
        Script s =
                parse(
                        "<speak>a<break time=\"300ms\"/>b<break time=\"0.5s\"/>c<break time='2s'/>"
                                + "<break time=\".25s\"/><break time=\"0ms\"/><break time=\"10s\"/></speak>");
        assertEquals(
                List.of(
                        new ScriptText("a", Emotion.NEUTRAL, 1, 1, 1),
                        new ScriptBreak(0.3, 1, 1),
                        new ScriptText("b", Emotion.NEUTRAL, 1, 1, 1),
                        new ScriptBreak(0.5, 1, 1),
                        new ScriptText("c", Emotion.NEUTRAL, 1, 1, 1),
                        new ScriptBreak(2.0, 1, 1),
                        new ScriptBreak(0.25, 1, 1),
                        new ScriptBreak(0.0, 1, 1),
                        new ScriptBreak(10.0, 1, 1)),
                s.items());
        assertEquals(9, s.items().get(1).column());
    }

    @Test
    void breakStrengthsHaveTheDocumentedLengths() {
        String[] names = {"none", "x-weak", "weak", "medium", "strong", "x-strong"};
        double[] seconds = {0.0, 0.1, 0.25, 0.5, 0.75, 1.0};
        for (int i = 0; i < names.length; i++) {
            Script s = parse("<speech>a<break strength=\"" + names[i] + "\"/>b</speech>");
            assertEquals(new ScriptBreak(seconds[i], 1, 1), s.items().get(1), names[i]);
        }
        assertEquals(new ScriptBreak(0.5, 1, 1), parse("<speech><break/></speech>").items().get(0));
        // SSML: the time wins over the strength.
        assertEquals(
                new ScriptBreak(0.2, 1, 1),
                parse("<speech><break strength=\"x-strong\" time=\"200ms\"/></speech>")
                        .items()
                        .get(0));
    }

    @Test
    void badBreaks() {
        for (String bad : new String[] {"300", "-1s", "1 s", "1min", "0.5S", "s", "1e3ms", ""}) {
            assertAt(
                    refused("<speech>\n a <break time=\"" + bad + "\"/></speech>"),
                    2,
                    4,
                    "expected a length such as 300ms or 0.5s");
        }
        assertAt(refused("<speech><break time=\"11s\"/></speech>"), 1, 9, "at most 10s");
        assertAt(
                refused("<speech><break time=\"99999999999999999999ms\"/></speech>"),
                1,
                9,
                "at most 10s");
        assertAt(
                refused("<speech><break strength=\"loud\"/></speech>"),
                1,
                9,
                "expected none, x-weak");
        assertAt(refused("<speech><break>x</break></speech>"), 1, 16, "<break> must be empty");
        assertAt(refused("<speech><break><joy/></break></speech>"), 1, 16, "<break> must be empty");
        assertAt(
                refused("<speech><break duration=\"1s\"/></speech>"),
                1,
                9,
                "no attribute \"duration\"");
        StringBuilder many = new StringBuilder("<speech>");
        for (int i = 0; i < 61; i++) {
            many.append("<break time=\"10s\"/>\n");
        }
        assertAt(refused(many.append("</speech>").toString()), 61, 1, "more than 600s of silence");
    }

    @Test
    void marksAreNamedPointsThatSplitText() {
        Script s =
                parse(
                        "<speech><joy>one <mark name=\"m1\"/>two</joy>\n"
                                + "  <mark name=' m2 '/>three</speech>");
        assertEquals(
                List.of(
                        new ScriptText("one", Emotion.JOY, 1, 1, 1),
                        new ScriptMark("m1", 1, 1),
                        new ScriptText("two", Emotion.JOY, 1, 1, 1),
                        new ScriptMark("m2", 1, 1),
                        new ScriptText("three", Emotion.NEUTRAL, 1, 1, 1)),
                s.items());
        assertEquals(18, s.items().get(1).column());
        assertEquals(2, s.items().get(3).line());
        assertEquals(3, s.items().get(3).column());
    }

    @Test
    void badMarks() {
        assertAt(refused("<speech>\n<mark/></speech>"), 2, 1, "<mark> needs a name");
        assertAt(refused("<speech><mark name=\"\"/></speech>"), 1, 9, "the name is empty");
        assertAt(refused("<speech><mark name=\"  \"/></speech>"), 1, 9, "the name is empty");
        assertAt(refused("<speech><mark name=\"a b\"/></speech>"), 1, 9, "must not contain spaces");
        assertAt(
                refused("<speech><mark name=\"a\"/>\n x <mark name=\"a\"/></speech>"),
                2,
                4,
                "already used at 1:9");
        String longName = "m".repeat(ScriptParser.MAX_MARK_NAME_LENGTH + 1);
        assertAt(
                refused("<speech><mark name=\"" + longName + "\"/></speech>"),
                1,
                9,
                "longer than 256");
        assertAt(
                refused("<speech><mark name=\"a\">x</mark></speech>"),
                1,
                24,
                "<mark> must be empty");
    }

    @Test
    void emotionMlCategoriesMapToTheParersEmotions() {
        String[][] cases = {
            {"happiness", "JOY"}, {"sadness", "SADNESS"}, {"anger", "ANGER"}, {"fear", "FEAR"},
            {"disgust", "DISGUST"}, {"surprise", "SURPRISE"}, {"joy", "JOY"}, {"neutral", "NEUTRAL"}
        };
        for (String[] c : cases) {
            Script s =
                    parse(
                            "<speak><emotion category=\""
                                    + c[0]
                                    + "\" intensity=\"0.5\">x</emotion></speak>");
            assertEquals(
                    List.of(new ScriptText("x", Emotion.valueOf(c[1]), 0.5, 1, 1)),
                    s.items(),
                    c[0]);
        }
        Script s =
                parse(
                        "<speak><emotion xmlns=\"http://www.w3.org/2009/10/emotionml\""
                                + " category-set=\"http://www.w3.org/TR/emotion-voc/xml#big6\""
                                + " category=\"happiness\">x</emotion></speak>");
        assertEquals(List.of(new ScriptText("x", Emotion.JOY, 1, 1, 1)), s.items());
    }

    @Test
    void badEmotionMl() {
        assertAt(
                refused("<speak><emotion>x</emotion></speak>"), 1, 8, "<emotion> needs a category");
        assertAt(
                refused("<speak><emotion category=\"love\">x</emotion></speak>"),
                1,
                8,
                "unknown category; expected anger, disgust, fear, happiness");
        assertAt(
                refused("<speak><emotion category=\"Joy\">x</emotion></speak>"),
                1,
                8,
                "unknown category");
        assertAt(
                refused("<speak><emotion category=\"joy\" intensity=\"5\">x</emotion></speak>"),
                1,
                8,
                "intensity must be a number from 0 to 1");
        assertAt(
                refused(
                        "<speak><emotion category-set=\"urn:x\" category=\"joy\">x</emotion></speak>"),
                1,
                8,
                "#big6");
    }

    // ---- plain text ----

    @Test
    void plainTextIsOneNeutralItem() {
        Script s = ScriptParser.parse("note.txt", "\n\n   Hello,\n  world &amp; I <3 you.  \n");
        assertEquals(
                List.of(new ScriptText("Hello, world &amp; I <3 you.", Emotion.NEUTRAL, 1, 3, 4)),
                s.items());
        assertEquals(3, text(s, 0).line());
        assertEquals(4, text(s, 0).column());
        assertEquals("note.txt", s.sourceName());
    }

    @Test
    void plainTextIsStillCheckedForSizeAndGarbage() {
        assertTrue(refused("hello\u0000world").getMessage().contains("byte 5"));
        assertTrue(
                refused("x".repeat(ScriptParser.MAX_BYTES + 1)).getMessage().contains("too large"));
    }

    // ---- structure errors ----

    @Test
    void unknownElement() {
        InvalidInputException e = refused("<speech>\n  Hi <happy>there</happy>\n</speech>");
        assertAt(e, 2, 6, "unknown element <happy>");
        assertAt(
                refused("<speech><emphasis>x</emphasis></speech>"),
                1,
                9,
                "unknown element <emphasis>");
    }

    @Test
    void unknownAttribute() {
        InvalidInputException e = refused("<speech>\n<joy level=\"1\">x</joy></speech>");
        assertAt(e, 2, 1, "<joy> has no attribute \"level\" (it takes intensity, xml:lang)");
    }

    @Test
    void rootMustBeSpeechOrSpeak() {
        assertAt(refused("<joy>x</joy>"), 1, 1, "the root element must be <speech>");
        assertAt(refused("<speech><speech>x</speech></speech>"), 1, 9, "may only be the root");
        assertAt(refused("<speech><speak>x</speak></speech>"), 1, 9, "may only be the root");
    }

    @Test
    void textOutsideTheRoot() {
        assertAt(refused("Hello <speech>x</speech>"), 1, 1, "text outside the root element");
        assertAt(
                refused("<!-- c -->\n  Hello <joy>x</joy>"), 2, 3, "text outside the root element");
        assertAt(refused("Hello <joy>x</joy> there"), 1, 1, "text outside the root element");
        assertAt(
                refused("<speech>x</speech>\n<!-- ok -->\n  and more"),
                3,
                3,
                "text outside the root element: only comments may follow </speech>");
        assertAt(refused("<speech>x</speech><speech>y</speech>"), 1, 19, "text outside the root");
    }

    @Test
    void malformedXml() {
        assertAt(refused("<speech>\n<joy>x</speech>"), 2, 9, "malformed XML");
        InvalidInputException e = refused("<speech>\n  a &nbsp; b</speech>");
        // The parser reports the end of the reference.
        assertAt(e, 2, 11, "malformed XML");
        assertTrue(e.getMessage().contains("nbsp"), e.getMessage());
        assertTrue(refused("<speech a=1>x</speech>").getMessage().startsWith("t.xml:1:"));
        assertTrue(refused("<speech>x").getMessage().contains("malformed XML"));
        assertTrue(
                refused("<speech><joy intensity='1' intensity='0'>x</joy></speech>")
                        .getMessage()
                        .contains("malformed XML"));
        assertFalse(refused("<speech>\n<joy>x</speech>").getMessage().contains("\n"));
    }

    @Test
    void emptyInputHasNothingToSay() {
        for (String empty : new String[] {"", "   ", "\n\t\r\n", "\u00a0", "\uFEFF"}) {
            InvalidInputException e = refused(empty);
            assertTrue(e.getMessage().startsWith("t.xml: nothing to say"), e.getMessage());
        }
        assertTrue(
                refused(new byte[0]).getMessage().contains("nothing to say: the input is empty"));
        assertAt(refused("<speech>\n</speech>"), 1, 1, "nothing to say");
        assertAt(refused("<speech><joy> </joy><!-- x --></speech>"), 1, 1, "nothing to say");
        assertTrue(refused("<!-- only a comment -->").getMessage().contains("nothing to say"));
        // A break alone is something to do.
        assertEquals(1, parse("<speech><break time=\"1s\"/></speech>").items().size());
    }

    // ---- safety ----

    @Test
    void xxePayloadIsRefusedWithoutReadingTheFile() {
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () -> ScriptParser.parse("xxe.xml", resource("xxe.xml")));
        assertTrue(
                e.getMessage().startsWith("xxe.xml:2:1: a DOCTYPE is not allowed"), e.getMessage());
        assertFalse(e.getMessage().contains("root:"), e.getMessage());
    }

    @Test
    void xxeOfAFileWithASecretNeverShowsTheSecret(@TempDir Path dir) throws IOException {
        Path secret = dir.resolve("secret.txt");
        Files.writeString(secret, "TOP-SECRET-42");
        String doc =
                "<!-- hidden after a comment -->\n<!doctype speech [<!ENTITY s SYSTEM \""
                        + secret.toUri()
                        + "\">]>\n<speech>&s;</speech>";
        InvalidInputException e = refused(doc);
        assertAt(e, 2, 1, "a DOCTYPE is not allowed");
        assertFalse(e.getMessage().contains("TOP-SECRET"));
    }

    @Test
    void billionLaughsIsRefusedAtTheDoctype() {
        InvalidInputException e =
                assertThrows(
                        InvalidInputException.class,
                        () -> ScriptParser.parse("lol.xml", resource("billion-laughs.xml")));
        assertTrue(
                e.getMessage().startsWith("lol.xml:2:1: a DOCTYPE is not allowed"), e.getMessage());
    }

    @Test
    void fiveMegabytesOfTextAreRefusedByTheSizeLimit() {
        byte[] big = new byte[5_000_000];
        Arrays.fill(big, (byte) 'a');
        InvalidInputException e = refused(big);
        assertEquals(
                "t.xml: too large: 5000000 bytes; a script may have at most 1000000 bytes (split"
                        + " it into several)",
                e.getMessage());
        InvalidInputException s = refused("<speech>" + "a ".repeat(2_500_000) + "</speech>");
        assertTrue(s.getMessage().contains("too large: at least 5000017 bytes"), s.getMessage());
        // Multi-byte characters count as their UTF-8 bytes.
        InvalidInputException cjk = refused("\u4e2d".repeat(400_000));
        assertTrue(cjk.getMessage().contains("too large: 1200000 bytes"), cjk.getMessage());
    }

    @Test
    void justUnderTheSizeLimitIsFine() {
        String body = "word ".repeat((ScriptParser.MAX_BYTES - 17) / 5);
        Script s = parse("<speech>" + body + "</speech>");
        assertEquals(1, s.items().size());
    }

    @Test
    void binaryGarbageNamesTheByteOffset() {
        assertEquals(
                "t.xml: byte 3: NUL byte: this is binary data (or UTF-16), not a UTF-8 text script",
                refused(new byte[] {'<', 's', 'p', 0, 1, 2}).getMessage());
        assertEquals(
                "t.xml: byte 2: invalid UTF-8 (byte 0xFF); scripts must be UTF-8 text",
                refused(new byte[] {'h', 'i', (byte) 0xFF, 'x'}).getMessage());
        // A truncated multi-byte sequence, an overlong encoding, an encoded surrogate.
        assertTrue(
                refused(new byte[] {'a', (byte) 0xC3})
                        .getMessage()
                        .contains("byte 1: invalid UTF-8"));
        assertTrue(
                refused(new byte[] {'a', (byte) 0xC0, (byte) 0xAF})
                        .getMessage()
                        .contains("byte 1: invalid UTF-8"));
        assertTrue(
                refused(new byte[] {'a', 'b', (byte) 0xED, (byte) 0xA0, (byte) 0x80})
                        .getMessage()
                        .contains("byte 2: invalid UTF-8"));
        assertEquals(
                "t.xml: byte 1: control character 0x07 is not allowed in a script (binary data?)",
                refused(new byte[] {'a', 7}).getMessage());
        assertTrue(
                refused(new byte[] {(byte) 0xFF, (byte) 0xFE, '<', 0})
                        .getMessage()
                        .contains("UTF-16"));
        // A PNG header, as a user might pass the wrong file.
        byte[] png = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0};
        assertTrue(refused(png).getMessage().startsWith("t.xml: byte 0: invalid UTF-8"));
        assertTrue(
                refused("a\ud800b")
                        .getMessage()
                        .contains("character 1: an unpaired UTF-16 surrogate"));
    }

    @Test
    void utf8WithByteOrderMarkAndNonAsciiText() {
        byte[] bom = {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF};
        byte[] body =
                "<speech>\n Ça va? \uD83D\uDE00 <joy>très bien</joy></speech>"
                        .getBytes(StandardCharsets.UTF_8);
        byte[] all = new byte[bom.length + body.length];
        System.arraycopy(bom, 0, all, 0, 3);
        System.arraycopy(body, 0, all, 3, body.length);
        Script s = ScriptParser.parse("t.xml", all);
        assertEquals(
                List.of(
                        new ScriptText("Ça va? \uD83D\uDE00", Emotion.NEUTRAL, 1, 2, 2),
                        new ScriptText("très bien", Emotion.JOY, 1, 2, 17)),
                s.items());
        assertEquals(2, text(s, 0).column());
        assertEquals(17, text(s, 1).column());
    }

    @Test
    void declaredEncodingOtherThanUtf8IsRefused() {
        assertAt(
                refused("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?><speech>x</speech>"),
                1,
                1,
                "encoding=\"ISO-8859-1\", but scripts are read as UTF-8");
        assertEquals(
                1,
                parse("<?xml version='1.0' encoding='US-ASCII'?><speech>x</speech>")
                        .items()
                        .size());
    }

    @Test
    void nestingDeeperThanTheLimitIsRefused() {
        StringBuilder ok = new StringBuilder("<speech>");
        for (int i = 1; i < ScriptParser.MAX_DEPTH; i++) {
            ok.append("<joy>");
        }
        ok.append("deep");
        for (int i = 1; i < ScriptParser.MAX_DEPTH; i++) {
            ok.append("</joy>");
        }
        assertEquals(
                List.of(new ScriptText("deep", Emotion.JOY, 1, 1, 1)),
                parse(ok.append("</speech>").toString()).items());

        StringBuilder deep = new StringBuilder("<speech>\n");
        for (int i = 0; i < 100_000; i++) {
            deep.append("<joy>");
        }
        InvalidInputException e = refused(deep.toString());
        assertAt(e, 2, 1 + 5 * (ScriptParser.MAX_DEPTH - 1), "nested more than 32 deep");
    }

    @Test
    void theBytesAndTheStringEntryPointsAgree() {
        String doc =
                "<speech>a <joy intensity=\"0.5\">b</joy><break time=\"1s\"/><mark name=\"m\"/></speech>";
        assertEquals(
                parse(doc).items(),
                ScriptParser.parse("t.xml", doc.getBytes(StandardCharsets.UTF_8)).items());
        assertEquals(parse(doc).toString(), parse(doc).toString());
    }

    /** One line per item, {@code line:column item}, as the golden files hold them. */
    private static String listing(Script s) {
        StringBuilder sb = new StringBuilder();
        for (ScriptItem i : s.items()) {
            sb.append(i.line()).append(':').append(i.column()).append(' ').append(i).append('\n');
        }
        return sb.toString();
    }

    @Test
    void theExamplesMatchTheirGoldenListings() throws IOException {
        for (String name : new String[] {"paper", "emotions", "ssml"}) {
            Path file = Path.of("examples", name + ".xml");
            Script s = ScriptParser.parse(file.toString(), Files.readAllBytes(file));
            assertEquals(
                    new String(resource(name + ".items.txt"), StandardCharsets.UTF_8),
                    listing(s),
                    name);
        }
    }

    @Test
    void theExamplesParse() throws IOException {
        Path examples = Path.of("examples");
        Script paper =
                ScriptParser.parse("paper.xml", Files.readAllBytes(examples.resolve("paper.xml")));
        assertEquals(ScriptParser.parse("paper.xml", resource("paper.xml")), paper);

        Script emotions =
                ScriptParser.parse(
                        "emotions.xml", Files.readAllBytes(examples.resolve("emotions.xml")));
        for (Emotion e : Emotion.values()) {
            assertTrue(
                    emotions.items().stream()
                            .anyMatch(i -> i instanceof ScriptText t && t.emotion() == e),
                    e.name());
        }
        assertTrue(emotions.items().stream().anyMatch(i -> i instanceof ScriptMark));
        assertEquals(8, emotions.items().stream().filter(i -> i instanceof ScriptBreak).count());

        Script ssml =
                ScriptParser.parse("ssml.xml", Files.readAllBytes(examples.resolve("ssml.xml")));
        assertEquals(List.of(new ScriptMark("greeting", 1, 1)), ssml.items().subList(0, 1));
        assertTrue(
                ssml.items()
                        .contains(
                                new ScriptText(
                                        "It is good to have you here.",
                                        Emotion.JOY,
                                        1,
                                        "en-us",
                                        1,
                                        1)));
    }
}
