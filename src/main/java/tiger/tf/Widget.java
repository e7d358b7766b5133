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
    /** {@return the straight colour; its alpha is the widget's full opacity} */
    Rgba colour();

    /**
     * In [0, 1]: 0 is a hard edge, 1 a linear fade all the way from the centre.
     * @return the softness
     */
    double softness();

    /**
     * {@return this widget's opacity at (value, gradient), before compositing with others}
     * @param value the normalized value
     * @param gradient the normalized gradient magnitude
     */
    double opacityAt(double value, double gradient);

    /** {@return the outline in (value, gradient) units, for drawing and picking} */
    Shape outline();

    /** {@return the handle points in (value, gradient) units; their order is the index {@link #withHandle} takes} */
    List<Point2D> handles();

    /**
     * {@return this widget reshaped as dragging handle {@code handle} to (value, gradient) reshapes it}
     * @param handle the index in {@link #handles()}
     * @param value where it is dragged: value
     * @param gradient and gradient magnitude
     */
    Widget withHandle(int handle, double value, double gradient);

    /**
     * {@return this widget moved by (dValue, dGradient)}
     * @param dValue the move along the value axis
     * @param dGradient the move along the gradient axis
     */
    Widget translated(double dValue, double dGradient);

    /**
     * {@return this widget with {@code colour}}
     * @param colour the new straight colour and opacity
     */
    Widget withColour(Rgba colour);

    /**
     * {@return this widget with {@code softness}}
     * @param softness the new softness in [0, 1]
     */
    Widget withSoftness(double softness);
}
