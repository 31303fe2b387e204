package org.mobiface.export.rhubarb;

import java.util.Locale;
import org.mobiface.core.InvalidInputException;

/**
 * Writes {@link MouthCues} in Rhubarb Lip Sync's four output formats, byte for byte as Rhubarb's
 * exporters do (its {@code json-exporter.cpp}, {@code tsv-exporter.cpp}, {@code xml-exporter.cpp}
 * and {@code dat-exporter.cpp}; formats in Rhubarb's README, "Output formats"): times in seconds
 * with exactly two decimals, the JSON spacing of its hand-written exporter, the XML of Boost's
 * property-tree writer with two-space indent, and the Moho switch file's frame numbers.
 *
 * <p>Integrations parse these files by shape letters, so only A-H and X are ever written ({@link
 * MouthCues} holds nothing else). Stateless and thread-safe.
 */
public final class RhubarbWriter {
    /** Rhubarb's DAT frame-rate bounds (frames per second, inclusive). */
    public static final double MIN_DAT_FRAME_RATE = 24;

    public static final double MAX_DAT_FRAME_RATE = 100;

    private RhubarbWriter() {}

    /**
     * Rhubarb's JSON ({@code --exportFormat json}).
     *
     * @param soundFile the recording's absolute path, or "" when there is none
     */
    public static String json(MouthCues cues, String soundFile) {
        StringBuilder b = new StringBuilder();
        b.append("{\n");
        b.append("  \"metadata\": {\n");
        b.append("    \"soundFile\": \"").append(escapeJson(soundFile)).append("\",\n");
        b.append("    \"duration\": ").append(seconds(cues.duration())).append('\n');
        b.append("  },\n");
        b.append("  \"mouthCues\": [\n");
        if (cues.size() == 0) {
            // Rhubarb's dummyShapeIfEmpty: one zero-length closed mouth.
            cue(b, 0, 0, idle(cues));
        }
        for (int i = 0; i < cues.size(); i++) {
            if (i > 0) {
                b.append(",\n");
            }
            cue(b, cues.start(i), cues.end(i), cues.shape(i).name());
        }
        b.append('\n');
        b.append("  ]\n");
        b.append("}\n");
        return b.toString();
    }

    private static void cue(StringBuilder b, int start, int end, String value) {
        b.append("    { \"start\": ")
                .append(seconds(start))
                .append(", \"end\": ")
                .append(seconds(end))
                .append(", \"value\": \"")
                .append(value)
                .append("\" }");
    }

