package tiger.volume;

/**
 * The physical range {@code [lo, hi]} that maps to normalized values 0..1 (docs/rendering.md section 2):
 * {@code v = clamp((r - lo)/(hi - lo), 0, 1)}, and {@code v = 0} everywhere when {@code hi == lo}.
 */
public record ValueRange(double lo, double hi) {
    /**
     * Checks that both ends are finite and {@code lo <= hi}.
     * @param lo the physical value that maps to 0
     * @param hi the physical value that maps to 1
     */
    public ValueRange {
        if (!Double.isFinite(lo) || !Double.isFinite(hi) || hi < lo) {
            throw new IllegalArgumentException(
                    "value range must be finite with lo <= hi, got [" + lo + ", " + hi + "]");
        }
    }

    /**
     * {@return the volume's own data range, the contract's default}
     * @param volume the volume
     */
    public static ValueRange of(Volume volume) {
        return new ValueRange(volume.min(), volume.max());
    }

    /** {@return whether the range is a single value, which normalizes everything to 0} */
    public boolean isEmpty() {
        return hi == lo;
    }

    /**
     * Normalizes a physical value.
     * @param r the physical value
     * @return {@code v = clamp((r − lo)/(hi − lo), 0, 1)}, or 0 for an empty range
     */
    public double normalize(double r) {
        if (hi == lo) return 0;
        double v = (r - lo) / (hi - lo);
        return v < 0 ? 0 : (v > 1 ? 1 : v);
    }
}
