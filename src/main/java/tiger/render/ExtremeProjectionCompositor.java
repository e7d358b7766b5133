package tiger.render;

import java.util.function.DoubleBinaryOperator;

/** Maximum or minimum intensity projection: {@code m = max_k v_k} or {@code min_k v_k}, the fold of the samples. */
final class ExtremeProjectionCompositor extends ProjectionCompositor {
    private final DoubleBinaryOperator extreme;
    private double m;

    /** MIP with {@code Math::max} from −∞, MinIP with {@code Math::min} from +∞. */
    ExtremeProjectionCompositor(RenderSettings settings, DoubleBinaryOperator extreme, double start) {
        super(settings);
        this.extreme = extreme;
        this.m = start;
    }

    @Override
    void add(double v) {
        m = extreme.applyAsDouble(m, v);
    }

    @Override
    double value(int taken, int count) {
        return m;
    }
}
