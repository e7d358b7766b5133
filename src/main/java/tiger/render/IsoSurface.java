package tiger.render;

import tiger.math.Rgba;

/**
 * One isosurface of docs/rendering.md section 5's {@code iso} scheme: where the normalized value crosses {@code value},
 * seen in {@code colour} (straight) with the surface's own opacity {@code colour.a()}, not corrected for the step.
 *
 * @param value  {@code τ} in normalized value units, in [0, 1]
 * @param colour {@code c} and {@code α}, each channel in [0, 1]
 */
public record IsoSurface(double value, Rgba colour) {
    /** The most isosurfaces one frame shows (the shader keeps room for this many). */
    public static final int MAX_SURFACES = 4;

    /**
     * Checks that the value and the colour's channels lie in [0, 1].
     * @param value {@code τ} in normalized value units, in [0, 1]
     * @param colour {@code c} and {@code α}, each channel in [0, 1]
     * @throws IllegalArgumentException when one does not
     */
    public IsoSurface {
        if (!(value >= 0 && value <= 1)) {
            throw new IllegalArgumentException("an iso-value is a normalized value in [0, 1], got " + value);
        }
        double[] channels = {colour.r(), colour.g(), colour.b(), colour.a()};
        for (double c : channels) {
            if (!(c >= 0 && c <= 1)) {
                throw new IllegalArgumentException("an isosurface's R G B A must lie in [0, 1], got " + colour.r() + " "
                        + colour.g() + " " + colour.b() + " " + colour.a());
            }
        }
    }
}
