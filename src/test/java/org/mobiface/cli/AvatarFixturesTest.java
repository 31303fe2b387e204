package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.Isolated;
import org.mobiface.core.head.DefaultHead;
import org.mobiface.core.mesh.HeadBounds;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.mesh.MorphTarget;
import org.mobiface.core.render.FaceCamera;
import org.mobiface.core.render.Framing;
import org.mobiface.core.rig.TargetRoles;
import org.mobiface.export.ModelFiles;
import org.mobiface.export.gltf.AvatarFixtures;

/**
 * Bring your own avatar: the default head exported under each naming web avatars use (ours,
 * Oculus/Ready Player Me, ARKit-only, VRM 0.x, VRM 1.0), packed by gltfpack with its default
 * quantisation and with meshopt compression, one with WebP textures ({@link AvatarFixtures}). Each
 * loads, picks its viseme set, speaks the paper's sample with no flags, opens its mouth on open
 * vowels and shuts it on b/m/p, and is framed on its head.
 */
@Isolated // renders through GL, like RenderCommandTest
class AvatarFixturesTest {
    private static final Path SAMPLE = Paths.get("examples", "paper.xml").toAbsolutePath();
    private static final int FPS = 10;
    private static final int W = 240, H = 320; // the N95 screen, render's default device

    @TempDir static Path dir;
    private static Path fixtures;
    private static MorphMesh head;
    private static JsonNode defaultTimeline;

    @BeforeAll
    static void makeFixtures() throws Exception {
        fixtures = AvatarFixtures.ensure(Paths.get("target", "avatar-fixtures").toAbsolutePath());
        head = DefaultHead.generate();
        CliProcess t =
                CliProcess.run(
                        dir,
                        "timeline",
                        SAMPLE.toString(),
                        "-q",
                        "--fps",
                        "" + FPS,
                        "-o",
                        "t.json");
        assertEquals(0, t.exitCode, t.stderr);
        defaultTimeline = new ObjectMapper().readTree(dir.resolve("t.json").toFile());
    }

    private static MorphMesh read(String name, List<String> warnings) throws Exception {
        return ModelFiles.read(fixtures.resolve(name + ".glb"), warnings);
    }

    /** Every fixture, its viseme set, and the roles it lacks (the model info report). */
    @Test
    void eachFixtureLoadsAndNamesItsVisemeSetAndMissingRoles() throws Exception {
        Map<String, String> expectedSet = new LinkedHashMap<>();
        expectedSet.put("ours", "facegen16");
        expectedSet.put("oculus", "oculus15");
        expectedSet.put("arkit", "oculus15");
        expectedSet.put("vrm0", "vrm5");
        expectedSet.put("vrm1", "vrm5");
        expectedSet.put("vrm1-webp", "vrm5");
        Map<String, List<String>> missing = new LinkedHashMap<>();
        missing.put("ours", List.of());
        missing.put("oculus", List.of("anger", "disgust", "fear", "surprise", "sadness"));
        missing.put("arkit", List.of("anger", "disgust", "fear", "surprise", "sadness"));
        missing.put("vrm0", List.of("disgust", "fear"));
        missing.put("vrm1", List.of("disgust", "fear"));
        missing.put("vrm1-webp", List.of("disgust", "fear"));
        for (String naming : expectedSet.keySet()) {
            for (String pack : new String[] {"", "-q", "-c"}) {
                String name = naming + pack;
                List<String> warnings = new ArrayList<>();
                MorphMesh m = read(name, warnings);
                assertEquals(List.of(), warnings, name);
                TargetRoles roles = ModelOptions.roles(m, null);
                assertEquals(expectedSet.get(naming), roles.autoVisemes(), name);
                assertEquals(
                        missing.get(naming), roles.missingRoles(), name + ": " + roles.message());
                assertEquals(
                        naming.equals("ours") ? 4 : 4,
                        m.base().textures().size(),
                        name + " textures");
            }
        }
        CliProcess info =
                CliProcess.run(dir, "model", "info", fixtures.resolve("vrm0-c.glb").toString());
        assertEquals(0, info.exitCode, info.stderr);
        String out = new String(info.stdout, java.nio.charset.StandardCharsets.UTF_8);
        assertTrue(
                out.contains(
                        "visemes       vrm5 (--visemes auto: the model has 5 of VRM's 5 vowel"),
                out);
        assertTrue(out.contains("no disgust target"), out);
        assertTrue(
                out.contains("framing       on the head (the vertices skinned to its head joint)"),
                out);
    }

