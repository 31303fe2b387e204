package org.mobiface.core.viseme;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.mobiface.core.InvalidInputException;

class VisemeSetsTest {

    /** Table 1's rows as printed (a verbatim copy of PAPER.md's table), one per viseme. */
    static Stream<Arguments> table1Rows() {
        List<Arguments> rows = new ArrayList<>();
        for (String line : resourceText("paper-table1.md").split("\n")) {
            if (!line.startsWith("| ") || line.startsWith("| phonemes")) {
                continue;
            }
            String[] cells = line.split("\\|");
            List<String> phones = new ArrayList<>();
            for (String p : cells[1].split(",")) {
                phones.add(p.trim());
            }
            String number = cells[2].trim();
            String viseme = number.equals("neutral") ? "neutral" : "viseme" + number;
            rows.add(Arguments.of(viseme, phones));
        }
        return rows.stream();
    }

    @Test
    void table1CopyHasAllSeventeenRows() {
        assertEquals(17, table1Rows().count());
    }

    @ParameterizedTest(name = "{0} <- {1}")
    @MethodSource("table1Rows")
    void facegen16KeepsEveryTable1RowExactly(String viseme, List<String> phones) {
        VisemeSet set = VisemeSets.builtin("facegen16");
        for (String phone : phones) {
            assertEquals(viseme, set.visemeOf(phone), "Table 1 phone " + phone);
        }
    }

    @Test
    void facegen16KeepsTable1sOddRowsAsPrinted() {
        VisemeSet set = VisemeSets.builtin("facegen16");
        assertEquals("viseme5", set.visemeOf("oy"));
        assertEquals("viseme15", set.visemeOf("hh"));
        assertEquals("viseme1", set.visemeOf("h"));
        assertEquals("viseme16", set.visemeOf("uw"));
        assertEquals("viseme14", set.visemeOf("aw"));
    }

    @Test
    void facegen16VisemesAreNeutralThenViseme1To16AndDriveTheirOwnTargets() {
        VisemeSet set = VisemeSets.builtin("facegen16");
        List<String> expected = new ArrayList<>();
        expected.add("neutral");
        for (int i = 1; i <= 16; i++) {
            expected.add("viseme" + i);
        }
        assertEquals(expected, set.visemes());
        assertEquals("neutral", set.silence());
        for (String v : expected) {
            assertEquals(v, set.targetName(v));
        }
        assertEquals("facegen16", set.name());
        assertEquals(1, set.version());
    }

    @Test
    void computerIsTheDocumentedVisemes() {
        // k ax m p y uw t er, FreeTTS's phones for "computer".
        VisemeSet set = VisemeSets.builtin(VisemeSets.DEFAULT);
        assertEquals("viseme10", set.visemeOf("k"));
        assertEquals("viseme3", set.visemeOf("m"));
        assertEquals("viseme3", set.visemeOf("p"));
        assertEquals("viseme5", set.visemeOf("y"));
        assertEquals("viseme5", set.visemeOf("t"));
        assertEquals("viseme16", set.visemeOf("uw"));
        assertEquals("viseme1", set.visemeOf("ax"));
        assertEquals("viseme14", set.visemeOf("er"));
    }

    @Test
    void facegen16AddedPhonesTakeTheirDocumentedRows() {
        VisemeSet set = VisemeSets.builtin("facegen16");
        assertEquals("viseme5", set.visemeOf("s")); // with z
        assertEquals("viseme11", set.visemeOf("l")); // with n
        assertEquals("viseme10", set.visemeOf("ng")); // with k
        assertEquals("viseme7", set.visemeOf("ey")); // Table 1's "ei"
        assertEquals("viseme12", set.visemeOf("ao")); // with o, ow
        assertEquals("viseme1", set.visemeOf("ah")); // with a
        for (String silent : Arrays.asList("pau", "h#", "brth")) {
            assertEquals("neutral", set.visemeOf(silent));
        }
    }

