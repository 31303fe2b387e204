package org.mobiface.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.lang.management.ManagementFactory;
import java.nio.channels.Channels;
import java.nio.channels.Pipe;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.BooleanSupplier;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.mobiface.core.anim.AnimationOptions;
import org.mobiface.core.app.MidletHost;
import org.mobiface.core.app.RenderLoop;
import org.mobiface.core.app.RiggedScene;
import org.mobiface.core.app.SpokenLines;
import org.mobiface.core.app.TalkingHeadMidlet;
import org.mobiface.core.app.WallClock;
import org.mobiface.core.viseme.VisemeSet;
import org.mobiface.core.viseme.VisemeSets;
import org.mobiface.emulator.DeviceProfile;
import org.mobiface.emulator.gl.GlApi;
import org.mobiface.emulator.gl.OffscreenRenderer;
import org.mobiface.speech.freetts.FreeTTSSynthesizer;

/**
 * A long interactive session stays flat: 500 lines, one in ten of them bad, go through the core's
 * interactive loop ({@link SpokenLines} on its own thread, FreeTTS speaking each line) into the
 * talking head, which the host drives as {@code say} does (MidletHost, RiggedScene, RenderLoop) but
 * into an offscreen GL renderer of the default head at the nokia-n95 level, not a window.
 *
 * <p>The session runs on a virtual clock: each drawn frame moves time on by one frame period, so
 * half an hour of speech takes the time its frames take to draw. Everything else is real: the
 * synthesis, the parsing, the queue and its back-pressure, the blending and the GL draw.
 *
 * <p>Every good line is spoken and every bad one gets one error line; the heap after a full GC at
 * line 500 is within 10 % of the heap at line 100, and the live threads are the same.
 */
class LongInteractiveSessionTest {
    private static final int LINES = 500;
    private static final int FIRST_MEASURE = 100;

    /** Good lines: plain text and markup with every emotion, some overlapping. */
    private static final String[] GOOD = {
        "Hello there.",
        "<speech><joy>That is wonderful news.</joy></speech>",
        "<speech><sadness intensity=\"0.5\">I miss the sea.</sadness></speech>",
        "Bob's big map of five vivid fjords.",
        "<speech><anger>Stop that at once.</anger></speech>",
        "<speech><surprise>Really? <joy>Already!</joy></surprise></speech>",
        "<speech><fear intensity=\"0.7\">Did you hear that?</fear></speech>",
        "<speech><disgust>Not the soup again.</disgust></speech>",
        "One, two, three.",
    };

    /** Bad lines, each refused in one line: unknown emotion, unclosed, bad attribute, DTD. */
    private static final String[] BAD = {
        "<speech><boredom>Meh.</boredom></speech>",
        "<speech><joy>Unclosed</speech>",
        "<speech><joy intensity=\"2\">Too much.</joy></speech>",
        "<speech><joy>Crossed <anger>tags</joy></anger></speech>",
        "<!DOCTYPE x [<!ENTITY e SYSTEM \"file:///etc/passwd\">]><speech>&e;</speech>",
    };

    /** Frames after which a phase counts as stuck (far more than 500 short lines need). */
    private static final long MAX_FRAMES = 200_000;

