package tiger.bench;

import java.util.Arrays;
import org.apache.commons.math3.stat.descriptive.rank.Percentile;

/**
 * The spread of repeated measurements. Frame times are skewed (a frame is now and then delayed by others' work,
 * never sped up), so reports give the median and quartiles rather than mean and deviation; the mean is kept for
 * the t-test. Quartiles interpolate linearly between order statistics (estimator R-7, numpy's default), which
 * stays sensible for the handful of frames a quick run takes.
 */
public record Spread(int n, double min, double q1, double median, double q3, double max, double mean) {

    /** The spread of {@code values}, which must not be empty. */
    public static Spread of(double[] values) {
        if (values.length == 0) throw new IllegalArgumentException("no values to summarize");
        double[] sorted = values.clone();
        Arrays.sort(sorted);
        Percentile p = new Percentile().withEstimationType(Percentile.EstimationType.R_7);
        p.setData(sorted);
        return new Spread(
                sorted.length,
                sorted[0],
                p.evaluate(25),
                p.evaluate(50),
                p.evaluate(75),
                sorted[sorted.length - 1],
                Arrays.stream(sorted).average().orElseThrow());
    }

    /** Median with the interquartile range, e.g. {@code 61.2 [58.0–64.9]}, for tables. */
    public String describe(int decimals) {
        return Formats.fixed(median, decimals) + " [" + Formats.fixed(q1, decimals) + "–" + Formats.fixed(q3, decimals)
                + "]";
    }
}
