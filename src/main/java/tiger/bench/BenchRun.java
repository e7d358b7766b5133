package tiger.bench;

import java.util.Locale;
import tiger.core.GLCall;
import tiger.core.OffscreenContext;

/**
 * What the studies of one run share: the offscreen GL context and its frame clock, the profile (quick or full),
 * the datasets, the large study's store and budgets, and a log line helper that stamps the time since the run began.
 */
public final class BenchRun {
    private final OffscreenContext context;
    private final FrameClock clock;
    private final RunProfile profile;
    private final BenchDatasets datasets;
    private final LargeStore large;
    private final long start = System.nanoTime();

    public BenchRun(
            OffscreenContext context, FrameClock clock, RunProfile profile, BenchDatasets datasets, LargeStore large) {
        this.context = context;
        this.clock = clock;
        this.profile = profile;
        this.datasets = datasets;
        this.large = large;
    }

    /** Runs {@code work} on the GL thread (see {@link OffscreenContext#call}). */
    public <T> T onGl(GLCall<T> work) throws Exception {
        return context.call(work);
    }

    public RunProfile profile() {
        return profile;
    }

    public BenchDatasets datasets() {
        return datasets;
    }

    /** The store and budgets of the large-volume study ({@code --store}, {@code --host-budget}, {@code --gpu-budget}). */
    public LargeStore large() {
        return large;
    }

    public FrameClock clock() {
        return clock;
    }

    /** The orbit of the profile. */
    public Orbit orbit() {
        return Orbit.ring(profile.orbitPositions());
    }

    /** A sampler with the profile's warm-up and repetitions. */
    public FrameSampler sampler() {
        return new FrameSampler(clock, profile.warmUp(), profile.repetitions());
    }

    /** Prints a progress line, stamped with the seconds since the run began. */
    public void log(String message) {
        System.out.println(String.format(Locale.ROOT, "[%6.1f s] ", (System.nanoTime() - start) / 1e9) + message);
    }
}
