package org.mobiface.android;

import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;
import org.junit.Test;

/**
 * The built APK, checked with the Android tools a developer would use: it is signed, its badging
 * names the package, the launchable activity, minSdk 26 and OpenGL ES 1.1, its dex holds the core
 * and the app, and it carries the handset level of the head with the speech data. Runs after the
 * package phase (the build's integration-test phase). Also measures size and method count.
 */
public class ApkTest {
    private static final Path APK = Paths.get(System.getProperty("mobiface.apk"));

    private static String run(String... command) throws IOException, InterruptedException {
        Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (InputStream in = p.getInputStream()) {
            in.transferTo(out);
        }
        String text = out.toString(StandardCharsets.UTF_8);
        assertEquals(String.join(" ", command) + ":\n" + text, 0, p.waitFor());
        return text;
    }

    @Test
    public void apksignerVerifies() throws Exception {
        String out = run("apksigner", "verify", "--verbose", APK.toString());
        assertTrue(out, out.startsWith("Verifies"));
        assertTrue(out, out.contains("Verified using v2 scheme (APK Signature Scheme v2): true"));
    }

    @Test
    public void badgingShowsPackageActivityMinSdkAndGles() throws Exception {
        String out = run("aapt", "dump", "badging", APK.toString());
        assertTrue(out, out.contains("package: name='org.mobiface.android'"));
        assertTrue(
                out,
                out.contains(
                        "launchable-activity: name='org.mobiface.android.TalkingHeadActivity'"));
        assertTrue(out, out.contains("sdkVersion:'26'"));
        assertTrue(out, out.contains("uses-gl-es: '0x10001'"));
    }

    @Test
    public void dexHoldsTheCoreAndTheAppAndTheApkTheAssets() throws Exception {
        Path dir = Files.createTempDirectory("mobiface-dex");
        List<String> classes = new ArrayList<>();
        int methods = 0;
        try (ZipFile zip = new ZipFile(APK.toFile())) {
            List<String> names = new ArrayList<>();
            zip.stream().forEach(e -> names.add(e.getName()));
            for (String n : names) {
                if (n.matches("classes\\d*\\.dex")) {
                    Path dex = dir.resolve(n);
                    try (InputStream in = zip.getInputStream(zip.getEntry(n))) {
                        Files.copy(in, dex);
                    }
                    String dump = run("dexdump", "-f", dex.toString());
                    Matcher m = Pattern.compile("method_ids_size\\s*:\\s*(\\d+)").matcher(dump);
                    assertTrue(m.find());
                    methods += Integer.parseInt(m.group(1));
                    Matcher c =
                            Pattern.compile("Class descriptor\\s*:\\s*'L([^;]+);'").matcher(dump);
                    while (c.find()) {
                        classes.add(c.group(1));
                    }
                }
            }
            for (String asset :
                    Arrays.asList(
                            "assets/lod/default-head-922.mfm",
                            "assets/profile/handset.properties",
                            "org/mobiface/core/viseme/facegen16.visemes",
                            "com/sun/speech/freetts/en/us/cmu_us_kal/cmu_us_kal16.bin",
                            "com/sun/speech/freetts/en/us/cmulex_compiled.bin")) {
                ZipEntry e = zip.getEntry(asset);
                assertTrue("the APK carries " + asset, e != null && e.getSize() > 0);
            }
        }
        for (String c :
                Arrays.asList(
                        "org/mobiface/core/mesh/FixedPointBlender",
                        "org/mobiface/core/format/BinaryModelFormat",
                        "org/mobiface/core/render/DrawList",
                        "org/mobiface/android/TalkingHeadActivity",
                        "org/mobiface/android/Es11FaceRenderer",
                        "javax/sound/sampled/AudioFormat",
                        "com/sun/speech/freetts/Voice")) {
            assertTrue("classes.dex has " + c, classes.contains(c));
        }
        long core = classes.stream().filter(c -> c.startsWith("org/mobiface/core/")).count();
        assertTrue("the core's classes: " + core, core > 100);
        assertTrue(
                "no desktop renderer or window in the APK",
                classes.stream().noneMatch(c -> c.startsWith("org/mobiface/emulator/gl/")));
        Measurements.write(
                "apk.properties",
                "apk.bytes="
                        + Files.size(APK)
                        + "\ndex.classes="
                        + classes.size()
                        + "\ndex.core.classes="
                        + core
                        + "\ndex.method.ids="
                        + methods
                        + "\n");
    }
}
