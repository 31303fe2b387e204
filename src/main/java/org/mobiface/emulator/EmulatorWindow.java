package org.mobiface.emulator;

import java.awt.Canvas;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.Frame;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.GraphicsEnvironment;
import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.awt.image.BufferedImage;
import java.util.function.IntConsumer;

/**
 * The emulator's window: the phone skin with the device screen inside it. The render thread renders
 * offscreen into the device's framebuffer, exactly as {@code render} does, and hands each frame
 * here; the window only shows pixels, so what you see is what a video would show. Keys go to a
 * handler as AWT key codes.
 *
 * <p>{@link #show} may be called from any thread; painting happens on the AWT thread.
 */
public final class EmulatorWindow {
    private final Frame frame;
    private final ScreenCanvas canvas;
    private final Skin skin;
    private final int screenW;
    private final int screenH;
    private volatile BufferedImage current;
    private volatile String hud;

    /** True when a window can be opened here (a display exists and AWT is not headless). */
    public static boolean displayAvailable() {
        if (GraphicsEnvironment.isHeadless()) {
            return false;
        }
        String display = System.getenv("DISPLAY");
        String wayland = System.getenv("WAYLAND_DISPLAY");
        String os = System.getProperty("os.name", "").toLowerCase(java.util.Locale.ROOT);
        boolean x11 = !(os.contains("win") || os.contains("mac"));
        return !x11 || (display != null && !display.isEmpty()) || wayland != null;
    }

    private volatile Runnable firstFrameShown;

    public EmulatorWindow(String title, Skin skin, int screenW, int screenH, IntConsumer keys) {
        this.skin = skin;
        this.screenW = screenW;
        this.screenH = screenH;
        this.frame = new Frame(title);
        this.canvas = new ScreenCanvas();
        int w = skin == null ? screenW : Math.max(skin.width(), skin.screenX() * 2 + screenW);
        int h = skin == null ? screenH : Math.max(skin.height(), skin.screenY() + screenH + 40);
        canvas.setPreferredSize(new Dimension(w, h));
        frame.add(canvas);
        frame.setResizable(false);
        frame.pack();
        frame.setLocationRelativeTo(null);
        KeyAdapter forward =
                new KeyAdapter() {
                    @Override
                    public void keyPressed(KeyEvent e) {
                        keys.accept(e.getKeyCode());
                    }
                };
        canvas.addKeyListener(forward);
        frame.addKeyListener(forward);
        frame.addWindowListener(
                new WindowAdapter() {
                    @Override
                    public void windowClosing(WindowEvent e) {
                        keys.accept(KeyEvent.VK_ESCAPE);
                    }
                });
    }

    public void open() {
        frame.setVisible(true);
        canvas.requestFocus();
    }

    /** Shows a frame of the device screen (the image is not copied: do not reuse it). */
    public void show(BufferedImage screen) {
        current = screen;
        canvas.repaint();
    }

    /** Text drawn over the top of the screen, or null for none. */
    public void setHud(String text) {
        hud = text;
        canvas.repaint();
    }

    public void close() {
        frame.dispose();
    }

    /**
     * Runs {@code r} once, on the AWT thread, right after the first device frame has been painted
     * into the window (not the black screen before it). Set before {@link #open()}.
     */
    public void whenFirstFrameShown(Runnable r) {
        firstFrameShown = r;
    }

    private final class ScreenCanvas extends Canvas {
        private static final long serialVersionUID = 1L;
        private transient BufferedImage back;

        @Override
        public void update(Graphics g) {
            paint(g); // no clearing: the whole area is redrawn
        }

        @Override
        public void paint(Graphics g) {
            int w = getWidth();
            int h = getHeight();
            if (back == null || back.getWidth() != w || back.getHeight() != h) {
                back = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
            }
            Graphics2D b = back.createGraphics();
            b.setColor(new Color(0x20, 0x22, 0x26));
            b.fillRect(0, 0, w, h);
            int sx = 0;
            int sy = 0;
            if (skin != null) {
                int ox = (w - skin.width()) / 2;
                b.translate(ox, 0);
                skin.paint(b, screenW, screenH);
                b.translate(-ox, 0);
                sx = ox + skin.screenX();
                sy = skin.screenY();
            }
            BufferedImage img = current;
            if (img != null) {
                b.drawImage(img, sx, sy, screenW, screenH, null);
            } else {
                b.setColor(Color.BLACK);
                b.fillRect(sx, sy, screenW, screenH);
            }
            String text = hud;
            if (text != null) {
                b.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 11));
                String[] lines = text.split("\n");
                b.setColor(new Color(0, 0, 0, 150));
                b.fillRect(sx, sy, screenW, 14 * lines.length + 4);
                b.setColor(new Color(0x9c, 0xff, 0x9c));
                for (int i = 0; i < lines.length; i++) {
                    b.drawString(lines[i], sx + 4, sy + 13 + 14 * i);
                }
            }
            b.dispose();
            g.drawImage(back, 0, 0, null);
            Runnable once = firstFrameShown;
            if (img != null && once != null) {
                firstFrameShown = null;
                getToolkit().sync(); // on the screen, not only queued for it
                once.run();
            }
        }
    }
}
