package org.mobiface.core.format;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;

class ObjSetReaderTest {
    /** A FaceGen-style cube corner: quads, separate v/vt/vn indices, two materials. */
    private static final String NEUTRAL =
            """
            # FaceGen-like export
            mtllib head.mtl
            v 0 0 0
            v 1 0 0
            v 1 1 0
            v 0 1 0
            v 0 0 1
            vt 0 0
            vt 1 0
            vt 1 1
            vt 0 1
            vn 0 0 1
            vn 0 1 0
            g face
            usemtl skin
            f 1/1/1 2/2/1 3/3/1 4/4/1
            usemtl lips
            f 1/1/2 5/2/2 2/3/2
            g face
            usemtl skin
            f -1/-3/-2 1/1/1 4/4/1
            """;

    private static final String MTL =
            """
            newmtl skin
            Kd 0.9 0.8 0.7
            Ks 0.1 0.1 0.1
            Ns 100
            map_Kd -s 1 1 1 textures/skin.raw
            newmtl lips
            Kd 0.7 0.2 0.2
            d 0.5
            """;

    private static Map<String, byte[]> set(String neutral) {
        Map<String, byte[]> files = new LinkedHashMap<>();
        files.put("neutral.obj", neutral.getBytes(StandardCharsets.UTF_8));
        files.put("head.mtl", MTL.getBytes(StandardCharsets.UTF_8));
        files.put(
                "skin.raw",
                TestHeads.RAW.encode(
                        new org.mobiface.core.mesh.TextureImage(
                                "x", 2, 1, new int[] {-1, 0xFF102030})));
        return files;
    }

    private static MorphMesh read(Map<String, byte[]> files, List<String> warnings)
            throws Exception {
        return ObjSetReader.read(TestHeads.folder(files), TestHeads.RAW, warnings);
    }

    @Test
    void weldsSeparateIndicesIntoUniqueCombinationsConsistentlyAcrossTheSet() throws Exception {
        Map<String, byte[]> files = set(NEUTRAL);
        // The target moves position 3 (1-based) by +z 0.5 and keeps everything else.
        files.put(
                "joy.obj",
                NEUTRAL.replace("v 1 1 0", "v 1 1 0.5").getBytes(StandardCharsets.UTF_8));
        List<String> warnings = new ArrayList<>();
        MorphMesh m = read(files, warnings);
        // Distinct (v,vt,vn) corners: 1/1/1 2/2/1 3/3/1 4/4/1 1/1/2 5/2/2 2/3/2 5/2/... (-1/-3/-2 =
        // 5/2/1)
        assertEquals(8, m.base().vertexCount());
        assertEquals(4, m.base().triangleCount());
        assertEquals(2, m.base().parts().size(), "usemtl groups -> parts, repeated groups merged");
        assertEquals("face", m.base().parts().get(0).name());
        assertEquals("skin", m.base().parts().get(0).material());
        assertEquals(3, m.base().parts().get(0).triangleCount());
        assertEquals("lips", m.base().parts().get(1).material());
        MorphTarget joy = m.target("joy");
        assertEquals(1, joy.size(), "only the welded vertex of position 3 moves: " + joy.size());
        assertEquals(0.5f, joy.positionDeltasView()[2], 1e-6f);
        // Materials: Ns 0..1000 -> shininess 0..128, d -> alpha, map_Kd's last token, path
        // stripped.
        assertEquals(12.8f, m.base().materials().get("skin").shininess(), 1e-4f);
        assertEquals("skin.raw", m.base().materials().get("skin").texture());
        assertEquals(0.5f, m.base().materials().get("lips").diffuse()[3], 0f);
        assertEquals(0xFF102030, m.base().textures().get("skin.raw").pixel(1, 0));
        assertTrue(warnings.isEmpty(), warnings.toString());
    }

    @Test
    void writtenSetReadsBackIdentically() throws Exception {
        MorphMesh head = TestHeads.sphere(8, 12);
        Map<String, byte[]> files = ObjSetWriter.write(head, TestHeads.RAW);
        assertTrue(
                files.containsKey("neutral.obj")
                        && files.containsKey("joy.obj")
                        && files.containsKey("landmarks.txt"));
        List<String> warnings = new ArrayList<>();
        MorphMesh back = read(files, warnings);
        TestHeads.assertSameModel(head, back, 1e-6f);
        assertTrue(warnings.isEmpty(), warnings.toString());
        // Deterministic output.
        Map<String, byte[]> again = ObjSetWriter.write(back, TestHeads.RAW);
        assertEquals(
                new String(files.get("joy.obj"), StandardCharsets.UTF_8),
                new String(again.get("joy.obj"), StandardCharsets.UTF_8));
    }