    /**
     * gltfpack's default output (quantised) against the source it was packed from: every source
     * vertex has a packed vertex within the position quantisation (14 bits over the bounds) whose
     * target deltas agree within the delta quantisation; and the meshopt-compressed file decodes to
     * exactly the quantised one.
     */
    @Test
    void packedFixturesEqualTheirSourceWithinQuantisation() throws Exception {
        for (String naming : AvatarFixtures.NAMINGS) {
            MorphMesh src = read(naming, new ArrayList<>());
            MorphMesh q = read(naming + "-q", new ArrayList<>());
            MorphMesh c = read(naming + "-c", new ArrayList<>());
            assertEquals(q.base().vertexCount(), c.base().vertexCount(), naming);
            assertTrue(
                    Arrays.equals(q.base().positionsView(), c.base().positionsView()),
                    naming + ": meshopt decodes to the quantised positions exactly");
            for (int t = 0; t < q.targets().size(); t++) {
                assertTrue(
                        Arrays.equals(
                                q.targets().get(t).positionDeltasView(),
                                c.targets().get(t).positionDeltasView()),
                        naming + ": target " + q.targets().get(t).name());
            }
            assertEquals(src.base().triangleCount(), q.base().triangleCount(), naming);
            float[] b = src.base().bounds();
            double extent = Math.max(b[3] - b[0], Math.max(b[4] - b[1], b[5] - b[2]));
            double step = extent / ((1 << 14) - 1);
            int[] match = nearest(src, q, 2 * step, false);
            for (MorphTarget st : src.targets()) {
                MorphTarget qt = q.target(st.name());
                if (qt == null && naming.startsWith("vrm") && !st.name().startsWith("Fcl_")) {
                    continue; // a VRM expression: gltfpack drops the VRM extension that made it
                }
                assertNotNull(qt, naming + ": " + st.name());
                float[] sd = dense(st, src.base().vertexCount());
                float[] qd = dense(qt, q.base().vertexCount());
                double worst = 0, size = 0;
                for (int v = 0; v < match.length; v++) {
                    for (int k = 0; k < 3; k++) {
                        worst = Math.max(worst, Math.abs(sd[3 * v + k] - qd[3 * match[v] + k]));
                        size = Math.max(size, Math.abs(sd[3 * v + k]));
                    }
                }
                // gltfpack quantises deltas on the position grid; allow two steps (rounding of
                // base and target) plus the grid of a narrower delta type.
                assertTrue(
                        worst <= 3 * step + size / 127,
                        String.format(
                                Locale.ROOT,
                                "%s %s: delta differs by %.6f (step %.6f, largest delta %.4f)",
                                naming,
                                st.name(),
                                worst,
                                step,
                                size));
            }
        }
    }

