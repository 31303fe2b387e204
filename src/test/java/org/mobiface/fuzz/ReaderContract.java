package org.mobiface.fuzz;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import org.mobiface.core.InvalidInputException;

/**
 * What every reader promises whatever the bytes: it returns a value or throws the declared {@link
 * InvalidInputException} with a one-line message; nothing else escapes (no IOException from
 * in-memory data, no RuntimeException, no StackOverflowError, no OutOfMemoryError under the fuzz
 * JVMs' 256 MB heap), and no input costs more than a second. The second is CPU time of the reading
 * thread, so that a loaded machine does not turn a fast input into a failure while a quadratic
 * blow-up still fails everywhere. Stateless and thread-safe.
 */
public final class ReaderContract {
    /** Most CPU time one input may take. */
    public static final long MAX_CPU_NANOS = 1_000_000_000L;

    private static final ThreadMXBean THREADS = ManagementFactory.getThreadMXBean();

    private ReaderContract() {}

    /** A read of one input. */
    @FunctionalInterface
    public interface Read {
        void run() throws Exception;
    }

    /** Runs {@code read} and fails (throws) if it breaks the contract. */
    public static void holds(Read read) throws Exception {
        holds(read, 0);
    }

    /**
     * As above, allowing {@code extraCpuNanos} beyond the second: for a decoder whose work is
     * linear in what the input declares, within the limits the reader enforces (an image's pixels).
     */
    public static void holds(Read read, long extraCpuNanos) throws Exception {
        long start = THREADS.getCurrentThreadCpuTime();
        try {
            read.run();
        } catch (InvalidInputException expected) {
            String m = expected.getMessage();
            if (m == null || m.isEmpty() || m.indexOf('\n') >= 0 || m.indexOf('\r') >= 0) {
                throw new AssertionError("not one line: " + m, expected);
            }
        }
        long cpu = THREADS.getCurrentThreadCpuTime() - start;
        if (cpu > MAX_CPU_NANOS + extraCpuNanos) {
            throw new AssertionError(
                    "one input took "
                            + cpu / 1_000_000
                            + " ms of CPU (limit "
                            + (MAX_CPU_NANOS + extraCpuNanos) / 1_000_000
                            + " ms)");
        }
    }
}
