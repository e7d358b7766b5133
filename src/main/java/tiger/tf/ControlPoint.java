package tiger.tf;

import tiger.math.Rgba;

/**
 * A thumb of a {@link TransferFunction1D}: the straight colour and opacity the TF takes at one normalized value.
 *
 * @param position normalized value in [0, 1]
 * @param colour   straight colour, its alpha the opacity per reference step; channels in [0, 1]
 */
public record ControlPoint(double position, Rgba colour) {
    public ControlPoint {
        UnitInterval.require(position, "position");
        UnitInterval.requireColour(colour, "colour");
    }

    public ControlPoint withPosition(double newPosition) { return new ControlPoint(newPosition, colour); }

    public ControlPoint withColour(Rgba newColour) { return new ControlPoint(position, newColour); }
}
