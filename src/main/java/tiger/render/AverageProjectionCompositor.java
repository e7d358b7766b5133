package tiger.render;

/** Average intensity projection: {@code m = (1/n)·Σ_k v_k} over the ray's {@code n} samples. */
final class AverageProjectionCompositor extends ProjectionCompositor {
    private double sum;

    AverageProjectionCompositor(RenderSettings settings) {
        super(settings);
    }

    @Override
    void add(double v) {
        sum += v;
    }

    @Override
    double value(int taken, int count) {
        return sum / count;
    }
}
