package tiger.bench;

import org.apache.commons.math3.stat.regression.SimpleRegression;

/**
 * {@code y ≈ c·x^k} fitted by least squares on {@code (ln x, ln y)}: the slope of a log-log plot. The exponent says
 * how a cost scales: 1 is linear (twice the pixels, twice the time), below 1 means a fixed overhead still weighs.
 *
 * @param exponent    k, the log-log slope
 * @param coefficient c
 * @param r2          coefficient of determination on the logs
 */
public record PowerLawFit(double exponent, double coefficient, double r2) {

    /** Fits {@code y} against {@code x}: at least two points, all positive. */
    public static PowerLawFit of(double[] x, double[] y) {
        if (x.length != y.length || x.length < 2) {
            throw new IllegalArgumentException(
                    "a fit needs two or more (x, y) pairs, got " + x.length + " and " + y.length);
        }
        SimpleRegression regression = new SimpleRegression();
        for (int i = 0; i < x.length; i++) {
            if (!(x[i] > 0 && y[i] > 0)) {
                throw new IllegalArgumentException(
                        "a power law needs positive values, got (" + x[i] + ", " + y[i] + ")");
            }
            regression.addData(Math.log(x[i]), Math.log(y[i]));
        }
        return new PowerLawFit(regression.getSlope(), Math.exp(regression.getIntercept()), regression.getRSquare());
    }

    /** The fitted {@code y} at {@code x}. */
    public double at(double x) {
        return coefficient * Math.pow(x, exponent);
    }
}
