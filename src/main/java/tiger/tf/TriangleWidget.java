package tiger.tf;

import java.awt.Shape;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.util.List;
import tiger.math.Rgba;

/**
 * Kniss's triangle (Kniss, Kindlmann and Hansen, IEEE Visualization 2001): apex at value {@code apex} on the
 * zero-gradient bottom edge, widening linearly to {@code width} at gradient magnitude {@code height}. Samples on a
 * blurred boundary have values spread around the boundary value in proportion to their gradient magnitude, so the
 * triangle picks a boundary at every steepness while leaving homogeneous regions (low gradient) clear. The two
 * slanted edges are soft, over {@code softness} of the half-width at each height; the top edge is hard.
 *
 * @param apex   value of the apex, at gradient 0
 * @param width  full width at the top, at least 0
 * @param height gradient magnitude of the top edge, at least 0
 */
public record TriangleWidget(double apex, double width, double height, Rgba colour, double softness) implements Widget {
    /**
     * Checks the apex, width and height (finite, not negative), the colour and the softness.
     * @param apex the value of the bottom vertex, at gradient magnitude 0
     * @param width the top edge's width in value units
     * @param height the top edge's gradient magnitude
     * @param colour straight colour; its alpha the full opacity
     * @param softness in [0, 1]
     */
    public TriangleWidget {
        UnitInterval.requireFinite(apex, "apex");
        if (!(width >= 0) || !(height >= 0) || Double.isInfinite(width) || Double.isInfinite(height)) {
            throw new IllegalArgumentException(
                    "triangle width and height must be finite and >= 0, got " + width + ", " + height);
        }
        UnitInterval.requireColour(colour, "colour");
        UnitInterval.require(softness, "softness");
    }

    @Override
    public double opacityAt(double value, double gradient) {
        if (gradient < 0 || gradient > height || height == 0) return 0;
        double halfWidth = width / 2 * (gradient / height);
        double inward = halfWidth - Math.abs(value - apex);
        if (inward < 0) return 0;
        return colour.a() * SoftEdge.ramp(inward, halfWidth, softness);
    }

    @Override
    public Shape outline() {
        Path2D.Double path = new Path2D.Double();
        path.moveTo(apex, 0);
        path.lineTo(apex + width / 2, height);
        path.lineTo(apex - width / 2, height);
        path.closePath();
        return path;
    }

    /** The top-left and the top-right corner; the apex moves with the whole triangle. */
    @Override
    public List<Point2D> handles() {
        return List.of(new Point2D.Double(apex - width / 2, height), new Point2D.Double(apex + width / 2, height));
    }

    /** Either top corner sets the height and, symmetrically about the apex, the width. */
    @Override
    public TriangleWidget withHandle(int handle, double value, double gradient) {
        return new TriangleWidget(apex, 2 * Math.abs(value - apex), Math.max(0, gradient), colour, softness);
    }

    /** Moves the apex along the bottom edge; {@code dGradient} is ignored, as the apex stays at gradient 0. */
    @Override
    public TriangleWidget translated(double dValue, double dGradient) {
        return new TriangleWidget(apex + dValue, width, height, colour, softness);
    }

    @Override
    public TriangleWidget withColour(Rgba newColour) {
        return new TriangleWidget(apex, width, height, newColour, softness);
    }

    @Override
    public TriangleWidget withSoftness(double newSoftness) {
        return new TriangleWidget(apex, width, height, colour, newSoftness);
    }
}
