package org.mobiface.android;

import java.util.function.BooleanSupplier;

/** Waits for a condition another thread brings about; fails after a generous bound. */
final class Wait {
    private Wait() {}

    static void until(String what, BooleanSupplier condition) {
        long end = System.nanoTime() + 60_000_000_000L;
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > end) {
                throw new AssertionError("gave up waiting for: " + what);
            }
            try {
                Thread.sleep(5);
            } catch (InterruptedException e) {
                throw new AssertionError(e);
            }
        }
    }
}
