package tiger.bench;

/**
 * One experiment of the benchmark, picked by {@code --study NAME}. A study measures through the {@link BenchRun}
 * it is given and writes everything it found (CSV, plots, its report section, a short console table, the outcome
 * of its checks) into its {@link StudyReport}; it holds no state between runs. A new study is one class that
 * implements this and one entry in {@link Benchmark#STUDIES}.
 */
public interface Study {
    /** The name {@code --study} takes and file names start with: lower case, no spaces. */
    String name();

    /** The heading of its report section. */
    String title();

    void run(BenchRun run, StudyReport report) throws Exception;

    /** Whether a run without {@code --study} includes it; a study that needs data made by hand says no. */
    default boolean byDefault() {
        return true;
    }
}