    @Test
    void targetOrderFollowsTargetsTxtElseNaturalNameOrder() throws Exception {
        Map<String, byte[]> files = set(NEUTRAL);
        for (String t : new String[] {"viseme10", "viseme2", "blink"}) {
            files.put(t + ".obj", NEUTRAL.getBytes(StandardCharsets.UTF_8));
        }
        MorphMesh m = read(files, new ArrayList<>());
        assertEquals("blink", m.targets().get(0).name());
        assertEquals("viseme2", m.targets().get(1).name());
        assertEquals("viseme10", m.targets().get(2).name());
        assertEquals(0, m.targets().get(0).size(), "an unmoved target keeps no vertex");
        files.put("targets.txt", "viseme10\n# comment\nblink\n".getBytes(StandardCharsets.UTF_8));
        List<String> warnings = new ArrayList<>();
        m = read(files, warnings);
        assertEquals(
                List.of("viseme10", "blink", "viseme2"),
                m.targets().stream().map(MorphTarget::name).toList());
        assertEquals(1, warnings.size(), warnings.toString());
    }

    @Test
    void missingTextureIsAWarningAndAPlainMaterial() throws Exception {
        Map<String, byte[]> files = set(NEUTRAL);
        files.remove("skin.raw");
        List<String> warnings = new ArrayList<>();
        MorphMesh m = read(files, warnings);
        assertNull(m.base().materials().get("skin").texture());
        assertEquals(1, warnings.size());
        assertTrue(
                warnings.get(0).startsWith("head.mtl:5: texture skin.raw not found"),
                warnings.get(0));
    }

    @Test
    void missingMaterialLibraryAndUndefinedMaterialAreWarnings() throws Exception {
        Map<String, byte[]> files = set(NEUTRAL);
        files.remove("head.mtl");
        List<String> warnings = new ArrayList<>();
        MorphMesh m = read(files, warnings);
        assertEquals(2, m.base().parts().size());
        assertTrue(warnings.size() >= 2, warnings.toString());
    }

    @Test
    void featurePointsSidecarMapsObjVertexNumbersToWeldedVertices() throws Exception {
        Map<String, byte[]> files = set(NEUTRAL);
        files.put("landmarks.txt", "# id v\n8.1 3\n2.2   5\n".getBytes(StandardCharsets.UTF_8));
        MorphMesh m = read(files, new ArrayList<>());
        float[] p = m.base().positions();
        int v = m.featurePoints().get("8.1").vertex();
        assertEquals(1f, p[3 * v], 0f);
        assertEquals(1f, p[3 * v + 1], 0f);
        int w = m.featurePoints().get("2.2").vertex();
        assertEquals(1f, p[3 * w + 2], 0f);
    }

    private static InvalidInputException fails(Map<String, byte[]> files) {
        return assertThrows(InvalidInputException.class, () -> read(files, new ArrayList<>()));
    }

    @Test
    void targetWithOtherVertexCountIsAnErrorNamingTheFile() {
        Map<String, byte[]> files = set(NEUTRAL);
        files.put("anger.obj", (NEUTRAL + "v 2 2 2\n").getBytes(StandardCharsets.UTF_8));
        InvalidInputException e = fails(files);
        assertEquals("anger.obj", e.source());
        assertTrue(e.getMessage().contains("6 vertices but neutral.obj has 5"), e.getMessage());
    }

    @Test
    void targetWithOtherFacesIsAnErrorAtTheLine() {
        Map<String, byte[]> files = set(NEUTRAL);
        files.put(
                "anger.obj",
                NEUTRAL.replace("f 1/1/2 5/2/2 2/3/2", "f 1/1/2 2/3/2 5/2/2")
                        .getBytes(StandardCharsets.UTF_8));
        InvalidInputException e = fails(files);
        assertEquals("anger.obj", e.source());
        assertEquals(18, e.line());
        files.put(
                "anger.obj",
                NEUTRAL.replace("f -1/-3/-2 1/1/1 4/4/1\n", "").getBytes(StandardCharsets.UTF_8));
        e = fails(files);
        assertTrue(e.getMessage().contains("triangles but neutral.obj has"), e.getMessage());
    }