    @Test
    @Timeout(value = 15, unit = TimeUnit.MINUTES)
    void fiveHundredLinesOneInTenBadStaySpokenAndFlat() throws Exception {
        DeviceProfile device = DeviceProfile.find("nokia-n95");
        List<String> warnings = new ArrayList<>();
        FaceModels.Levels levels = FaceModels.levels(null, device, null, warnings);
        VisemeSet set = VisemeSets.resolve(VisemeSets.DEFAULT);
        AnimationOptions options = AnimationOptions.builder().build();

        long period = 1_000_000_000L / device.fpsCap();
        AtomicLong virtual = new AtomicLong();
        TalkingHeadMidlet head =
                new TalkingHeadMidlet(set, options, u -> new WallClock(virtual::get), virtual::get);
        List<String> errors = Collections.synchronizedList(new ArrayList<>());
        List<Exception> failures = Collections.synchronizedList(new ArrayList<>());

        int good100 = 0;
        int bad100 = 0;
        int goodAll = 0;
        int badAll = 0;
        List<String> script = new ArrayList<>();
        for (int i = 1; i <= LINES; i++) {
            boolean bad = i % 10 == 0;
            script.add(bad ? BAD[(i / 10) % BAD.length] : GOOD[i % GOOD.length]);
            if (bad) {
                badAll++;
            } else {
                goodAll++;
            }
            if (i == FIRST_MEASURE) {
                good100 = goodAll;
                bad100 = badAll;
            }
        }

        // A pipe, as a shell gives stdin (java.nio's: a java.io piped stream breaks when the
        // thread that wrote last ends).
        Pipe pipe = Pipe.open();
        OutputStream feed = Channels.newOutputStream(pipe.sink());
        InputStream stdin = Channels.newInputStream(pipe.source());
        Host host = new Host(head, levels, device, period, virtual);
        try (FreeTTSSynthesizer synth = new FreeTTSSynthesizer(FreeTTSSynthesizer.DEFAULT_VOICE)) {
            synth.allocate();
            SpokenLines input =
                    new SpokenLines(
                            stdin,
                            SayCommand.LINE_LIMIT,
                            synth,
                            set,
                            options,
                            head,
                            errors::add,
                            failures::add);
            Thread reader = new Thread(input, "mobiface-input");
            reader.setDaemon(true);
            reader.start();
            host.start();

            int g = good100;
            int b = bad100;
            write(feed, script.subList(0, FIRST_MEASURE));
            host.runUntil(() -> head.utterancesSpoken() >= g && input.badLines() >= b, head, input);
            Snapshot at100 = Snapshot.take();

            write(feed, script.subList(FIRST_MEASURE, LINES));
            int ga = goodAll;
            int ba = badAll;
            host.runUntil(
                    () -> head.utterancesSpoken() >= ga && input.badLines() >= ba, head, input);
            Snapshot at500 = Snapshot.take();

            feed.close();
            host.runUntil(head::isDone, head, input);
            reader.join(10_000);
            host.close();

            System.out.printf(
                    Locale.ROOT,
                    "long session: %d lines (%d good, %d bad), %d frames drawn (%.0f s of"
                            + " animation); heap after GC %.1f MB at line %d, %.1f MB at line %d"
                            + " (%+.1f %%); threads %d and %d%n",
                    LINES,
                    goodAll,
                    badAll,
                    host.frames(),
                    virtual.get() / 1e9,
                    at100.heapBytes / 1e6,
                    FIRST_MEASURE,
                    at500.heapBytes / 1e6,
                    LINES,
                    100.0 * (at500.heapBytes - at100.heapBytes) / at100.heapBytes,
                    at100.threads.size(),
                    at500.threads.size());

            assertTrue(failures.isEmpty(), "the loop broke: " + failures);
            assertEquals(goodAll, head.utterancesSpoken(), "every good line spoken");
            assertEquals(badAll, input.badLines(), "every bad line refused");
            assertEquals(badAll, errors.size(), "one error line per bad line: " + errors);
            for (String e : errors) {
                assertTrue(e.startsWith("stdin line "), "names the line: " + e);
                assertTrue(!e.contains("\n"), "one line: " + e);
            }
            assertTrue(
                    Math.abs(at500.heapBytes - at100.heapBytes) <= 0.10 * at100.heapBytes,
                    String.format(
                            Locale.ROOT,
                            "heap after GC: %d bytes at line %d, %d at line %d",
                            at100.heapBytes,
                            FIRST_MEASURE,
                            at500.heapBytes,
                            LINES));
            assertEquals(at100.threads, at500.threads, "the same live threads");
        } finally {
            host.close();
        }
    }

