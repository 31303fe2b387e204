package org.mobiface.core.script;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Objects;

/**
 * A parsed script: what to say, with which emotion, where to pause and where the marks are, in
 * reading order. Produced by {@link ScriptParser}; consumed by a {@code Synthesizer}.
 *
 * <p>Immutable and thread-safe.
 */
public final class Script {
    private final String sourceName;
    private final List<ScriptItem> items;

    /** The decoded source, for telling where a character of a text item came from; or null. */
    private final SourceText source;

    /** Whether {@link #source} is markup (tags and entities) rather than plain text. */
    private final boolean markup;

    public Script(String sourceName, List<? extends ScriptItem> items) {
        this(sourceName, items, null, false);
    }

    Script(String sourceName, List<? extends ScriptItem> items, SourceText source, boolean markup) {
        this.sourceName = Objects.requireNonNull(sourceName, "sourceName");
        this.items = Collections.unmodifiableList(new ArrayList<ScriptItem>(items));
        this.source = source;
        this.markup = markup;
    }

    /**
     * A script of some of this script's items (a run spoken by one voice), keeping the source so
     * that {@link #position} still finds their characters.
     */
    public Script withItems(List<? extends ScriptItem> subset) {
        return new Script(sourceName, subset, source, markup);
    }

    /**
     * Where character {@code index} of {@code text} (an item of this script) is in the source, as
     * {@code {line, column}} (1-based, columns in UTF-16 characters like every other position), for
     * messages that name one character. Walks the source from the item's first character, skipping
     * what the parser dropped (tags, comments, entity spelling, collapsed whitespace); when the
     * item was not parsed from a source, or the walk loses step, it answers the item's own
     * position.
     */
    public int[] position(ScriptText text, int index) {
        int[] start = {text.line(), text.column()};
        if (source == null || text.sourceOffset() < 0 || index <= 0) {
            return start;
        }
        int at =
                SourceWalk.offsetOf(source.text(), markup, text.sourceOffset(), text.text(), index);
        return at < 0 ? start : new int[] {source.line(at), source.column(at)};
    }

    /** A neutral script of plain words. */
    public static Script ofText(String sourceName, String text) {
        List<ScriptItem> items = new ArrayList<>();
        items.add(new ScriptText(text, Emotion.NEUTRAL, 1.0, 1, 1));
        return new Script(sourceName, items);
    }

    /** The file or stream name the script came from, e.g. {@code paper.xml} or {@code <text>}. */
    public String sourceName() {
        return sourceName;
    }

    /** The items in reading order, unmodifiable. */
    public List<ScriptItem> items() {
        return items;
    }

    /** All spoken text joined by single spaces (for logs and tests). */
    public String spokenText() {
        StringBuilder sb = new StringBuilder();
        for (ScriptItem item : items) {
            if (item instanceof ScriptText t) {
                if (sb.length() > 0) {
                    sb.append(' ');
                }
                sb.append(t.text());
            }
        }
        return sb.toString();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Script s && s.items.equals(items);
    }

    @Override
    public int hashCode() {
        return items.hashCode();
    }

    @Override
    public String toString() {
        return sourceName + items;
    }
}
