package tiger.tf;

import java.awt.Shape;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.util.List;
import tiger.math.Rgba;

/**
 * A rectangle of (value, gradient): a value range at a range of gradient magnitudes, such as a material's interior
 * (low gradient) or only its boundaries (high gradient). All four edges are soft, each over {@code softness} of the
 * half-width or half-height across it. Coordinates may leave [0, 1]; only the part inside is ever looked up.
 *
 * @param left   smallest value
 * @param bottom smallest gradient magnitude
 * @param right  largest value, at least {@code left}
 * @param top    largest gradient magnitude, at least {@code bottom}
 */
public record RectangleWidget(double left, double bottom, double right, double top, Rgba colour, double softness)
        implements Widget {
    /**
     * Checks the corners (finite, ordered), the colour and the softness.
     * @param left the lowest value
     * @param bottom the lowest gradient magnitude
     * @param right the highest value
     * @param top the highest gradient magnitude
     * @param colour straight colour; its alpha the full opacity
     * @param softness in [0, 1]
     */
    public RectangleWidget {
        UnitInterval.requireFinite(left, "left");
        UnitInterval.requireFinite(bottom, "bottom");
        UnitInterval.requireFinite(right, "right");
        UnitInterval.requireFinite(top, "top");
        if (right < left || top < bottom) {
            throw new IllegalArgumentException("rectangle needs left <= right and bottom <= top, got [" + left + ", "
                    + right + "] x [" + bottom + ", " + top + "]");
        }
        UnitInterval.requireColour(colour, "colour");
        UnitInterval.require(softness, "softness");
    }

    /**
     * The rectangle spanned by two opposite corners given in any order.
     * @param value0 one corner's value
     * @param gradient0 its gradient magnitude
     * @param value1 the opposite corner's value
     * @param gradient1 its gradient magnitude
     * @param colour straight colour; its alpha the full opacity
     * @param softness in [0, 1]
     * @return the rectangle
     */
    public static RectangleWidget spanning(
            double value0, double gradient0, double value1, double gradient1, Rgba colour, double softness) {
        return new RectangleWidget(
                Math.min(value0, value1),
                Math.min(gradient0, gradient1),
                Math.max(value0, value1),
                Math.max(gradient0, gradient1),
                colour,
                softness);
    }

    @Override
    public double opacityAt(double value, double gradient) {
        if (value < left || value > right || gradient < bottom || gradient > top) return 0;
        double across = SoftEdge.ramp(Math.min(value - left, right - value), (right - left) / 2, softness);
        double up = SoftEdge.ramp(Math.min(gradient - bottom, top - gradient), (top - bottom) / 2, softness);
        return colour.a() * Math.min(across, up);
    }

    @Override
    public Shape outline() {
        return new Rectangle2D.Double(left, bottom, right - left, top - bottom);
    }

    /** Corners counter-clockwise from bottom-left: (left, bottom), (right, bottom), (right, top), (left, top). */
    @Override
    public List<Point2D> handles() {
        return List.of(
                new Point2D.Double(left, bottom),
                new Point2D.Double(right, bottom),
                new Point2D.Double(right, top),
                new Point2D.Double(left, top));
    }

    /** Moves one corner; the opposite corner stays, and dragging past it flips the rectangle. */
    @Override
    public RectangleWidget withHandle(int handle, double value, double gradient) {
        Point2D opposite = handles().get((handle + 2) % 4);
        return spanning(opposite.getX(), opposite.getY(), value, gradient, colour, softness);
    }

    @Override
    public RectangleWidget translated(double dValue, double dGradient) {
        return new RectangleWidget(
                left + dValue, bottom + dGradient, right + dValue, top + dGradient, colour, softness);
    }

    @Override
    public RectangleWidget withColour(Rgba newColour) {
        return new RectangleWidget(left, bottom, right, top, newColour, softness);
    }

    @Override
    public RectangleWidget withSoftness(double newSoftness) {
        return new RectangleWidget(left, bottom, right, top, colour, newSoftness);
    }
}