    private static void write(OutputStream out, List<String> lines) {
        // From a thread of its own: the loop reads a line only when the head has room for it,
        // so a writer of many lines blocks on the pipe, as a shell's pipe would.
        Thread t =
                new Thread(
                        () -> {
                            try {
                                for (String line : lines) {
                                    out.write((line + "\n").getBytes(StandardCharsets.UTF_8));
                                }
                                out.flush();
                            } catch (IOException e) {
                                throw new IllegalStateException(e);
                            }
                        },
                        "feed");
        t.setDaemon(true);
        t.start();
    }

    /**
     * The say host without a window: the midlet's lifecycle, the rigged scene over the levels and
     * the render loop, drawing offscreen. Time is virtual: each frame moves it on one period.
     */
    private static final class Host implements AutoCloseable {
        private final MidletHost lifecycle;
        private final RenderLoop loop;
        private final BufferedImage image;
        private OffscreenRenderer renderer;

        Host(
                TalkingHeadMidlet head,
                FaceModels.Levels levels,
                DeviceProfile device,
                long period,
                AtomicLong virtual) {
            GlApi api = device.gl() == DeviceProfile.GlPath.ES2 ? GlApi.ES2 : GlApi.ES1;
            boolean fixed = device.blending() == DeviceProfile.Blending.FIXED;
            image =
                    new BufferedImage(
                            device.screenWidth(),
                            device.screenHeight(),
                            BufferedImage.TYPE_INT_RGB);
            RiggedScene scene =
                    new RiggedScene(
                            head,
                            levels.meshes(),
                            levels.chosen(),
                            (level, model) -> {
                                if (renderer != null) {
                                    renderer.close();
                                }
                                renderer =
                                        OffscreenRenderer.open(
                                                model,
                                                api,
                                                device.screenWidth(),
                                                device.screenHeight(),
                                                0,
                                                fixed);
                            },
                            w -> {});
            lifecycle = new MidletHost(head);
            loop =
                    new RenderLoop(
                            head.clock(),
                            scene,
                            (weights, timings) -> {
                                renderer.render(weights, image, timings);
                                virtual.addAndGet(period);
                            },
                            device.fpsCap(),
                            virtual::get,
                            n -> {});
        }

        void start() {
            lifecycle.start();
        }

        void runUntil(BooleanSupplier done, TalkingHeadMidlet head, SpokenLines input)
                throws InterruptedException {
            // Between frames the loop lets the reader thread run: it synthesises the next line
            // while the current one plays, as it does in real time.
            long limit = loop.framesDrawn() + MAX_FRAMES;
            while (!done.getAsBoolean()) {
                if (loop.framesDrawn() > limit) {
                    throw new AssertionError(
                            "stuck: "
                                    + head.utterancesSpoken()
                                    + " spoken, "
                                    + input.badLines()
                                    + " bad after "
                                    + loop.framesDrawn()
                                    + " frames");
                }
                loop.tick();
                Thread.yield();
            }
        }

        long frames() {
            return loop.framesDrawn();
        }

        @Override
        public void close() {
            lifecycle.destroy();
            if (renderer != null) {
                renderer.close();
                renderer = null;
            }
        }
    }

    /** Live heap after a full collection, and the names of the live threads. */
    private static final class Snapshot {
        final long heapBytes;
        final Set<String> threads;

        private Snapshot(long heapBytes, Set<String> threads) {
            this.heapBytes = heapBytes;
            this.threads = threads;
        }

        static Snapshot take() throws InterruptedException {
            long used = Long.MAX_VALUE;
            for (int i = 0; i < 3; i++) {
                System.gc();
                Thread.sleep(50);
                used =
                        Math.min(
                                used,
                                ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed());
            }
            Set<String> names = new TreeSet<>();
            for (Thread t : Thread.getAllStackTraces().keySet()) {
                // The test's own feeder aside, and the JDK's "process reaper", which waits for a
                // child process started before the session (GL start-up probes) and ends by
                // itself after a minute idle: neither belongs to the session.
                if (t.isAlive()
                        && !t.getName().equals("feed")
                        && !t.getName().equals("process reaper")) {
                    names.add(t.getName());
                }
            }
            return new Snapshot(used, names);
        }
    }
}
