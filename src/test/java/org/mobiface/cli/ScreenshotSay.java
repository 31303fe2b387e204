package org.mobiface.cli;

import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Toolkit;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import javax.imageio.ImageIO;

/**
 * {@code mobiface say} (the real command, the real default head) as a main class for a child JVM
 * that captures the whole screen with java.awt.Robot into {@code -Dmobiface.screenshot=FILE} once
 * the window says its first frame is shown ("mobiface: say: first frame shown" on stderr). No
 * sleeping from JVM start: on a loaded machine the window may take seconds to come up.
 */
public final class ScreenshotSay {
    static final String SHOWN = "mobiface: say: first frame shown";

    private ScreenshotSay() {}

    public static void main(String[] args) {
        File shot = new File(System.getProperty("mobiface.screenshot"));
        PrintStream real = System.err;
        System.setErr(
                new PrintStream(
                        new Watch(real, () -> capture(shot)), true, StandardCharsets.UTF_8));
        String[] say = new String[args.length + 1];
        say[0] = "say";
        System.arraycopy(args, 0, say, 1, args.length);
        System.exit(Main.run(say));
    }

    private static void capture(File file) {
        try {
            Rectangle screen = new Rectangle(Toolkit.getDefaultToolkit().getScreenSize());
            BufferedImage img = new Robot().createScreenCapture(screen);
            ImageIO.write(img, "png", file);
        } catch (Exception e) {
            System.out.println("screenshot failed: " + e);
        }
    }

    /** Passes stderr through; runs the capture (on its own thread) when the marker line passes. */
    private static final class Watch extends OutputStream {
        private final PrintStream out;
        private final Runnable onShown;
        private final ByteArrayOutputStream line = new ByteArrayOutputStream();
        private boolean seen;

        Watch(PrintStream out, Runnable onShown) {
            this.out = out;
            this.onShown = onShown;
        }

        @Override
        public synchronized void write(int b) {
            out.write(b);
            if (b != '\n') {
                line.write(b);
                return;
            }
            if (!seen && line.toString(StandardCharsets.UTF_8).contains(SHOWN)) {
                seen = true;
                Thread t = new Thread(onShown, "screenshot");
                t.start();
            }
            line.reset();
        }

        @Override
        public void flush() {
            out.flush();
        }
    }
}
