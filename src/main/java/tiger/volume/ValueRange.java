package tiger.volume;

/**
 * The physical range {@code [lo, hi]} that maps to normalized values 0..1 (RENDER_CONTRACT section 2):
 * {@code v = clamp((r - lo)/(hi - lo), 0, 1)}, and {@code v = 0} everywhere when {@code hi == lo}.
 */
public record ValueRange(double lo, double hi) {
    public ValueRange {
        if (!Double.isFinite(lo) || !Double.isFinite(hi) || hi < lo) {
            throw new IllegalArgumentException("value range must be finite with lo <= hi, got [" + lo + ", " + hi + "]");
        }
    }

    /** The volume's own data range, the contract's default. */
    public static ValueRange of(Volume volume) { return new ValueRange(volume.min(), volume.max()); }

    public boolean isEmpty() { return hi == lo; }

    /** Normalizes a physical value. */
    public double normalize(double r) {
        if (hi == lo) return 0;
        double v = (r - lo) / (hi - lo);
        return v < 0 ? 0 : (v > 1 ? 1 : v);
    }
}
