package tiger.bench;

/**
 * How much a run measures: warm-up frames per arm (shader compilation, first texture touches and the CPU side of
 * a 2D TF's first frame fall in these), repetitions of the orbit, and positions on it. Studies scale their own
 * sweeps (image sizes, datasets) by {@link #quick()}.
 */
public record RunProfile(boolean quick, int warmUp, int repetitions, int orbitPositions) {

    /** A smoke run of every study that finishes in minutes on two cores: spreads are rough, effects show. */
    public static RunProfile quickRun() {
        return new RunProfile(true, 1, 1, 4);
    }

    /** The run the documentation reports. */
    public static RunProfile fullRun() {
        return new RunProfile(false, 2, 3, 12);
    }

    public String describe() {
        return (quick ? "quick" : "full") + ": " + warmUp + " warm-up frame(s) per arm, " + repetitions
                + " repetition(s) of an orbit of " + orbitPositions + " camera positions";
    }
}