    @Test
    void builtinNamesAndDefault() {
        assertEquals(
                Arrays.asList("facegen16", "mpeg4", "oculus15", "preston-blair", "vrm5"),
                VisemeSets.builtinNames());
        assertEquals("facegen16", VisemeSets.DEFAULT);
        for (String name : VisemeSets.builtinNames()) {
            VisemeSet set = VisemeSets.builtin(name);
            assertEquals(name, set.name());
            assertEquals(1, set.version());
            assertEquals(set.silence(), set.visemes().get(0));
            assertSame(set, VisemeSets.resolve(name));
            for (String v : set.visemes()) {
                assertTrue(!set.targetName(v).isEmpty());
            }
        }
    }

    @Test
    void unknownBuiltinNamesTheOptionAndTheChoices() {
        InvalidInputException e =
                assertThrows(InvalidInputException.class, () -> VisemeSets.builtin("oculus"));
        assertEquals("--visemes", e.field());
        assertEquals(
                "oculus: --visemes: expected one of facegen16, mpeg4, oculus15, preston-blair, vrm5",
                e.getMessage());
    }

    @Test
    void mpeg4VisemesAreInFap1OrderWithTheirTargets() {
        VisemeSet set = VisemeSets.builtin("mpeg4");
        assertEquals(
                Arrays.asList(
                        "none",
                        "p_b_m",
                        "f_v",
                        "th_dh",
                        "t_d",
                        "k_g",
                        "ch_jh_sh",
                        "s_z",
                        "n_l",
                        "r",
                        "aa",
                        "e",
                        "ih",
                        "oh",
                        "uh"),
                set.visemes());
        assertEquals("none", set.silence());
        assertEquals("neutral", set.targetName("none"));
        for (int i = 1; i < 15; i++) {
            assertEquals("mpeg4_viseme" + i, set.targetName(set.visemes().get(i)));
        }
        // The standard's own examples, by FAP 1 number.
        String[][] byNumber = {
            {"1", "p", "b", "m"},
            {"2", "f", "v"},
            {"3", "th", "dh"},
            {"4", "t", "d"},
            {"5", "k", "g"},
            {"6", "ch", "jh", "sh"},
            {"7", "s", "z"},
            {"8", "n", "l"},
            {"9", "r"},
            {"10", "aa"},
            {"11", "eh"},
            {"12", "ih"},
            {"14", "uh"}
        };
        for (String[] row : byNumber) {
            for (int i = 1; i < row.length; i++) {
                assertEquals(
                        Integer.parseInt(row[0]),
                        set.visemes().indexOf(set.visemeOf(row[i])),
                        row[i]);
            }
        }
        assertEquals(13, set.visemes().indexOf(set.visemeOf("ao")));
    }

    @Test
    void oculus15UsesOculusVisemesAndReadyPlayerMeTargets() {
        VisemeSet set = VisemeSets.builtin("oculus15");
        assertEquals(
                Arrays.asList(
                        "sil", "PP", "FF", "TH", "DD", "kk", "CH", "SS", "nn", "RR", "aa", "E",
                        "ih", "oh", "ou"),
                set.visemes());
        assertEquals("viseme_sil", set.targetName("sil"));
        assertEquals("viseme_PP", set.targetName("PP"));
        assertEquals("viseme_kk", set.targetName("kk"));
        assertEquals("viseme_I", set.targetName("ih"));
        assertEquals("viseme_O", set.targetName("oh"));
        assertEquals("viseme_U", set.targetName("ou"));
        assertEquals("PP", set.visemeOf("m"));
        assertEquals("CH", set.visemeOf("sh"));
        assertEquals("nn", set.visemeOf("l"));
        assertEquals("oh", set.visemeOf("ow"));
        assertEquals("ou", set.visemeOf("uh"));
    }

