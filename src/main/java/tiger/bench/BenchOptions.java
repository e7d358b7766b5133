package tiger.bench;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The command line of {@code tiger bench}.
 *
 * @param quick   the quick profile instead of the full one
 * @param out     the results folder, or null for {@code results/bench-<timestamp>}
 * @param studies the studies to run by name, in the order given; empty for all
 * @param help    whether only the usage was asked for
 * @param large   the store and budgets of the large-volume study
 */
public record BenchOptions(boolean quick, Path out, List<String> studies, boolean help, LargeStore large) {
    public static final String USAGE = String.join(
            "\n",
            "usage: tiger bench [--quick] [--out DIR] [--study NAME]... [--store DIR] [--host-budget MIB]"
                    + " [--gpu-budget MIB]",
            "  --quick        a short run of every study (under three minutes on two cores)",
            "  --out DIR      results folder (default results/bench-<timestamp>)",
            "  --study NAME   run only this study; repeat or separate names by commas",
            "  --store DIR    the large study's OME-Zarr store (default " + LargeStore.DEFAULT_STORE + ")",
            "  --host-budget MIB, --gpu-budget MIB   the large study's brick budgets (default 4096 and 1024)",
            "  -h, --help     this text");

    /** Parses {@code args}; a malformed command line throws {@link IllegalArgumentException} saying what is wrong. */
    public static BenchOptions parse(String[] args) {
        boolean quick = false, help = false;
        Path out = null;
        List<String> studies = new ArrayList<>();
        LargeStore large = LargeStore.defaults();
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--quick" -> quick = true;
                case "-h", "--help" -> help = true;
                case "--out" -> out = Path.of(value(args, ++i, "--out"));
                case "--store" -> large = large.withStore(Path.of(value(args, ++i, "--store")));
                case "--host-budget" -> large = large.withHostBudget(mebibytes(args, ++i, "--host-budget"));
                case "--gpu-budget" -> large = large.withGpuBudget(mebibytes(args, ++i, "--gpu-budget"));
                case "--study" -> {
                    for (String name : value(args, ++i, "--study").split(",")) {
                        if (!name.isBlank()) studies.add(name.trim());
                    }
                }
                default -> throw new IllegalArgumentException("unknown argument '" + args[i] + "'");
            }
        }
        return new BenchOptions(quick, out, List.copyOf(studies), help, large);
    }

    /** A positive size in MiB, as bytes. */
    private static long mebibytes(String[] args, int i, String option) {
        String v = value(args, i, option);
        double mib;
        try {
            mib = Double.parseDouble(v);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(option + " takes a size in MiB, got '" + v + "'");
        }
        if (!(mib > 0) || mib > 1 << 30) {
            throw new IllegalArgumentException(option + " takes a positive size in MiB, got " + v);
        }
        return (long) (mib * 1048576);
    }

    private static String value(String[] args, int i, String option) {
        if (i >= args.length || args[i].startsWith("--")) throw new IllegalArgumentException(option + " needs a value");
        return args[i];
    }
}