    /**
     * For each vertex of {@code a} the vertex of {@code b} at (nearly) the same place; fails if
     * none, unless {@code lenient} (then -1: vertices no face uses are not exported).
     */
    private static int[] nearest(MorphMesh a, MorphMesh b, double tol, boolean lenient) {
        float[] pa = a.base().positionsView(), pb = b.base().positionsView();
        float[] ta = a.base().texCoordsView(), tb = b.base().texCoordsView();
        float[] na = a.base().normalsView(), nb = b.base().normalsView();
        Map<Long, List<Integer>> grid = new LinkedHashMap<>();
        double cell = 4 * tol;
        for (int i = 0; i < pb.length / 3; i++) {
            grid.computeIfAbsent(key(pb, i, cell, 0, 0, 0), k -> new ArrayList<>()).add(i);
        }
        int[] out = new int[pa.length / 3];
        for (int i = 0; i < out.length; i++) {
            int best = -1;
            double bd = Double.MAX_VALUE, be = Double.MAX_VALUE;
            for (int dx = -1; dx <= 1; dx++) {
                for (int dy = -1; dy <= 1; dy++) {
                    for (int dz = -1; dz <= 1; dz++) {
                        for (int j : grid.getOrDefault(key(pa, i, cell, dx, dy, dz), List.of())) {
                            double d = 0;
                            for (int k = 0; k < 3; k++) {
                                d = Math.max(d, Math.abs(pa[3 * i + k] - pb[3 * j + k]));
                            }
                            if (d > tol) {
                                continue;
                            }
                            // Seams and the lip line hold several vertices at one place: tell
                            // them apart by texture coordinates and normals.
                            double e = 0;
                            for (int k = 0; k < 2; k++) {
                                e += Math.abs(ta[2 * i + k] - tb[2 * j + k]);
                            }
                            for (int k = 0; k < 3; k++) {
                                e += 0.01 * Math.abs(na[3 * i + k] - nb[3 * j + k]);
                            }
                            if (e < be) {
                                be = e;
                                bd = d;
                                best = j;
                            }
                        }
                    }
                }
            }
            assertTrue(
                    lenient || bd <= tol,
                    "vertex " + i + " moved by " + bd + " (tolerance " + tol + ")");
            out[i] = best;
        }
        return out;
    }

    private static long key(float[] p, int i, double cell, int dx, int dy, int dz) {
        long x = (long) Math.floor(p[3 * i] / cell) + dx;
        long y = (long) Math.floor(p[3 * i + 1] / cell) + dy;
        long z = (long) Math.floor(p[3 * i + 2] / cell) + dz;
        return (x * 73856093L) ^ (y * 19349663L) ^ (z * 83492791L);
    }

    private static float[] dense(MorphTarget t, int n) {
        float[] d = new float[3 * n];
        int[] v = t.verticesView();
        for (int i = 0; i < v.length; i++) {
            System.arraycopy(t.positionDeltasView(), 3 * i, d, 3 * v[i], 3);
        }
        return d;
    }

    /**
     * Each naming, meshopt-packed (the hardest path), plus the WebP one: {@code render} with no
     * flags speaks the paper's sample; frames in open vowels show the mouth interior, frames in b,
     * m, p show none; the head fills at least half the frame height.
     */
    @Test
    void eachPackedAvatarSpeaksWithOpenVowelsAndClosedLips() throws Exception {
        StringBuilder report = new StringBuilder();
        for (String name :
                new String[] {"ours-c", "oculus-c", "arkit-c", "vrm0-c", "vrm1-c", "vrm1-webp-c"}) {
            Path frames = Paths.get("target", "avatar-frames", name).toAbsolutePath();
            Files.createDirectories(frames.getParent()); // writers make no missing folders
            CliProcess r =
                    CliProcess.run(
                            dir,
                            "render",
                            SAMPLE.toString(),
                            "--model",
                            fixtures.resolve(name + ".glb").toString(),
                            "-o",
                            name + ".mp4",
                            "--frames",
                            frames.toString(),
                            "--fps",
                            "" + FPS,
                            "-q");
            assertEquals(0, r.exitCode, name + ": " + r.stderr);
            MorphMesh m = read(name, new ArrayList<>());
            FaceCamera camera = FaceCamera.of(m, Framing.FACE, 0);
            // The head: the default head's bounds, which every fixture keeps in place.
            float[] hb = head.base().bounds();
            double top = Double.MAX_VALUE, bottom = -Double.MAX_VALUE;
            double[] px = new double[2];
            for (int corner = 0; corner < 8; corner++) {
                camera.project(
                        hb[(corner & 1) * 3],
                        hb[1 + ((corner >> 1) & 1) * 3],
                        hb[2 + ((corner >> 2) & 1) * 3],
                        W,
                        H,
                        px);
                top = Math.min(top, px[1]);
                bottom = Math.max(bottom, px[1]);
            }
            assertTrue(
                    bottom - top >= 0.5 * H,
                    name + ": head spans " + (bottom - top) + " of " + H + " pixels");
            int[] box = RenderCommandTest.mouthBox(head, camera);
            int openTeeth = -1, openFrame = -1;
            List<int[]> closed = new ArrayList<>();
            for (JsonNode ph : defaultTimeline.path("phonemes")) {
                String phone = ph.path("phone").asText();
                double mid = 0.5 * (ph.path("start").asDouble() + ph.path("end").asDouble());
                int k = (int) Math.round(mid * FPS);
                if (phone.matches("aa|ae|ah|ay|aw")) {
                    int[] in = RenderCommandTest.interior(frame(frames, k), box);
                    if (in[0] > openTeeth) {
                        openTeeth = in[0];
                        openFrame = k;
                    }
                } else if (phone.matches("b|m|p")) {
                    int[] in = RenderCommandTest.interior(frame(frames, k), box);
                    closed.add(new int[] {k, in[0], in[1]});
                }
            }
            report.append(name)
                    .append(": open frame ")
                    .append(openFrame)
                    .append(" teeth ")
                    .append(openTeeth);
            for (int[] c : closed) {
                report.append(", b/m/p frame ").append(c[0]).append(" teeth ").append(c[1]);
            }
            report.append("; ");
            assertTrue(openTeeth > 20, "open vowels show teeth: " + report);
            assertTrue(closed.size() >= 2, "b/m/p in the sample: " + report);
            for (int[] c : closed) {
                assertTrue(c[1] * 5 < openTeeth, "no teeth at b/m/p: " + report);
            }
        }
    }

