package org.mobiface.core.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;

/** The heard position on a fake nanosecond clock, against lines that jump ahead at a start. */
class HeardPositionTest {
    private static final int RATE = 16000;
    private final AtomicLong nanos = new AtomicLong(5_000_000_000L);
    private final HeardPosition heard = new HeardPosition(RATE, nanos::get);

    private void ms(long n) {
        nanos.addAndGet(n * 1_000_000);
    }

    @Test
    void aLineThatReportsAPeriodAtStartIsHeldToRealTime() {
        assertEquals(0, heard.of(0));
        heard.started();
        // The plugin says 0.1 s played the moment it starts, and holds it for 90 ms.
        assertEquals(0, heard.of(1600));
        ms(10);
        assertEquals(163, heard.of(1600)); // 10 ms at 1.02 x 16 kHz
        ms(40);
        assertEquals(816, heard.of(1600));
        ms(40);
        assertEquals(1468, heard.of(1600));
        ms(20);
        assertEquals(1760, heard.of(1760), "met the line as it moves on");
        ms(10);
        assertEquals(1920, heard.of(1920), "then it follows the line");
    }

    @Test
    void betweenBlockReportsTheSoundGoesOnForOneBlockAtMost() {
        heard.of(0);
        heard.started();
        ms(50);
        assertEquals(800, heard.of(800)); // the line reports 50 ms blocks
        ms(25);
        assertEquals(1200, heard.of(800), "halfway through the next block");
        ms(25);
        assertEquals(1600, heard.of(1600));
        ms(100); // an underrun: no report moves
        assertEquals(2400, heard.of(1600), "one block past the last report");
        ms(100);
        assertEquals(2400, heard.of(1600), "and no further");
    }

    @Test
    void aLineBehindRealTimeIsFollowedAndTheValueNeverGoesBack() {
        heard.of(0);
        heard.started();
        ms(100);
        assertEquals(800, heard.of(800), "a line slower than real time (an underrun) is followed");
        ms(10);
        assertEquals(800, heard.of(700), "never back");
    }

    @Test
    void nothingAccruesWhileStoppedAndARestartIsHeldAgain() {
        heard.of(0);
        heard.started();
        ms(100);
        assertEquals(1600, heard.of(1600));
        heard.stopped();
        ms(400);
        assertEquals(1600, heard.of(1600), "a pause stands still");
        heard.started();
        assertEquals(1600, heard.of(3200), "the restart's jump is held");
        ms(50);
        assertEquals(2416, heard.of(3200));
    }

    @Test
    void aLineThatStartsPastZeroStartsThere() {
        assertEquals(48000, heard.of(48000)); // a line reused for the next utterance
        heard.started();
        ms(20);
        assertEquals(48326, heard.of(50000));
    }

    @Test
    void theRateMustBePositive() {
        assertThrows(IllegalArgumentException.class, () -> new HeardPosition(0));
    }
}
