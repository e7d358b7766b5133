package tiger.tf;

import java.util.ArrayList;
import java.util.List;
import tiger.math.Rgba;

/**
 * A 2D transfer function: {@link Widget}s over (value, gradient), composited at each point as
 * <pre>
 *   α = max_i α_i,    c = Σ_i α_i·c_i / Σ_i α_i    (transparent black where no widget reaches)
 * </pre>
 * The most opaque widget sets the opacity, so overlapping widgets never come out more opaque than either was
 * drawn, and colours mix in proportion to each widget's opacity there, so a faint widget only tints a strong one.
 * The result does not depend on the order; the editor draws and picks in list order, the last on top.
 */
public record TransferFunction2D(List<Widget> widgets) implements TransferFunction {
    /**
     * Copies the widget list, which may be empty (a TF with no opacity anywhere).
     * @param widgets the widgets, bottom first
     */
    public TransferFunction2D {
        widgets = List.copyOf(widgets);
    }

    /**
     * {@return a TF of {@code widgets}}
     * @param widgets the widgets, bottom first
     */
    public static TransferFunction2D of(Widget... widgets) {
        return new TransferFunction2D(List.of(widgets));
    }

    /**
     * {@return this TF with widget {@code index} replaced by {@code widget}}
     * @param index from 0
     * @param widget the replacement
     */
    public TransferFunction2D withWidget(int index, Widget widget) {
        List<Widget> changed = new ArrayList<>(widgets);
        changed.set(index, widget);
        return new TransferFunction2D(changed);
    }

    /**
     * This TF with {@code widget} added on top, at index {@code widgets().size()}.
     * @param widget the new widget
     * @return the changed TF
     */
    public TransferFunction2D withAddedWidget(Widget widget) {
        List<Widget> changed = new ArrayList<>(widgets);
        changed.add(widget);
        return new TransferFunction2D(changed);
    }

    /**
     * {@return this TF without widget {@code index}}
     * @param index from 0
     */
    public TransferFunction2D withoutWidget(int index) {
        List<Widget> changed = new ArrayList<>(widgets);
        changed.remove(index);
        return new TransferFunction2D(changed);
    }

    @Override
    public boolean usesGradient() {
        return true;
    }

    @Override
    public Rgba evaluate(double value, double gradient) {
        double sum = 0, max = 0, r = 0, g = 0, b = 0;
        for (Widget w : widgets) {
            double alpha = w.opacityAt(value, gradient);
            if (alpha == 0) continue;
            Rgba c = w.colour();
            sum += alpha;
            max = Math.max(max, alpha);
            r += alpha * c.r();
            g += alpha * c.g();
            b += alpha * c.b();
        }
        return sum == 0 ? new Rgba(0, 0, 0, 0) : new Rgba(r / sum, g / sum, b / sum, max);
    }
}
