package tiger.bench;

import java.util.Locale;

/** Number formatting for tables and logs, independent of the machine's locale so that reports diff cleanly. */
public final class Formats {
    private Formats() {}

    /** {@code x} with {@code decimals} digits after the point. */
    public static String fixed(double x, int decimals) {
        return String.format(Locale.ROOT, "%." + decimals + "f", x);
    }

    /** {@code x} with three significant digits, for values spanning decades (p-values, errors). */
    public static String significant(double x) {
        if (x == 0 || !Double.isFinite(x)) return String.valueOf(x);
        return String.format(Locale.ROOT, Math.abs(x) < 1e-3 ? "%.2e" : "%.3g", x);
    }

    /** Bytes in MiB with one decimal. */
    public static String mebibytes(long bytes) {
        return fixed(bytes / (1024.0 * 1024.0), 1);
    }
}
