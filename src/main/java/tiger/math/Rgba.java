package tiger.math;

/** A straight (not premultiplied) colour with opacity, as a transfer function gives it (docs/rendering.md section 3). */
public record Rgba(double r, double g, double b, double a) {}