    @Test
    void badNumbersAndIndicesNameFileAndLine() {
        String[][] cases = {
            {"v 1 1 0", "v 1 NaN 0", "5", "finite number"},
            {"v 1 1 0", "v 1 Infinity 0", "5", "finite number"},
            {"v 1 1 0", "v 1 1e39 0", "5", "finite number"},
            {"v 1 1 0", "v 1 1", "5", "needs x y z"},
            {"v 1 1 0", "v 1 0x10 0", "5", "finite number"},
            {
                "f 1/1/2 5/2/2 2/3/2",
                "f 1/1/2 6/2/2 2/3/2",
                "18",
                "position index 6 but the file has 5"
            },
            {"f 1/1/2 5/2/2 2/3/2", "f 1/1/2 5/9/2 2/3/2", "18", "texture coordinate index 9"},
            {"f 1/1/2 5/2/2 2/3/2", "f 1/1/2 0/2/2 2/3/2", "18", "index 0"},
            {"f 1/1/2 5/2/2 2/3/2", "f 1/1/2 -9/2/2 2/3/2", "18", "before the first"},
            {"f 1/1/2 5/2/2 2/3/2", "f 1/1/2 5/2/2", "18", "at least 3 corners"},
            {"f 1/1/2 5/2/2 2/3/2", "f 1/1/2 5/a/2 2/3/2", "18", "bad texture coordinate index"},
            {"f 1/1/2 5/2/2 2/3/2", "f 1/1/2 5/2/2/2 2/3/2", "18", "bad face corner"},
            {"f 1/1/2 5/2/2 2/3/2", "f 1/1/2 99999999999 2/3/2", "18", "bad position index"},
        };
        for (String[] c : cases) {
            InvalidInputException e = fails(set(NEUTRAL.replace(c[0], c[1])));
            assertEquals("neutral.obj", e.source(), c[1]);
            assertEquals(Integer.parseInt(c[2]), e.line(), c[1] + ": " + e.getMessage());
            assertTrue(e.getMessage().contains(c[3]), c[1] + ": " + e.getMessage());
        }
    }

    @Test
    void badSidecarsAndMaterialsNameFileAndLine() {
        Map<String, byte[]> files = set(NEUTRAL);
        files.put("landmarks.txt", "8.1 3\n2.2 6\n".getBytes(StandardCharsets.UTF_8));
        InvalidInputException e = fails(files);
        assertEquals("landmarks.txt", e.source());
        assertEquals(2, e.line());
        files.put("landmarks.txt", "8.1 three\n".getBytes(StandardCharsets.UTF_8));
        assertEquals(1, fails(files).line());
        files.remove("landmarks.txt");
        files.put("targets.txt", "nosuch\n".getBytes(StandardCharsets.UTF_8));
        assertEquals("targets.txt", fails(files).source());
        files.remove("targets.txt");
        files.put("head.mtl", "newmtl skin\nKd 1 nan 1\n".getBytes(StandardCharsets.UTF_8));
        e = fails(files);
        assertEquals("head.mtl", e.source());
        assertEquals(2, e.line());
        files.put("head.mtl", "Kd 1 1 1\n".getBytes(StandardCharsets.UTF_8));
        assertEquals(1, fails(files).line());
    }

    @Test
    void emptyOrMissingNeutralIsAnError() {
        Map<String, byte[]> files = set(NEUTRAL);
        files.put("neutral.obj", "v 1 2 3\n".getBytes(StandardCharsets.UTF_8));
        assertTrue(fails(files).getMessage().contains("no faces"));
        files.remove("neutral.obj");
        assertTrue(fails(files).getMessage().contains("no neutral.obj"));
    }

    @Test
    void polygonLargerThanTheLimitIsRefusedNotAllocated() {
        StringBuilder f = new StringBuilder("f");
        for (int i = 0; i < ModelLimits.MAX_FACE_CORNERS + 5; i++) {
            f.append(" 1");
        }
        InvalidInputException e = fails(set(NEUTRAL + f + "\n"));
        assertTrue(e.getMessage().contains("polygon too large"), e.getMessage());
    }

    @Test
    void fuzzedFilesOnlyEverGiveInvalidInput() {
        Map<String, byte[]> good = ObjSetWriter.write(TestHeads.sphere(3, 4), TestHeads.RAW);
        Random rnd = new Random(42);
        String[] victims = {"neutral.obj", "joy.obj", "model.mtl", "landmarks.txt", "targets.txt"};
        for (int i = 0; i < 400; i++) {
            Map<String, byte[]> files = new LinkedHashMap<>(good);
            String name = victims[rnd.nextInt(victims.length)];
            byte[] b = files.get(name).clone();
            if (rnd.nextBoolean()) {
                b = java.util.Arrays.copyOf(b, rnd.nextInt(b.length + 1));
            } else {
                for (int k = 0; k < 1 + rnd.nextInt(8); k++) {
                    b[rnd.nextInt(b.length)] = (byte) rnd.nextInt(256);
                }
            }
            files.put(name, b);
            try {
                read(files, new ArrayList<>());
            } catch (InvalidInputException e) {
                assertEquals(1, e.getMessage().split("\n").length);
            } catch (Exception e) {
                throw new AssertionError("fuzz case " + i + " on " + name + " threw " + e, e);
            }
        }
    }
}
