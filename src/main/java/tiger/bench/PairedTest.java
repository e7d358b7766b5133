package tiger.bench;

import org.apache.commons.math3.distribution.TDistribution;

/**
 * The paired t-test of two arms measured at the same camera positions: the mean of the differences {@code a − b},
 * its 95% confidence interval and the two-sided p-value of "no difference". Pairing by position removes the
 * largest source of variance, the view, which changes how far rays run for both arms alike.
 *
 * @param n              pairs
 * @param meanDifference mean of {@code a − b}
 * @param low            lower end of the 95% interval of the mean difference
 * @param high           upper end
 * @param t              the t statistic, infinite when every pair differs by the same non-zero amount
 * @param p              two-sided p-value
 */
public record PairedTest(int n, double meanDifference, double low, double high, double t, double p) {
    private static final double CONFIDENCE = 0.95;

    /** The test of {@code a} against {@code b}, pair {@code i} being {@code (a[i], b[i])}; needs two pairs or more. */
    public static PairedTest of(double[] a, double[] b) {
        if (a.length != b.length) throw new IllegalArgumentException(a.length + " values paired with " + b.length);
        int n = a.length;
        if (n < 2) throw new IllegalArgumentException("a paired t-test needs two pairs or more, got " + n);
        double mean = 0;
        for (int i = 0; i < n; i++) mean += a[i] - b[i];
        mean /= n;
        double squares = 0;
        for (int i = 0; i < n; i++) squares += (a[i] - b[i] - mean) * (a[i] - b[i] - mean);
        double standardError = Math.sqrt(squares / (n - 1) / n);
        if (standardError == 0) {
            return new PairedTest(
                    n,
                    mean,
                    mean,
                    mean,
                    mean == 0 ? 0 : Math.copySign(Double.POSITIVE_INFINITY, mean),
                    mean == 0 ? 1 : 0);
        }
        TDistribution distribution = new TDistribution(n - 1);
        double t = mean / standardError;
        double p = 2 * distribution.cumulativeProbability(-Math.abs(t));
        double half = distribution.inverseCumulativeProbability(0.5 + CONFIDENCE / 2) * standardError;
        return new PairedTest(n, mean, mean - half, mean + half, t, p);
    }

    /** Whether the interval excludes zero, i.e. {@code p < 0.05}. */
    public boolean significant() {
        return low > 0 || high < 0;
    }
}