    private static BufferedImage frame(Path frames, int k) throws Exception {
        return ImageIO.read(
                frames.resolve(String.format(Locale.ROOT, "frame-%05d.png", k)).toFile());
    }

    /**
     * {@code timeline --model} on the ARKit avatar writes weights named by its own blend shapes
     * (jawOpen, mouthFunnel, ...); blended onto the avatar they open its mouth where the default
     * head's timeline opens the default head's and keep it shut on b, m, p. At f and v the lips are
     * neither open nor shut: the default head's lower lip rises behind the upper lip onto the
     * incisors' edge (docs/animation.md, "Lip contacts under emotion"), so its signed {@code
     * mouth.open} there is a depth with the lower lip above the upper (about -0.39 MNS0), not an
     * opening; those frames are checked for the lower lip going in towards the teeth instead, and
     * the openings are compared on the other frames.
     */
    @Test
    void arkitTimelineWeightsReproduceTheMouthOpenings() throws Exception {
        CliProcess t =
                CliProcess.run(
                        dir,
                        "timeline",
                        SAMPLE.toString(),
                        "--model",
                        fixtures.resolve("arkit.glb").toString(),
                        "-q",
                        "--fps",
                        "" + FPS,
                        "-o",
                        "arkit.json");
        assertEquals(0, t.exitCode, t.stderr);
        JsonNode tl = new ObjectMapper().readTree(dir.resolve("arkit.json").toFile());
        assertEquals("oculus15", tl.path("visemeSet").asText());
        MorphMesh m = read("arkit", new ArrayList<>());
        JsonNode w0 = tl.path("frames").get(0).path("weights");
        List<String> keys = new ArrayList<>();
        for (Iterator<String> it = w0.fieldNames(); it.hasNext(); ) {
            keys.add(it.next());
        }
        List<String> names = new ArrayList<>();
        for (MorphTarget x : m.targets()) {
            names.add(x.name());
        }
        assertEquals(names, keys, "frames keyed by the avatar's own targets");
        assertTrue(keys.contains("jawOpen") && keys.contains("mouthFunnel"), keys.toString());
        // The avatar's lip points: the default head's feature points, found by position.
        int[] onAvatar = nearest(head, m, 1e-6, true);
        int[] lips = new int[4];
        String[] ids = {"2.2", "2.3", "8.3", "8.4"};
        for (int i = 0; i < 4; i++) {
            lips[i] = onAvatar[head.featurePoints().get(ids[i]).vertex()];
        }
        JsonNode frames = tl.path("frames");
        JsonNode ref = defaultTimeline.path("frames");
        assertEquals(ref.size(), frames.size());
        double mns = mouthGap(m, lips, null);
        double[] open = new double[frames.size()];
        double[] refOpen = new double[frames.size()];
        for (int k = 0; k < frames.size(); k++) {
            open[k] = mouthGap(m, lips, frames.get(k).path("weights")) - mns;
            refOpen[k] = ref.get(k).path("mouth").path("open").asDouble();
        }
        double max = Arrays.stream(open).max().orElse(0);
        assertTrue(max > 0, "the ARKit weights open the mouth");
        List<Integer> labiodental = new ArrayList<>();
        for (JsonNode ph : defaultTimeline.path("phonemes")) {
            if (ph.path("phone").asText().matches("f|v")) {
                for (int k = 0; k < frames.size(); k++) {
                    double at = (double) k / FPS;
                    if (at >= ph.path("start").asDouble() && at < ph.path("end").asDouble()) {
                        labiodental.add(k);
                    }
                }
            }
        }
        assertTrue(labiodental.size() >= 2, "f and v in the sample: " + labiodental);
        int lowerLip = head.featurePoints().get("2.3").vertex();
        double[] openRest = new double[frames.size() - labiodental.size()];
        double[] refRest = new double[openRest.length];
        for (int k = 0, i = 0; k < frames.size(); k++) {
            if (labiodental.contains(k)) {
                // Going in: the lower lip's backward travel, at least half the default head's own.
                double avatar = -delta(m, lips[1], frames.get(k).path("weights"))[2];
                double own = -delta(head, lowerLip, ref.get(k).path("weights"))[2];
                assertTrue(
                        own > 0 && avatar >= 0.5 * own,
                        String.format(
                                Locale.ROOT,
                                "f/v frame %d: the lower lip goes in %.2f mm (the default head's"
                                        + " %.2f mm)",
                                k,
                                1000 * avatar,
                                1000 * own));
            } else {
                openRest[i] = open[k];
                refRest[i++] = refOpen[k];
            }
        }
        double corr = correlation(openRest, refRest);
        assertTrue(corr > 0.7, "openings follow the default head's: correlation " + corr);
        for (JsonNode ph : defaultTimeline.path("phonemes")) {
            if (ph.path("phone").asText().matches("b|m|p")) {
                int k =
                        (int)
                                Math.round(
                                        0.5
                                                * (ph.path("start").asDouble()
                                                        + ph.path("end").asDouble())
                                                * FPS);
                assertTrue(
                        open[k] < 0.15 * max,
                        "lips shut at b/m/p frame " + k + ": " + open[k] + " of " + max);
            }
        }
    }

