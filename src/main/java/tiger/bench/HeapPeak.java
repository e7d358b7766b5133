package tiger.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.MemoryMXBean;

/**
 * The most heap in use while it runs, from {@link MemoryMXBean#getHeapMemoryUsage} read every 5 ms on a daemon thread
 * of its own (garbage not yet collected counts: it is memory the process holds). Direct buffers, where bricks live,
 * are not heap. Close it to stop sampling.
 */
final class HeapPeak implements AutoCloseable {
    private static final long INTERVAL_MS = 5;

    private final MemoryMXBean memory = ManagementFactory.getMemoryMXBean();
    private final Thread sampler;
    private volatile long peak;
    private volatile boolean stopped;

    HeapPeak() {
        sample();
        sampler = new Thread(this::run, "tiger-heap-peak");
        sampler.setDaemon(true);
        sampler.start();
    }

    /** {@return the most heap bytes in use seen so far} */
    long bytes() {
        sample();
        return peak;
    }

    private void run() {
        while (!stopped) {
            sample();
            try {
                Thread.sleep(INTERVAL_MS);
            } catch (InterruptedException e) {
                return;
            }
        }
    }

    private synchronized void sample() {
        peak = Math.max(peak, memory.getHeapMemoryUsage().getUsed());
    }

    @Override
    public void close() {
        stopped = true;
        sampler.interrupt();
    }
}
