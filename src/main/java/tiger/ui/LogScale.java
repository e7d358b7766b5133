package tiger.ui;

/**
 * Histogram counts to heights in [0, 1] as {@code log(1 + n)/log(1 + max)}: on a linear scale one dominant bin,
 * such as the air around a CT scan, would flatten every other bin to nothing.
 */
final class LogScale {
    private final double logMax;

    LogScale(long maxCount) {
        logMax = Math.log1p(maxCount);
    }

    static long max(long[] counts) {
        long max = 0;
        for (long c : counts) max = Math.max(max, c);
        return max;
    }

    static long max(long[][] counts) {
        long max = 0;
        for (long[] column : counts) max = Math.max(max, max(column));
        return max;
    }

    double of(long count) {
        return logMax == 0 ? 0 : Math.log1p(Math.max(0, count)) / logMax;
    }
}
