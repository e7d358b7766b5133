package tiger.volume;

import java.util.Objects;
import java.util.concurrent.CancellationException;
import java.util.function.BooleanSupplier;

/**
 * The progress listener and the cancellation flag of one long task, as the task consults them between steps.
 * Thread-safe: the workers of a parallel task may report at once; the listener is called by one at a time.
 */
public final class TaskProgress {
    /** Reports to no one and is never cancelled. */
    public static final TaskProgress NONE = new TaskProgress(ProgressListener.NONE, () -> false);

    private final ProgressListener listener;
    private final BooleanSupplier cancelled;

    /**
     * @param listener  hears the progress
     * @param cancelled polled between steps; once it returns true the task ends with a {@link CancellationException}
     */
    public TaskProgress(ProgressListener listener, BooleanSupplier cancelled) {
        this.listener = Objects.requireNonNull(listener);
        this.cancelled = Objects.requireNonNull(cancelled);
    }

    /** @throws CancellationException if the task has been cancelled */
    public void checkCancelled() {
        if (cancelled.getAsBoolean()) throw new CancellationException("cancelled");
    }

    /**
     * Checks for cancellation, then tells the listener that {@code fraction} of {@code stage} is done.
     * @param stage what is being done, for the user
     * @param fraction how much of it is done, 0 to 1
     * @throws CancellationException if the task has been cancelled
     */
    public void report(String stage, double fraction) {
        checkCancelled();
        synchronized (this) {
            listener.progress(stage, fraction);
        }
    }
}
