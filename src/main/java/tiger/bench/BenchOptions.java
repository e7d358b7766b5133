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
 */
public record BenchOptions(boolean quick, Path out, List<String> studies, boolean help) {
    public static final String USAGE = String.join(
            "\n",
            "usage: tiger bench [--quick] [--out DIR] [--study NAME]...",
            "  --quick        a short run of every study (under three minutes on two cores)",
            "  --out DIR      results folder (default results/bench-<timestamp>)",
            "  --study NAME   run only this study; repeat or separate names by commas",
            "  -h, --help     this text");

    /** Parses {@code args}; a malformed command line throws {@link IllegalArgumentException} saying what is wrong. */
    public static BenchOptions parse(String[] args) {
        boolean quick = false, help = false;
        Path out = null;
        List<String> studies = new ArrayList<>();
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--quick" -> quick = true;
                case "-h", "--help" -> help = true;
                case "--out" -> out = Path.of(value(args, ++i, "--out"));
                case "--study" -> {
                    for (String name : value(args, ++i, "--study").split(",")) {
                        if (!name.isBlank()) studies.add(name.trim());
                    }
                }
                default -> throw new IllegalArgumentException("unknown argument '" + args[i] + "'");
            }
        }
        return new BenchOptions(quick, out, List.copyOf(studies), help);
    }

    private static String value(String[] args, int i, String option) {
        if (i >= args.length || args[i].startsWith("--")) throw new IllegalArgumentException(option + " needs a value");
        return args[i];
    }
}
