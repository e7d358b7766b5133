package tiger.tf;

import tiger.math.Rgba;

/**
 * A thumb of a {@link TransferFunction1D}: the straight colour and opacity the TF takes at one normalized value.
 *
 * @param position normalized value in [0, 1]
 * @param colour   straight colour, its alpha the opacity per reference step; channels in [0, 1]
 */
public record ControlPoint(double position, Rgba colour) {
    /**
     * Checks that the position and the colour channels lie in [0, 1].
     * @param position the value in [0, 1] where the point sits
     * @param colour straight colour and opacity, channels in [0, 1]
     */
    public ControlPoint {
        UnitInterval.require(position, "position");
        UnitInterval.requireColour(colour, "colour");
    }

    /**
     * {@return this point moved to {@code newPosition}, its colour kept}
     * @param newPosition the new position in [0, 1]
     */
    public ControlPoint withPosition(double newPosition) {
        return new ControlPoint(newPosition, colour);
    }

    /**
     * {@return this point with {@code newColour}, its position kept}
     * @param newColour the new straight colour and opacity
     */
    public ControlPoint withColour(Rgba newColour) {
        return new ControlPoint(position, newColour);
    }
}
