package tiger.volume;

/**
 * Hears how far a long task (a volume read, a texture upload, a gradient computation) has got, for a progress bar.
 * Called on the task's threads, one call at a time; a listener that updates Swing hands the values to the EDT.
 */
@FunctionalInterface
public interface ProgressListener {
    /** Ignores all progress. */
    ProgressListener NONE = (stage, fraction) -> {};

    /**
     * @param stage    what the task is doing now, e.g. {@code "reading"}; a task may pass through several stages
     * @param fraction how much of that stage is done, 0 to 1
     */
    void progress(String stage, double fraction);
}
