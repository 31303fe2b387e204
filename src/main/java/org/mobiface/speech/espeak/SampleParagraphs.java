package org.mobiface.speech.espeak;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * One paragraph per language, of similar spoken length ({@code paragraphs.txt} beside this class):
 * the text {@code mobiface bench languages} times and the test that collects the phones each
 * espeak-ng voice emits speaks. Thread-safe: read once, immutable.
 */
public final class SampleParagraphs {
    static final String RESOURCE = "paragraphs.txt";

    private SampleParagraphs() {}

    private static final class Holder {
        static final Map<String, String> BY_LANGUAGE = read();
    }

    /** Language tag to paragraph, in the file's order (English first). */
    public static Map<String, String> byLanguage() {
        return Holder.BY_LANGUAGE;
    }

    private static Map<String, String> read() {
        Map<String, String> out = new LinkedHashMap<>();
        try (InputStream in = SampleParagraphs.class.getResourceAsStream(RESOURCE)) {
            if (in == null) {
                throw new IllegalStateException("missing resource " + RESOURCE);
            }
            for (String line : new String(in.readAllBytes(), StandardCharsets.UTF_8).split("\n")) {
                int tab = line.indexOf('\t');
                if (line.startsWith("#") || tab < 0) {
                    continue;
                }
                out.put(line.substring(0, tab), line.substring(tab + 1).trim());
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + RESOURCE, e);
        }
        return Collections.unmodifiableMap(out);
    }
}
