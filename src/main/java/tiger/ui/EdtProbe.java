package tiger.ui;

import javax.swing.SwingUtilities;

/**
 * Measures how long the Swing event thread keeps events waiting: a thread of its own posts a tiny event every
 * {@link #PERIOD_MS} ms and records how late it runs. The longest delay bounds the longest time the EDT was busy or
 * blocked (to within the period), which is what a user feels as a frozen window. Start it, do the work, close it.
 */
public final class EdtProbe implements AutoCloseable {
    /** The probing period: shorter than any stall worth reporting, long enough to cost the EDT nothing. */
    public static final long PERIOD_MS = 2;

    private final Thread thread;
    private volatile boolean running = true;
    private long maxDelayNanos;
    private long probes;

    /** Starts probing. */
    public EdtProbe() {
        thread = new Thread(this::probe, "edt-probe");
        thread.setDaemon(true);
        thread.start();
    }

    private void probe() {
        while (running) {
            long posted = System.nanoTime();
            Object done = new Object();
            boolean[] ran = {false};
            SwingUtilities.invokeLater(() -> {
                long delay = System.nanoTime() - posted;
                synchronized (done) {
                    ran[0] = true;
                    done.notifyAll();
                }
                record(delay);
            });
            try {
                synchronized (done) {
                    while (!ran[0] && running) done.wait(50);
                }
                Thread.sleep(PERIOD_MS);
            } catch (InterruptedException e) {
                return;
            }
        }
    }

    private synchronized void record(long delayNanos) {
        maxDelayNanos = Math.max(maxDelayNanos, delayNanos);
        probes++;
    }

    /** {@return the longest an event waited for the EDT so far, in milliseconds} */
    public synchronized double maxStallMs() {
        return maxDelayNanos / 1e6;
    }

    /** {@return how many probes ran} */
    public synchronized long probes() {
        return probes;
    }

    /** Forgets what was measured, to start a new interval. */
    public synchronized void reset() {
        maxDelayNanos = 0;
        probes = 0;
    }

    /** Stops probing; the measurements stay readable. */
    @Override
    public void close() throws InterruptedException {
        running = false;
        thread.join();
    }
}