    /** Inner-lip distance (2.2 to 2.3) of the avatar blended with the frame's weights. */
    private static double mouthGap(MorphMesh m, int[] lips, JsonNode weights) {
        float[] p = m.base().positionsView();
        double[][] at = new double[2][3];
        for (int i = 0; i < 2; i++) {
            double[] d = weights == null ? new double[3] : delta(m, lips[i], weights);
            for (int k = 0; k < 3; k++) {
                at[i][k] = p[3 * lips[i] + k] + d[k];
            }
        }
        return Math.sqrt(
                Math.pow(at[0][0] - at[1][0], 2)
                        + Math.pow(at[0][1] - at[1][1], 2)
                        + Math.pow(at[0][2] - at[1][2], 2));
    }

    /** How far a vertex moves from its neutral place under a frame's weights (x, y, z). */
    private static double[] delta(MorphMesh m, int vertex, JsonNode weights) {
        double[] d = new double[3];
        for (MorphTarget t : m.targets()) {
            double w = weights.path(t.name()).asDouble();
            int idx = Arrays.binarySearch(t.verticesView(), vertex);
            if (w != 0 && idx >= 0) {
                for (int k = 0; k < 3; k++) {
                    d[k] += w * t.positionDeltasView()[3 * idx + k];
                }
            }
        }
        return d;
    }

