package org.mobiface.export.rhubarb;

import java.util.ArrayList;
import java.util.List;
import org.mobiface.core.speech.TimedLabel;

/**
 * A mouth animation as Rhubarb Lip Sync holds it before export: contiguous cues on a clock of whole
 * centiseconds, from 0 to the duration, each a {@link MouthShape} of one {@link ShapeSet}, no two
 * neighbours alike (Rhubarb's {@code JoiningContinuousTimeline<Shape>}).
 *
 * <p>Times come from the audio sample clock truncated to centiseconds, as Rhubarb's documentation
 * says of its own output ("truncated to a multiple of 0.01s"): a boundary at sample {@code s} of a
 * {@code r} Hz recording lies at {@code floor(100 s / r)} cs. Cues shorter than that resolution
 * vanish, a gap between cues is idle (X, or what the set has for it), and a cue's shape is first
 * converted to the set, so two cues that become the same shape join.
 *
 * <p>Immutable and thread-safe. The writers ({@link RhubarbWriter}) take this, so the timeline
 * command and any other producer of cues (e.g. an analyser of recordings) write identical files.
 */
public final class MouthCues {
    private final int[] starts;
    private final int[] ends;
    private final MouthShape[] shapes;
    private final int duration;
    private final ShapeSet shapeSet;

    private MouthCues(
            int[] starts, int[] ends, MouthShape[] shapes, int duration, ShapeSet shapeSet) {
        this.starts = starts;
        this.ends = ends;
        this.shapes = shapes;
        this.duration = duration;
        this.shapeSet = shapeSet;
    }

    /**
     * Builds the cues from labelled intervals on the sample clock.
     *
     * @param cues in time order, each labelled with a Rhubarb shape letter (A-H or X); see {@link
     *     RhubarbShapes} to get such labels from another viseme set
     * @param sampleRate of the sample clock, Hz
     * @param length of the recording, samples
     * @param shapeSet the shapes the file may use
     * @throws IllegalArgumentException if a label is not a Rhubarb shape or cues overlap
     */
    public static MouthCues of(
            List<TimedLabel> cues, int sampleRate, long length, ShapeSet shapeSet) {
        if (sampleRate <= 0 || length < 0) {
            throw new IllegalArgumentException(
                    "bad clock: " + length + " samples at " + sampleRate);
        }
        int duration = centiseconds(length, sampleRate);
        MouthShape idle = shapeSet.convert(MouthShape.X);
        List<int[]> spans = new ArrayList<>();
        List<MouthShape> values = new ArrayList<>();
        int at = 0;
        for (TimedLabel c : cues) {
            MouthShape shape = MouthShape.ofLabel(c.label());
            if (shape == null) {
                throw new IllegalArgumentException(
                        "'" + c.label() + "' is not a Rhubarb mouth shape (A-H or X)");
            }
            int start = Math.min(centiseconds(c.start(), sampleRate), duration);
            int end = Math.min(centiseconds(c.end(), sampleRate), duration);
            if (start < at) {
                throw new IllegalArgumentException("cue " + c + " overlaps the one before");
            }
            if (start > at) {
                append(spans, values, at, start, idle);
            }
            append(spans, values, start, end, shapeSet.convert(shape));
            at = Math.max(at, end);
        }
        append(spans, values, at, duration, idle);
        int n = values.size();
        int[] s = new int[n];
        int[] e = new int[n];
        for (int i = 0; i < n; i++) {
            s[i] = spans.get(i)[0];
            e[i] = spans.get(i)[1];
        }
        return new MouthCues(s, e, values.toArray(new MouthShape[0]), duration, shapeSet);
    }

    private static void append(
            List<int[]> spans, List<MouthShape> values, int start, int end, MouthShape shape) {
        if (end <= start) {
            return;
        }
        int last = values.size() - 1;
        if (last >= 0 && values.get(last) == shape) {
            spans.get(last)[1] = end;
        } else {
            spans.add(new int[] {start, end});
            values.add(shape);
        }
    }

    /** Samples to whole centiseconds, truncated. */
    static int centiseconds(long samples, int sampleRate) {
        return (int) (samples * 100 / sampleRate);
    }

    /** Number of cues (0 only when the duration is under 10 ms). */
    public int size() {
        return shapes.length;
    }

    /** Start of cue {@code i}, centiseconds. */
    public int start(int i) {
        return starts[i];
    }

    /** End of cue {@code i} (the next cue's start), centiseconds. */
    public int end(int i) {
        return ends[i];
    }

    public MouthShape shape(int i) {
        return shapes[i];
    }

    /** Length of the recording, centiseconds, truncated. */
    public int duration() {
        return duration;
    }

    public ShapeSet shapeSet() {
        return shapeSet;
    }
}