    /**
     * Rhubarb's TSV ({@code --exportFormat tsv}): {@code time<TAB>shape} per cue start, no header,
     * and a last row at the end of the recording with the closed mouth (X, or A without X).
     */
    public static String tsv(MouthCues cues) {
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < cues.size(); i++) {
            b.append(seconds(cues.start(i))).append('\t').append(cues.shape(i).name()).append('\n');
        }
        b.append(seconds(cues.duration())).append('\t').append(idle(cues)).append('\n');
        return b.toString();
    }

    /**
     * Rhubarb's XML ({@code --exportFormat xml}), as Boost's {@code write_xml} with two-space
     * indent prints it (an empty sound file is the empty element {@code <soundFile/>}).
     *
     * @param soundFile the recording's absolute path, or "" when there is none
     */
    public static String xml(MouthCues cues, String soundFile) {
        StringBuilder b = new StringBuilder();
        b.append("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n");
        b.append("<rhubarbResult>\n");
        b.append("  <metadata>\n");
        if (soundFile.isEmpty()) {
            b.append("    <soundFile/>\n");
        } else {
            b.append("    <soundFile>").append(escapeXml(soundFile)).append("</soundFile>\n");
        }
        b.append("    <duration>").append(seconds(cues.duration())).append("</duration>\n");
        b.append("  </metadata>\n");
        b.append("  <mouthCues>\n");
        if (cues.size() == 0) {
            xmlCue(b, 0, 0, idle(cues));
        }
        for (int i = 0; i < cues.size(); i++) {
            xmlCue(b, cues.start(i), cues.end(i), cues.shape(i).name());
        }
        b.append("  </mouthCues>\n");
        b.append("</rhubarbResult>\n");
        return b.toString();
    }

    private static void xmlCue(StringBuilder b, int start, int end, String value) {
        b.append("    <mouthCue start=\"")
                .append(seconds(start))
                .append("\" end=\"")
                .append(seconds(end))
                .append("\">")
                .append(value)
                .append("</mouthCue>\n");
    }

    /**
     * Rhubarb's Moho/OpenToonz switch file ({@code --exportFormat dat}): {@code MohoSwitch1}, then
     * {@code frame shape} where the shape changes, frames counted from 1 ({@code frame = 1 +
     * floor(fps × seconds)}), a cue that starts on the frame of the one before is skipped, and a
     * last row with the closed mouth on the frame of the end (one later if that frame is taken).
     *
     * @param frameRate frames per second, 24 to 100 as in Rhubarb
     * @param prestonBlair write MBP, etc, E, AI, O, U, FV, L, rest instead of the letters
     * @throws InvalidInputException (field {@code --dat-frame-rate}) outside 24-100 fps
     */
    public static String dat(MouthCues cues, double frameRate, boolean prestonBlair) {
        checkDatFrameRate(frameRate);
        StringBuilder b = new StringBuilder();
        b.append("MohoSwitch1\n");
        int last = 0;
        for (int i = 0; i < cues.size(); i++) {
            int frame = frameNumber(cues.start(i), frameRate);
            if (frame == last) {
                continue;
            }
            b.append(frame).append(' ').append(name(cues.shape(i), prestonBlair)).append('\n');
            last = frame;
        }
        int frame = frameNumber(cues.duration(), frameRate);
        if (frame == last) {
            frame++;
        }
        MouthShape closed = cues.shapeSet().convert(MouthShape.X);
        b.append(frame).append(' ').append(name(closed, prestonBlair)).append('\n');
        return b.toString();
    }

    /**
     * @throws InvalidInputException (field {@code --dat-frame-rate}) outside Rhubarb's 24-100 fps
     */
    public static void checkDatFrameRate(double frameRate) {
        if (!(frameRate >= MIN_DAT_FRAME_RATE && frameRate <= MAX_DAT_FRAME_RATE)) {
            throw InvalidInputException.inField(
                    "command line",
                    "--dat-frame-rate",
                    "frame rate must be between 24 and 100 fps, got " + frameRate);
        }
    }

    /** Rhubarb's {@code toFrameNumber}: 1 + (int) (fps × seconds), in double arithmetic. */
    static int frameNumber(int centiseconds, double frameRate) {
        return 1 + (int) (frameRate * (centiseconds / 100.0));
    }

    private static String name(MouthShape s, boolean prestonBlair) {
        return prestonBlair ? s.prestonBlairName() : s.name();
    }

    private static String idle(MouthCues cues) {
        return cues.shapeSet().convert(MouthShape.X).name();
    }

    /** Whole centiseconds as seconds with two decimals (Rhubarb's {@code "{0:.2f}"}). */
    static String seconds(int centiseconds) {
        return String.format(Locale.ROOT, "%d.%02d", centiseconds / 100, centiseconds % 100);
    }

    /**
     * Rhubarb's {@code escapeJsonString}: on UTF-16 units, quote, backslash and the named controls
     * get their short escapes; other controls and everything from U+0080 up become {@code \\uXXXX}
     * (lower-case hex), so the file is pure ASCII.
     */
    static String escapeJson(String s) {
        StringBuilder b = new StringBuilder(s.length() + 8);
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            switch (c) {
                case '"' -> b.append("\\\"");
                case '\\' -> b.append("\\\\");
                case '\b' -> b.append("\\b");
                case '\f' -> b.append("\\f");
                case '\n' -> b.append("\\n");
                case '\r' -> b.append("\\r");
                case '\t' -> b.append("\\t");
                default -> {
                    if (c < 0x20 || c >= 0x80) {
                        b.append(String.format(Locale.ROOT, "\\u%04x", (int) c));
                    } else {
                        b.append(c);
                    }
                }
            }
        }
        return b.toString();
    }

    /** The five XML entities Boost's writer encodes. */
    static String escapeXml(String s) {
        StringBuilder b = new StringBuilder(s.length() + 8);
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            switch (c) {
                case '<' -> b.append("&lt;");
                case '>' -> b.append("&gt;");
                case '&' -> b.append("&amp;");
                case '"' -> b.append("&quot;");
                case '\'' -> b.append("&apos;");
                default -> b.append(c);
            }
        }
        return b.toString();
    }
}