    @Test
    void prestonBlairFollowsRhubarbsShapeMeanings() {
        VisemeSet set = VisemeSets.builtin("preston-blair");
        assertEquals(Arrays.asList("X", "A", "B", "C", "D", "E", "F", "G", "H"), set.visemes());
        assertEquals("X", set.silence());
        String[][] expected = {
            {"A", "m", "b", "p"},
            {"B", "k", "s", "t", "iy"},
            {"C", "eh", "ae"},
            {"D", "aa"},
            {"E", "ao", "er"},
            {"F", "uw", "ow", "w"},
            {"G", "f", "v"},
            {"H", "l"},
            {"X", "pau", "h#"}
        };
        for (String[] row : expected) {
            for (int i = 1; i < row.length; i++) {
                assertEquals(row[0], set.visemeOf(row[i]), row[i]);
            }
        }
        assertEquals("neutral", set.targetName("X"));
        assertEquals("mouth_D", set.targetName("D"));
    }

    @Test
    void everyBuiltinMapsItsSilentPhonesToSilence() {
        for (String name : VisemeSets.builtinNames()) {
            VisemeSet set = VisemeSets.builtin(name);
            for (String silent : Arrays.asList("pau", "h#", "brth")) {
                assertEquals(set.silence(), set.visemeOf(silent), name + " " + silent);
            }
        }
    }

    @Test
    void everyBuiltinRowHasAComment() {
        // The tables are documentation: every viseme and map row says where it comes from.
        for (String name : VisemeSets.builtinNames()) {
            String[] lines = resourceText(name + ".visemes").split("\n");
            for (int i = 0; i < lines.length; i++) {
                String line = lines[i];
                if (line.startsWith("map ") || line.startsWith("viseme ")) {
                    assertTrue(line.contains(" # "), name + ".visemes:" + (i + 1) + " " + line);
                }
            }
        }
    }

    @Test
    void facegen16SaysWhichRowsAreTable1sAndWhichAreAdded() {
        Set<String> table1 = new LinkedHashSet<>();
        table1Rows()
                .forEach(
                        a -> {
                            @SuppressWarnings("unchecked")
                            List<String> phones = (List<String>) a.get()[1];
                            table1.addAll(phones);
                        });
        int added = 0;
        for (String line : resourceText("facegen16.visemes").split("\n")) {
            if (!line.startsWith("map ")) {
                continue;
            }
            String phone = line.split("\\s+")[1];
            String comment = line.substring(line.indexOf(" # ") + 3);
            if (table1.contains(phone)) {
                assertTrue(comment.startsWith("Table 1"), line);
            } else {
                assertTrue(comment.startsWith("added: "), line);
                added++;
            }
        }
        assertEquals(table1.size(), VisemeSets.builtin("facegen16").phones().size() - added);
    }

    @Test
    void customTableFromAFile() throws Exception {
        String path = resourcePath("custom-lips.visemes").toString();
        VisemeSet set = VisemeSets.resolve(path);
        assertEquals("custom-lips", set.name());
        assertEquals(3, set.version());
        assertEquals(Arrays.asList("rest", "closed", "open"), set.visemes());
        assertEquals("closed", set.visemeOf("p"));
        assertEquals("closed", set.visemeOf("P"));
        assertEquals("rest", set.visemeOf("h#"));
        assertEquals("JawOpen", set.targetName("open"));
        Set<String> phones =
                new LinkedHashSet<>(Arrays.asList("pau", "h#", "p", "b", "m", "aa", "iy"));
        assertEquals(phones, set.phones());
    }

    @Test
    void customTableFromText() {
        VisemeSet set =
                VisemeSets.parse(
                        "<text>",
                        """
                        set two
                        version 1
                        viseme shut Shut
                        viseme open Open
                        silence shut
                        map pau shut
                        map AA open
                        """);
        assertEquals("open", set.visemeOf("aa"));
        assertEquals("shut", set.silence());
        assertEquals(Arrays.asList("shut", "open"), set.visemes());
    }

