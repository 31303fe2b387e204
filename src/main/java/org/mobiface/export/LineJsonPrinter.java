package org.mobiface.export;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.PrettyPrinter;
import java.io.IOException;

/**
 * Prints JSON with the top-level keys on their own lines and each element of a top-level array on
 * one line of its own: readable, greppable and diffable, yet compact for long frame lists. The
 * separators inside a frame are written as single chars: {@code writeRaw(String)} copies the string
 * into a char buffer and encodes it char by char, and with three calls per weight that was the
 * timeline's largest cost after synthesis. Not thread-safe (one per generator).
 */
final class LineJsonPrinter implements PrettyPrinter {
    private int depth;

    @Override
    public void writeRootValueSeparator(JsonGenerator g) throws IOException {
        g.writeRaw('\n');
    }

    @Override
    public void writeStartObject(JsonGenerator g) throws IOException {
        g.writeRaw('{');
        depth++;
    }

    @Override
    public void beforeObjectEntries(JsonGenerator g) throws IOException {
        if (depth == 1) {
            g.writeRaw("\n  ");
        }
    }

    @Override
    public void writeObjectFieldValueSeparator(JsonGenerator g) throws IOException {
        if (depth == 1) {
            g.writeRaw(": ");
        } else {
            g.writeRaw(':');
        }
    }

    @Override
    public void writeObjectEntrySeparator(JsonGenerator g) throws IOException {
        if (depth == 1) {
            g.writeRaw(",\n  ");
        } else {
            g.writeRaw(',');
        }
    }

    @Override
    public void writeEndObject(JsonGenerator g, int entries) throws IOException {
        depth--;
        if (depth == 0) {
            g.writeRaw('\n');
        }
        g.writeRaw('}');
        if (depth == 0) {
            g.writeRaw('\n');
        }
    }

    @Override
    public void writeStartArray(JsonGenerator g) throws IOException {
        g.writeRaw('[');
        depth++;
    }

    @Override
    public void beforeArrayValues(JsonGenerator g) throws IOException {
        if (depth == 2) {
            g.writeRaw("\n    ");
        }
    }

    @Override
    public void writeArrayValueSeparator(JsonGenerator g) throws IOException {
        if (depth == 2) {
            g.writeRaw(",\n    ");
        } else {
            g.writeRaw(',');
        }
    }

    @Override
    public void writeEndArray(JsonGenerator g, int values) throws IOException {
        depth--;
        if (depth == 1 && values > 0) {
            g.writeRaw("\n  ");
        }
        g.writeRaw(']');
    }
}
