package tiger.math;

/** An opaque colour, channels nominally in [0, 1]: a background or a rendered pixel before quantization. */
public record Rgb(double r, double g, double b) {
    /** Black, the default background. */
    public static final Rgb BLACK = new Rgb(0, 0, 0);
}
