package org.mobiface.bench;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.anim.Performance;
import org.mobiface.core.script.Script;
import org.mobiface.core.speech.Synthesizer;
import org.mobiface.core.speech.Utterance;
import org.mobiface.core.viseme.VisemeSets;
import org.mobiface.export.TimelineWriter;

/**
 * {@code mobiface bench pipeline}'s procedure: synthesis time (the voice's allocation, the first
 * speak, the median of warm speaks), the time the rest of the pipeline adds (visemes, animation,
 * every frame's weights at 30 fps, the JSON) measured after each speak, so it is a ratio to the
 * synthesis of the same run, and the whole-process time of {@code mobiface timeline}.
 */
public final class PipelineMeasure {
    /** What one run measured, in seconds. */
    public static final class Result {
        public final double allocate;
        public final double coldSynthesis;
        public final double coldRest;
        public final double[] warmSynthesis;
        public final double[] warmRest;
        public final double audioSeconds;

        Result(
                double allocate,
                double coldSynthesis,
                double coldRest,
                double[] warmSynthesis,
                double[] warmRest,
                double audioSeconds) {
            this.allocate = allocate;
            this.coldSynthesis = coldSynthesis;
            this.coldRest = coldRest;
            this.warmSynthesis = warmSynthesis;
            this.warmRest = warmRest;
            this.audioSeconds = audioSeconds;
        }
    }

    private PipelineMeasure() {}

    /**
     * Allocates the synthesizer, speaks the script once cold and {@code runs} times warm, and
     * deallocates it.
     */
    public static Result measure(Synthesizer synth, Script script, int runs) throws IOException {
        long t0 = System.nanoTime();
        synth.allocate();
        double allocate = (System.nanoTime() - t0) / 1e9;
        t0 = System.nanoTime();
        Utterance cold = synth.speak(script, null);
        double coldSynth = (System.nanoTime() - t0) / 1e9;
        double coldRest = restOfPipeline(cold);
        double[] warmSynth = new double[runs];
        double[] warmRest = new double[runs];
        Utterance u = cold;
        for (int i = 0; i < runs; i++) {
            t0 = System.nanoTime();
            u = synth.speak(script, null);
            warmSynth[i] = (System.nanoTime() - t0) / 1e9;
            warmRest[i] = restOfPipeline(u);
        }
        synth.deallocate();
        return new Result(allocate, coldSynth, coldRest, warmSynth, warmRest, u.durationSeconds());
    }

    /** Viseme mapping, animation build, every frame's weights at 30 fps, the JSON. */
    static double restOfPipeline(Utterance u) throws IOException {
        long t0 = System.nanoTime();
        Performance p =
                Performance.of(
                        u, VisemeSets.builtin(VisemeSets.DEFAULT), AnimationOptions.defaults());
        new TimelineWriter(p, 30, null).writeJson(OutputStream.nullOutputStream(), "kevin16");
        return (System.nanoTime() - t0) / 1e9;
    }

    /**
     * Seconds of each of {@code runs} runs of {@code java -jar jar timeline sample -q -o
     * /dev/null}.
     */
    public static double[] processRuns(Path jar, Path sample, int runs)
            throws IOException, InterruptedException {
        double[] times = new double[runs];
        for (int i = 0; i < runs; i++) {
            List<String> cmd =
                    new ArrayList<>(
                            Arrays.asList(
                                    Paths.get(System.getProperty("java.home"), "bin", "java")
                                            .toString(),
                                    "-jar",
                                    jar.toString(),
                                    "timeline",
                                    sample.toString(),
                                    "-q",
                                    "-o",
                                    "/dev/null"));
            times[i] = StartupMeasure.seconds(cmd);
        }
        return times;
    }

    /** The median (the mean of the middle two for an even count). */
    public static double median(double[] xs) {
        double[] s = xs.clone();
        Arrays.sort(s);
        int n = s.length;
        return n % 2 == 1 ? s[n / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
    }
}
