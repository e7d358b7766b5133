package tiger.math;

/** A straight (not premultiplied) colour with opacity, as a transfer function gives it (RENDER_CONTRACT section 3). */
public record Rgba(double r, double g, double b, double a) {
}
