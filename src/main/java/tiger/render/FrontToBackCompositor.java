package tiger.render;

import tiger.math.Rgba;

/** Front-to-back: {@code C ← C + (1 − A)·α'·c}, {@code A ← A + (1 − A)·α'} from the eye, stopping once {@code A ≥ t_ert}. */
final class FrontToBackCompositor implements Compositor {
    private final boolean mayStop;
    private final double threshold;
    private double r, g, b, a;

    FrontToBackCompositor(RenderSettings settings) {
        mayStop = settings.earlyTermination();
        threshold = settings.ertThreshold();
    }

    @Override
    public void add(RayIntegrator.Samples samples, int k) {
        Rgba c = samples.colour(k);
        double weight = (1 - a) * samples.correctedOpacity(c.a());
        r += weight * c.r();
        g += weight * c.g();
        b += weight * c.b();
        a += weight;
    }

    @Override
    public boolean done() { return mayStop && a >= threshold; }

    @Override
    public RayIntegrator.Composite finish(RayIntegrator.Samples samples, int taken) {
        return new RayIntegrator.Composite(r, g, b, a, taken);
    }
}
