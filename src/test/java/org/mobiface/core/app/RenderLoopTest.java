package org.mobiface.core.app;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class RenderLoopTest {
    /** A fake time base the test moves; sleeping advances it. */
    private static final class FakeTime {
        long now;
    }

    @Test
    void eachTickDrawsTheWeightsForTheClocksTimeAndPacesToTheCap() throws InterruptedException {
        FakeTime time = new FakeTime();
        WallClock clock = new WallClock(() -> time.now);
        List<float[]> drawn = new ArrayList<>();
        RenderLoop.Scene scene =
                new RenderLoop.Scene() {
                    @Override
                    public int targetCount() {
                        return 1;
                    }

                    @Override
                    public void weightsAt(double seconds, float[] out) {
                        out[0] = (float) seconds;
                    }
                };
        List<Long> sleeps = new ArrayList<>();
        RenderLoop loop =
                new RenderLoop(
                        clock,
                        scene,
                        (w, timings) -> drawn.add(w.clone()),
                        10,
                        () -> time.now,
                        n -> {
                            sleeps.add(n);
                            time.now += n;
                        });
        clock.start();
        for (int i = 0; i < 3; i++) {
            loop.tick();
        }
        assertEquals(3, loop.framesDrawn());
        assertEquals(0, loop.framesDropped());
        assertArrayEquals(new float[] {0f}, drawn.get(0));
        assertArrayEquals(new float[] {0.1f}, drawn.get(1), 1e-6f);
        assertArrayEquals(new float[] {0.2f}, drawn.get(2), 1e-6f);
        assertEquals(List.of(100_000_000L, 100_000_000L, 100_000_000L), sleeps);
    }

    @Test
    void aSlowFrameDropsFramesButTimeStillComesFromTheClock() throws InterruptedException {
        FakeTime time = new FakeTime();
        WallClock clock = new WallClock(() -> time.now);
        List<Float> drawn = new ArrayList<>();
        RenderLoop.Scene scene =
                new RenderLoop.Scene() {
                    @Override
                    public int targetCount() {
                        return 1;
                    }

                    @Override
                    public void weightsAt(double seconds, float[] out) {
                        out[0] = (float) seconds;
                    }
                };
        int[] frame = {0};
        RenderLoop loop =
                new RenderLoop(
                        clock,
                        scene,
                        (w, timings) -> {
                            drawn.add(w[0]);
                            if (frame[0]++ == 1) {
                                time.now += 350_000_000L; // one frame takes 350 ms
                            }
                        },
                        10,
                        () -> time.now,
                        n -> time.now += n);
        clock.start();
        for (int i = 0; i < 4; i++) {
            loop.tick();
        }
        assertEquals(4, loop.framesDrawn());
        assertEquals(2, loop.framesDropped());
        // Frame 3 is drawn at the clock's time (0.45 s), not at "frame 2's slot".
        assertEquals(0.45f, drawn.get(2), 1e-6f);
    }
}
