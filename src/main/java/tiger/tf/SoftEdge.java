package tiger.tf;

/**
 * The soft edge every {@link Widget} shares: opacity rises linearly from 0 at the shape's edge to full at the
 * distance {@code softness · halfSize} inside it. Softness 0 is a hard edge; softness 1 reaches full opacity only at
 * the shape's centre line.
 */
final class SoftEdge {
    private SoftEdge() {}

    /**
     * @param inward   distance inside the edge, 0 on it
     * @param halfSize half the shape's extent across that edge
     * @param softness in [0, 1]
     * @return the share of full opacity, in [0, 1]
     */
    static double ramp(double inward, double halfSize, double softness) {
        double width = softness * halfSize;
        return inward >= width ? 1 : inward / width;
    }
}
