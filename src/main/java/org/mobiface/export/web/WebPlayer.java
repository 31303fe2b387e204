package org.mobiface.export.web;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import org.mobiface.core.speech.Utterance;
import org.mobiface.export.AtomicFiles;
import org.mobiface.export.OutputPaths;
import org.mobiface.export.WavFiles;

/**
 * Writes the offline web player: a page, its script, the animated {@code .glb}, the speech {@code
 * .wav}, and the pinned three.js files the build copied from npm into the jar (under {@code
 * three/}, with three.js's licence). Nothing is loaded from elsewhere at run time; the folder works
 * from any static server ({@code mobiface serve}).
 *
 * <p>Each file is written atomically; files already in the folder that the player does not write
 * are left alone. Stateless, thread-safe.
 */
public final class WebPlayer {
    /**
     * three.js files the page loads, relative to the {@code three/} folder (npm package layout).
     */
    public static final List<String> THREE_FILES =
            Collections.unmodifiableList(
                    Arrays.asList(
                            "LICENSE",
                            "package.json",
                            "build/three.module.js",
                            "build/three.core.js",
                            "examples/jsm/loaders/GLTFLoader.js",
                            "examples/jsm/utils/BufferGeometryUtils.js",
                            "examples/jsm/utils/SkeletonUtils.js"));

    private WebPlayer() {}

    /**
     * @param page the page's file name, e.g. {@code index.html}
     * @param licence the model's licence line, or null
     */
    public static void write(
            Path dir,
            String page,
            String glbName,
            byte[] glb,
            String wavName,
            Utterance speech,
            String title,
            String licence)
            throws IOException {
        // The player's own folders: made here (only they, never a missing parent).
        OutputPaths.folder(dir);
        Path three = OutputPaths.folder(dir.resolve("three"));
        for (String f : THREE_FILES) {
            byte[] bytes = resource("three/" + f);
            Path file = three.resolve(f);
            Files.createDirectories(file.getParent()); // inside the player's own folder
            AtomicFiles.write(file, out -> out.write(bytes));
        }
        byte[] script = resource("player.js");
        AtomicFiles.write(dir.resolve("player.js"), out -> out.write(script));
        WavFiles.write(speech, dir.resolve(wavName));
        AtomicFiles.write(dir.resolve(glbName), out -> out.write(glb));
        String html =
                new String(resource("index.html"), StandardCharsets.UTF_8)
                        .replace("{{TITLE}}", escape(title))
                        .replace("{{GLB}}", escape(glbName))
                        .replace("{{WAV}}", escape(wavName))
                        .replace(
                                "{{LICENCE}}",
                                licence == null ? "" : "Model licence: " + escape(licence));
        byte[] htmlBytes = html.getBytes(StandardCharsets.UTF_8);
        AtomicFiles.write(dir.resolve(page), out -> out.write(htmlBytes));
    }

    private static byte[] resource(String name) throws IOException {
        try (InputStream in = WebPlayer.class.getResourceAsStream(name)) {
            if (in == null) {
                throw new IllegalStateException(
                        "the web player's "
                                + name
                                + " is not in the build (the build copies three.js from"
                                + " tools/web/node_modules: run mvn package with npm installed)");
            }
            return in.readAllBytes();
        }
    }

    /** HTML text and attribute escaping. */
    static String escape(String s) {
        return s.replace("&", "&amp;")
                .replace("<", "&lt;")
                .replace(">", "&gt;")
                .replace("\"", "&quot;")
                .replace("'", "&#39;");
    }
}