    @Test
    void silenceIsListedFirstWhereverItIsDeclared() {
        VisemeSet set =
                VisemeSets.parse(
                        "t",
                        "set s\nversion 2\nsilence rest\nviseme a A\nviseme rest R\nmap p a\n");
        assertEquals(Arrays.asList("rest", "a"), set.visemes());
    }

    @Test
    void aMissingFileNamesTheOptionAndTheBuiltins(@TempDir Path dir) {
        String path = dir.resolve("nope.visemes").toString();
        InvalidInputException e =
                assertThrows(InvalidInputException.class, () -> VisemeSets.resolve(path));
        assertEquals("--visemes", e.field());
        assertTrue(e.getMessage().startsWith(path + ": --visemes: no such builtin set or file"));
        assertTrue(e.getMessage().contains("facegen16, mpeg4, oculus15, preston-blair"));
        InvalidInputException d =
                assertThrows(InvalidInputException.class, () -> VisemeSets.resolve(dir.toString()));
        assertTrue(d.getMessage().contains("not a regular file"), d.getMessage());
    }

    @Test
    void aFileThatIsNotTextIsRefused(@TempDir Path dir) throws IOException {
        Path png = dir.resolve("face.png");
        Files.write(png, new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0});
        InvalidInputException e =
                assertThrows(InvalidInputException.class, () -> VisemeSets.resolve(png.toString()));
        assertEquals(
                png + ": byte 0: not a text file: expected a UTF-8 viseme table", e.getMessage());

        Path nul = dir.resolve("nul.visemes");
        Files.write(nul, "set a\nversion 1\nma\u0000p\n".getBytes(StandardCharsets.UTF_8));
        InvalidInputException n =
                assertThrows(InvalidInputException.class, () -> VisemeSets.resolve(nul.toString()));
        assertEquals(3, n.line());
        assertEquals(
                nul + ":3:3: not a text file: control character U+0000; expected a viseme table",
                n.getMessage());
    }

    @Test
    void aTooLargeFileIsRefusedWithoutReadingItAll(@TempDir Path dir) throws IOException {
        Path big = dir.resolve("big.visemes");
        byte[] comment = new byte[VisemeTableReader.MAX_BYTES + 1];
        Arrays.fill(comment, (byte) '#');
        Files.write(big, comment);
        InvalidInputException e =
                assertThrows(InvalidInputException.class, () -> VisemeSets.resolve(big.toString()));
        assertEquals(
                big + ": too large for a viseme table (more than 262144 bytes)", e.getMessage());
        // Exactly the limit is fine as far as size goes (it then lacks a header).
        Files.write(big, Arrays.copyOf(comment, VisemeTableReader.MAX_BYTES));
        InvalidInputException h =
                assertThrows(InvalidInputException.class, () -> VisemeSets.resolve(big.toString()));
        assertTrue(h.getMessage().contains("without a 'set NAME' line"), h.getMessage());
    }

    @Test
    void aByteOrderMarkIsIgnored(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("bom.visemes");
        Files.write(
                f,
                "\uFEFFset b\nversion 1\nsilence s\nviseme s S\nmap pau s\n"
                        .getBytes(StandardCharsets.UTF_8));
        assertEquals("b", VisemeSets.resolve(f.toString()).name());
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "FACEGEN16"})
    void emptyOrWronglyCasedNamesAreNotBuiltins(String name) {
        assertThrows(InvalidInputException.class, () -> VisemeSets.resolve(name));
    }

    static String resourceText(String name) {
        try (InputStream in = VisemeSetsTest.class.getResourceAsStream(name)) {
            if (in == null) {
                throw new IllegalStateException("no resource " + name);
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    static Path resourcePath(String name) throws URISyntaxException {
        return Paths.get(VisemeSetsTest.class.getResource(name).toURI());
    }
}
