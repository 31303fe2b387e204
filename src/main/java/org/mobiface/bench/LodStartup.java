package org.mobiface.bench;

import java.awt.image.BufferedImage;
import java.io.DataInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Locale;
import org.mobiface.core.mesh.MorphMesh;
import org.mobiface.core.render.Framing;
import org.mobiface.emulator.gl.GlApi;
import org.mobiface.emulator.gl.OffscreenRenderer;
import org.mobiface.export.ModelFiles;

/**
 * The child process of {@code mobiface bench lod}: one level's start-up and frame rate, as the
 * paper measured them on the N95. Start-up is the time from the JVM's start (the runtime bean's
 * start time, so class loading and JIT count, as a MIDlet's launch would) to the first frame read
 * back: load the level's .mfm, open the ES 1.1 renderer with 16.16 fixed-point blending, draw the
 * script's first frame. Then every frame of the script is drawn as fast as the renderer goes (no
 * cap) and the rate printed.
 *
 * <p>Usage: {@code LodStartup MODEL.mfm WEIGHTS.bin WIDTH HEIGHT}; WEIGHTS.bin is big-endian: an
 * int frame count, an int target count, then the model weights of each frame as floats. Prints one
 * line {@code startupMillis=... fps=... frames=... triangles=...}.
 */
public final class LodStartup {
    private LodStartup() {}

    public static void main(String[] args) throws IOException {
        OffscreenRenderer.prepare(); // as the commands that render do: the probe beside the loading
        MorphMesh model = ModelFiles.read(Paths.get(args[0]), new ArrayList<>());
        float[][] frames = readWeights(Paths.get(args[1]));
        int width = Integer.parseInt(args[2]);
        int height = Integer.parseInt(args[3]);
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_ARGB);
        try (OffscreenRenderer r =
                OffscreenRenderer.open(model, GlApi.ES1, width, height, 0, true, Framing.FACE)) {
            r.render(frames[0], image);
            long startup =
                    System.currentTimeMillis()
                            - ManagementFactory.getRuntimeMXBean().getStartTime();
            long t0 = System.nanoTime();
            for (float[] w : frames) {
                r.render(w, image);
            }
            double seconds = (System.nanoTime() - t0) / 1e9;
            System.out.println(
                    String.format(
                            Locale.ROOT,
                            "startupMillis=%d fps=%.2f frames=%d triangles=%d",
                            startup,
                            frames.length / seconds,
                            frames.length,
                            model.base().triangleCount()));
        }
    }

    static float[][] readWeights(Path file) throws IOException {
        try (InputStream in = Files.newInputStream(file);
                DataInputStream d = new DataInputStream(new java.io.BufferedInputStream(in))) {
            int n = d.readInt();
            int targets = d.readInt();
            if (n < 1 || n > 100_000 || targets < 0 || targets > 1024) {
                throw new IOException(file + ": bad weights header");
            }
            float[][] w = new float[n][targets];
            for (float[] f : w) {
                for (int t = 0; t < targets; t++) {
                    f[t] = d.readFloat();
                }
            }
            return w;
        }
    }
}
