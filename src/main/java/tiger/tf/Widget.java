package tiger.tf;

import java.awt.Shape;
import java.awt.geom.Point2D;
import java.util.List;
import tiger.math.Rgba;

/**
 * One shape of a {@link TransferFunction2D}, drawn over (value, gradient): normalized value across, normalized
 * gradient magnitude up, as the TF image is drawn. Inside the shape the opacity is {@code colour().a()}, falling
 * linearly to 0 at its edge over the share {@link #softness()} of the shape's half-size (see each shape for which
 * edges are soft); outside it is 0.
 *
 * <p>Handles are the points an editor drags to reshape a widget; geometry is in (value, gradient) units, so
 * the model needs no Swing. Widgets are immutable.
 */
public sealed interface Widget permits RectangleWidget, TriangleWidget {
    /** The straight colour; its alpha is the widget's full opacity. */
    Rgba colour();

    /** In [0, 1]: 0 is a hard edge, 1 a linear fade all the way from the centre. */
    double softness();

    /** This widget's opacity at (value, gradient), before compositing with others. */
    double opacityAt(double value, double gradient);

    /** The outline in (value, gradient) units, for drawing and picking. */
    Shape outline();

    /** The handle points in (value, gradient) units; their order is the index {@link #withHandle} takes. */
    List<Point2D> handles();

    /** This widget reshaped as dragging handle {@code handle} to (value, gradient) reshapes it. */
    Widget withHandle(int handle, double value, double gradient);

    /** This widget moved by (dValue, dGradient). */
    Widget translated(double dValue, double dGradient);

    Widget withColour(Rgba colour);

    Widget withSoftness(double softness);
}