    private static double correlation(double[] a, double[] b) {
        double ma = Arrays.stream(a).average().orElse(0), mb = Arrays.stream(b).average().orElse(0);
        double sab = 0, saa = 0, sbb = 0;
        for (int i = 0; i < a.length; i++) {
            sab += (a[i] - ma) * (b[i] - mb);
            saa += (a[i] - ma) * (a[i] - ma);
            sbb += (b[i] - mb) * (b[i] - mb);
        }
        return sab / Math.sqrt(saa * sbb);
    }

    /**
     * Framing follows HeadBounds: the head joint on skinned avatars, the face targets otherwise.
     */
    @Test
    void framingSourceFollowsTheRig() throws Exception {
        assertEquals(
                HeadBounds.Source.HEAD_JOINT,
                HeadBounds.source(read("oculus-c", new ArrayList<>())));
        assertEquals(
                HeadBounds.Source.HEAD_JOINT, HeadBounds.source(read("vrm1", new ArrayList<>())));
        assertEquals(
                HeadBounds.Source.FACE_TARGETS,
                HeadBounds.source(read("arkit-q", new ArrayList<>())));
    }

    /**
     * A corrupt meshopt stream inside a real file: one line naming the buffer view's extension and
     * the byte of the stream, and random byte changes in the compressed data only ever give such a
     * line (or a model: the format has no checksum), never another exception.
     */
    @Test
    void corruptMeshoptStreamsInAFileAreOneLine() throws Exception {
        byte[] glb = java.nio.file.Files.readAllBytes(fixtures.resolve("ours-c.glb"));
        java.nio.ByteBuffer bb =
                java.nio.ByteBuffer.wrap(glb).order(java.nio.ByteOrder.LITTLE_ENDIAN);
        int jsonLength = bb.getInt(12);
        int binStart = 20 + jsonLength + 8;
        JsonNode json = new ObjectMapper().readTree(Arrays.copyOfRange(glb, 20, 20 + jsonLength));
        int view = -1;
        int offset = 0;
        JsonNode views = json.path("bufferViews");
        for (int i = 0; i < views.size() && view < 0; i++) {
            JsonNode ext = views.get(i).path("extensions").path("EXT_meshopt_compression");
            if (ext.path("mode").asText().equals("ATTRIBUTES")) {
                view = i;
                offset = ext.path("byteOffset").asInt();
            }
        }
        assertTrue(view >= 0);
        byte[] bad = glb.clone();
        bad[binStart + offset] = 0x42; // the header byte
        String line = readError(bad);
        assertEquals(
                "ours-c.glb: /bufferViews/"
                        + view
                        + "/extensions/EXT_meshopt_compression: byte 0 of the compressed stream:"
                        + " header 0x42, expected 0xa0 (attributes)",
                line);
        java.util.Random r = new java.util.Random(11);
        int errors = 0;
        for (int i = 0; i < 150; i++) {
            byte[] f = glb.clone();
            for (int k = 0; k < 1 + r.nextInt(4); k++) {
                f[binStart + r.nextInt(glb.length - binStart)] ^= (byte) (1 << r.nextInt(8));
            }
            if (readError(f) != null) {
                errors++;
            }
        }
        assertTrue(errors > 0, "some changes are detected");
    }

    /** The one-line error of reading a GLB, or null if it read (no textures decoded). */
    private static String readError(byte[] glb) {
        try {
            org.mobiface.export.gltf.GltfReader.read(
                    glb, "ours-c.glb", null, null, new ArrayList<>());
            return null;
        } catch (org.mobiface.core.InvalidInputException e) {
            assertEquals(1, e.getMessage().split("\n").length, e.getMessage());
            return e.getMessage();
        } catch (Exception e) {
            throw new AssertionError("threw " + e, e);
        }
    }
}
