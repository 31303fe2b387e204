package org.mobiface.core.app;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Consumer;
import org.mobiface.core.InvalidInputException;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.script.Script;
import org.mobiface.core.script.ScriptParser;
import org.mobiface.core.speech.Synthesizer;
import org.mobiface.core.viseme.VisemeSet;

/**
 * The paper's interactive loop: "as the movements finish, the next text input is processed in the
 * same way". Each line of input (markup or plain text) is parsed, spoken and queued on the talking
 * head while the one before still plays; a bad line is reported in one line and the loop goes on;
 * at the end of input the head is told so ({@link TalkingHeadMidlet#endOfInput()}). The next line
 * is read only once at most {@link #LOOKAHEAD} performances wait behind the one playing, so input
 * that arrives faster than it is spoken (a pipe, a paste) waits unread in its source and the loop's
 * memory stays flat however long the session.
 *
 * <p>{@link #run()} blocks on the input: a host runs it on its own thread (the desktop reads stdin,
 * an Android app a text field's lines). {@link #badLines()} is thread-safe.
 */
public final class SpokenLines implements Runnable {
    /**
     * Performances spoken ahead of the one playing: one, so the next line is ready when the
     * movements finish and there is no gap between lines.
     */
    public static final int LOOKAHEAD = 1;

    private final InputStream in;
    private final int lineLimit;
    private final Synthesizer synth;
    private final VisemeSet set;
    private final AnimationOptions options;
    private final TalkingHeadMidlet head;
    private final Consumer<String> badLine;
    private final Consumer<Exception> failed;
    private final AtomicInteger bad = new AtomicInteger();

    /**
     * @param lineLimit longest line in bytes; longer lines are refused, not spoken
     * @param synth an allocated synthesizer, used only by this loop's thread while it runs
     * @param badLine told the one-line message of each bad line ({@code stdin line 3:1: ...})
     * @param failed told when reading fails ({@link IOException}) or the loop breaks
     */
    public SpokenLines(
            InputStream in,
            int lineLimit,
            Synthesizer synth,
            VisemeSet set,
            AnimationOptions options,
            TalkingHeadMidlet head,
            Consumer<String> badLine,
            Consumer<Exception> failed) {
        this.in = in;
        this.lineLimit = lineLimit;
        this.synth = synth;
        this.set = set;
        this.options = options;
        this.head = head;
        this.badLine = badLine;
        this.failed = failed;
    }

    /** Lines refused so far (bad markup, too long). */
    public int badLines() {
        return bad.get();
    }

    @Override
    public void run() {
        LineReader lines = new LineReader(in, lineLimit);
        try {
            for (byte[] line = nextLine(lines); line != null; line = nextLine(lines)) {
                String source = "stdin line " + lines.number();
                try {
                    if (lines.tooLong()) {
                        throw InvalidInputException.of(
                                source, "longer than " + lineLimit + " bytes; not spoken");
                    }
                    if (new String(line, StandardCharsets.UTF_8).trim().isEmpty()) {
                        continue;
                    }
                    Script s = ScriptParser.parse(source, line);
                    head.enqueue(Performance.of(synth.speak(s, null), set, options));
                } catch (InvalidInputException e) {
                    bad.incrementAndGet();
                    badLine.accept(e.getMessage());
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt(); // the host stops the loop: end of input
        } catch (IOException | RuntimeException e) {
            failed.accept(e);
        } finally {
            head.endOfInput();
        }
    }

    /** The next line once the head has room for it (see {@link #LOOKAHEAD}). */
    private byte[] nextLine(LineReader lines) throws IOException, InterruptedException {
        head.awaitQueueBelow(LOOKAHEAD);
        return lines.next();
    }

    /** Lines of at most a limit of bytes; the rest of a longer line is skipped. Not thread-safe. */
    static final class LineReader {
        private final InputStream in;
        private final int limit;
        private final byte[] buffer;
        private int number;
        private boolean tooLong;

        LineReader(InputStream in, int limit) {
            this.in = in;
            this.limit = limit;
            this.buffer = new byte[limit];
        }

        /** The next line without its end (\n or \r\n), or null at the end of input. */
        byte[] next() throws IOException {
            int n = 0;
            boolean any = false;
            tooLong = false;
            int b;
            while ((b = in.read()) >= 0) {
                any = true;
                if (b == '\n') {
                    break;
                }
                if (n < limit) {
                    buffer[n++] = (byte) b;
                } else {
                    tooLong = true;
                }
            }
            if (!any) {
                return null;
            }
            number++;
            if (n > 0 && buffer[n - 1] == '\r') {
                n--;
            }
            return java.util.Arrays.copyOf(buffer, n);
        }

        /** 1-based number of the line {@link #next()} returned last. */
        int number() {
            return number;
        }

        boolean tooLong() {
            return tooLong;
        }
    }
}
