package org.mobiface.export.rhubarb;

import java.io.PrintStream;
import java.util.Locale;

/**
 * Status events as Rhubarb Lip Sync's {@code --machineReadable} prints them on stderr: one JSON
 * object per line, {@code type} first ({@code start}, {@code progress}, {@code success}, {@code
 * failure}, {@code log}), the event's data, and a {@code log} property with a level and a message
 * for tools that only show text (Rhubarb's README, "Machine-readable status messages"). Progress is
 * printed only when its whole percent grows, as Rhubarb does. Each line is flushed at once.
 *
 * <p>Not thread-safe: one per run.
 */
public final class MachineReadableLog {
    private final PrintStream err;
    private int lastPercent = -1;

    public MachineReadableLog(PrintStream err) {
        this.err = err;
    }

    /** The run starts on an input file (a script, a recording). */
    public void start(String file) {
        line(
                "{ \"type\": \"start\", \"file\": \""
                        + RhubarbWriter.escapeJson(file)
                        + "\", "
                        + log("Info", "Application startup. Input file: \"" + file + "\".")
                        + " }");
    }

    /** Progress in [0, 1]. */
    public void progress(double value) {
        double v = Math.max(0, Math.min(1, value));
        int percent = (int) (v * 100);
        if (percent <= lastPercent) {
            return;
        }
        lastPercent = percent;
        line(
                String.format(Locale.ROOT, "{ \"type\": \"progress\", \"value\": %.2f, ", v)
                        + log("Trace", "Progress: " + percent + "%")
                        + " }");
    }

    /** An informational message of no structure. */
    public void info(String message) {
        line("{ \"type\": \"log\", " + log("Info", message) + " }");
    }

    public void success() {
        line("{ \"type\": \"success\", " + log("Info", "Application terminating normally.") + " }");
    }

    public void failure(String reason) {
        line(
                "{ \"type\": \"failure\", \"reason\": \""
                        + RhubarbWriter.escapeJson(reason)
                        + "\", "
                        + log("Fatal", "Application terminating with error: " + reason)
                        + " }");
    }

    private static String log(String level, String message) {
        return "\"log\": { \"level\": \""
                + level
                + "\", \"message\": \""
                + RhubarbWriter.escapeJson(message)
                + "\" }";
    }

    private void line(String json) {
        err.println(json);
        err.flush();
    }
}
