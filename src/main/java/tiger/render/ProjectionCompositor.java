package tiger.render;

import tiger.math.Rgba;
import tiger.tf.TransferFunctionImage;

/**
 * What the projections share: the ray reduced to one value {@code m}, shown grey with {@code A = 1} without a TF, else
 * as {@code TF(m)} uncorrected (colour {@code c·α}, opacity {@code α}).
 */
abstract class ProjectionCompositor implements Compositor {
    private final TransferFunctionImage tf;

    ProjectionCompositor(RenderSettings settings) {
        tf = settings.transferFunction1D();
    }

    @Override
    public void add(RayIntegrator.Samples samples, int k) {
        add(samples.value(k));
    }

    /** Takes a sample's normalized value. */
    abstract void add(double v);

    /** The ray's value {@code m} after {@code taken} of its {@code count} samples. */
    abstract double value(int taken, int count);

    @Override
    public RayIntegrator.Composite finish(RayIntegrator.Samples samples, int taken) {
        double m = value(taken, samples.count());
        if (tf == null) return new RayIntegrator.Composite(m, m, m, 1, taken);
        Rgba c = tf.lookup1D(m);
        return new RayIntegrator.Composite(c.r() * c.a(), c.g() * c.a(), c.b() * c.a(), c.a(), taken);
    }
}
