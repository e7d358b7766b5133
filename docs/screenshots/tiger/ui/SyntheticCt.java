package tiger.ui;

import java.util.Random;
import tiger.volume.ValueRange;

/**
 * A small CT-like volume for pictures of the editors: air around a body of fat, soft tissue and a bone core, with
 * blurred boundaries and noise, and its histograms of value and of value × gradient magnitude as the viewer would
 * compute them (docs/rendering.md section 2).
 */
final class SyntheticCt {
    static final double AIR = -1000, FAT = -100, TISSUE = 40, BONE = 1200;

    private final int n;
    private final double[] hu;
    private final ValueRange range;

    SyntheticCt(int n) {
        this.n = n;
        hu = new double[n * n * n];
        Random noise = new Random(7);
        double min = Double.POSITIVE_INFINITY, max = Double.NEGATIVE_INFINITY;
        for (int k = 0; k < n; k++) {
            for (int j = 0; j < n; j++) {
                for (int i = 0; i < n; i++) {
                    double x = (i + 0.5) / n - 0.5, y = (j + 0.5) / n - 0.5, z = (k + 0.5) / n - 0.5;
                    double body = Math.sqrt(x * x / 0.17 + y * y / 0.12 + z * z / 0.2);
                    double core = Math.sqrt((x - 0.05) * (x - 0.05) + y * y + z * z / 2);
                    double v = AIR
                            + (FAT - AIR) * edge(1 - body, 0.012)
                            + (TISSUE - FAT) * edge(0.86 - body, 0.02)
                            + (BONE - TISSUE) * edge(0.16 - core, 0.012)
                            + 12 * noise.nextGaussian();
                    hu[(k * n + j) * n + i] = v;
                    min = Math.min(min, v);
                    max = Math.max(max, v);
                }
            }
        }
        range = new ValueRange(min, max);
    }

    ValueRange range() {
        return range;
    }

    long[] histogram(int bins) {
        long[] counts = new long[bins];
        for (double v : hu) counts[bin(range.normalize(v), bins)]++;
        return counts;
    }

    /** Value × normalized gradient magnitude, the gradient the central difference of normalized values. */
    long[][] histogram2D(int valueBins, int gradientBins) {
        double[] magnitude = new double[hu.length];
        double gmax = 0;
        for (int k = 0; k < n; k++) {
            for (int j = 0; j < n; j++) {
                for (int i = 0; i < n; i++) {
                    double gx = (v(i + 1, j, k) - v(i - 1, j, k)) / 2, gy = (v(i, j + 1, k) - v(i, j - 1, k)) / 2;
                    double gz = (v(i, j, k + 1) - v(i, j, k - 1)) / 2;
                    double m = Math.sqrt(gx * gx + gy * gy + gz * gz);
                    magnitude[(k * n + j) * n + i] = m;
                    gmax = Math.max(gmax, m);
                }
            }
        }
        long[][] counts = new long[valueBins][gradientBins];
        for (int at = 0; at < hu.length; at++) {
            counts[bin(range.normalize(hu[at]), valueBins)][bin(magnitude[at] / gmax, gradientBins)]++;
        }
        return counts;
    }

    private double v(int i, int j, int k) {
        i = Math.max(0, Math.min(n - 1, i));
        j = Math.max(0, Math.min(n - 1, j));
        k = Math.max(0, Math.min(n - 1, k));
        return range.normalize(hu[(k * n + j) * n + i]);
    }

    private static double edge(double inside, double width) {
        return 0.5 * (1 + Math.tanh(inside / width));
    }

    private static int bin(double normalized, int bins) {
        return Math.min(bins - 1, (int) (normalized * bins));
    }
}
