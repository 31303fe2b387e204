package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.Isolated;

/**
 * {@code mobiface say} as a user runs it, in child JVMs: without a display (exit 2, one line), and
 * a real window under Xvfb (the suite runs under xvfb-run -a), one-shot and interactive.
 */
@Isolated
class SayCommandTest {
    private static final Pattern SUMMARY =
            Pattern.compile(
                    "mobiface: say: (\\d+) utterances?, (\\d+) bad lines?, (\\d+) frames drawn,"
                            + " (\\d+) dropped, ([0-9.]+) fps mean, (.+)");

    private static Matcher summary(CliProcess p) {
        List<String> lines = p.errLines();
        Matcher m = SUMMARY.matcher(lines.isEmpty() ? "" : lines.get(lines.size() - 1));
        assertTrue(m.matches(), "last stderr line is the summary:\n" + p.stderr);
        return m;
    }

    @Test
    void withoutADisplayItSaysSoInOneLineAndExits2() throws Exception {
        CliProcess p =
                CliProcess.runWindowed(
                        Main.class,
                        List.of(),
                        List.of("DISPLAY", "WAYLAND_DISPLAY"),
                        null,
                        "say",
                        "--text",
                        "Hello.");
        assertEquals(2, p.exitCode, p.stderr);
        assertEquals(1, p.errLines().size(), p.stderr);
        assertTrue(p.errLines().get(0).contains("mobiface render"), p.stderr);
    }

    @Test
    void badOptionsAreOneLineAndExit2BeforeAnyWindow() throws Exception {
        CliProcess p =
                CliProcess.runWindowed(
                        ProceduralSay.class,
                        List.of(),
                        List.of(),
                        null,
                        "--text",
                        "Hi.",
                        "--size",
                        "12x");
        assertEquals(2, p.exitCode, p.stderr);
        assertEquals(1, p.errLines().size(), p.stderr);
        assertTrue(p.stderr.contains("--size"), p.stderr);
    }

    @Test
    void speaksInAWindowAndExitsWhenDone(@TempDir Path dir) throws Exception {
        Path shot = dir.resolve("window.png");
        // The real command and the real default head; the screenshot is taken once the window
        // says its first frame is shown, however long that takes on a loaded machine.
        CliProcess p =
                CliProcess.runWindowed(
                        ScreenshotSay.class,
                        List.of("-Dmobiface.screenshot=" + shot),
                        List.of(),
                        null,
                        "--text",
                        "Hello. This sentence keeps the window up for the screenshot.",
                        "--exit-when-done",
                        "--gl-info");
        assertEquals(0, p.exitCode, p.stderr);
        assertTrue(p.stderr.contains(ScreenshotSay.SHOWN), p.stderr);
        assertTrue(java.nio.file.Files.isRegularFile(shot), "screenshot taken: " + p.out());
        Matcher m = summary(p);
        assertEquals("1", m.group(1));
        assertEquals("0", m.group(2));
        assertTrue(Long.parseLong(m.group(3)) > 0, "frames drawn");
        assertTrue(m.group(6).startsWith("es1 (GLES1"), m.group(6));
        assertTrue(m.group(6).endsWith("fixed blend"), m.group(6));
        assertTrue(p.stderr.contains("GL renderer: "), p.stderr);
        // The screen shows the phone: the skin's body colour beside the screen, and the device
        // framebuffer (not the window's own black) inside it.
        BufferedImage img = ImageIO.read(shot.toFile());
        int bodyPixels = 0;
        int screenPixels = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int rgb = img.getRGB(x, y) & 0xFFFFFF;
                int r = rgb >> 16;
                int g = (rgb >> 8) & 255;
                int b = rgb & 255;
                if (Math.abs(r - g) < 8 && Math.abs(g - b) < 10 && r > 0x2a && r < 0x50) {
                    bodyPixels++; // the grey phone body (#3a3a40 with its gradient)
                }
                if (b > r + 20 && b > 0x60) {
                    screenPixels++; // the renderers' blue-grey background
                }
            }
        }
        assertTrue(bodyPixels > 50_000, "phone body pixels: " + bodyPixels);
        assertTrue(screenPixels > 10_000, "device screen pixels: " + screenPixels);
    }

    @Test
    void interactiveSpeaksEachLineInOneProcessAndGoesOnAfterABadOne() throws Exception {
        byte[] stdin =
                "Hello.\n<speech><joy>never closed</speech>\n\n<speech><joy>Good bye.</joy></speech>\n"
                        .getBytes(StandardCharsets.UTF_8);
        CliProcess p =
                CliProcess.runWindowed(
                        Main.class,
                        List.of(),
                        List.of(),
                        stdin,
                        "say",
                        "--interactive",
                        "--device",
                        "generic-es2");
        assertEquals(0, p.exitCode, p.stderr);
        Matcher m = summary(p);
        assertEquals("2", m.group(1), p.stderr);
        assertEquals("1", m.group(2), p.stderr);
        assertTrue(Long.parseLong(m.group(3)) > 0);
        assertTrue(m.group(6).startsWith("es2 ("), m.group(6));
        assertTrue(m.group(6).endsWith("float blend"), m.group(6));
        long errors =
                p.errLines().stream().filter(l -> l.startsWith("mobiface: stdin line 2")).count();
        assertEquals(1, errors, p.stderr);
    }

    /**
     * Stopped by SIGTERM while speaking (as a supervisor or a window manager stops it), {@code say}
     * with the real default head leaves no GL resource to JOGL's shutdown: nothing but its own
     * lines reaches stderr (JOGL would print "EGLDisplayUtil: Open EGL Display Connections" for an
     * EGL display left open).
     */
    @Test
    void sigtermClosesEveryGlResourceAndPrintsOnlyItsOwnLines() throws Exception {
        CliProcess.Running say =
                CliProcess.startWindowed(
                        Main.class,
                        List.of(),
                        "say",
                        "--text",
                        "This sentence is long enough to be stopped while the head is speaking it.",
                        "--gl-info");
        assertTrue(say.awaitStderr("GL renderer: ", 180), "the window's GL came up");
        CliProcess p = say.terminate(120);
        assertEquals(143, p.exitCode, p.stderr); // 128 + SIGTERM
        for (String line : p.errLines()) {
            assertTrue(line.startsWith("mobiface: "), "not the program's own line: " + line);
        }
        assertTrue(!p.stderr.contains("EGLDisplayUtil"), p.stderr);
    }
}
