package tiger.ui;

import java.util.Locale;
import tiger.volume.ValueRange;

/** Normalized values shown in data units, with as many decimals as the range's size makes useful. */
final class DataValues {
    private DataValues() {}

    /** {@code x} clamped into [0, 1]: a pointer beyond a plot's edge stands for the value at the edge. */
    static double clampNormalized(double x) {
        return x < 0 ? 0 : (x > 1 ? 1 : x);
    }

    static double toData(ValueRange range, double normalized) {
        return range.lo() + normalized * (range.hi() - range.lo());
    }

    static String format(ValueRange range, double normalized) {
        return String.format(Locale.ROOT, "%." + decimals(range) + "f", toData(range, normalized));
    }

    /** Enough decimals that a thousandth of the range shows. */
    static int decimals(ValueRange range) {
        double span = range.hi() - range.lo();
        return span <= 0 ? 0 : Math.max(0, Math.min(6, (int) Math.ceil(-Math.log10(span / 1000))));
    }
}
