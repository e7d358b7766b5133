package tiger.render;

import tiger.math.Rgba;

/** Back-to-front: from the exit point towards the eye, {@code C ← (1 − α')·C + α'·c}, {@code A ← (1 − α')·A + α'}. */
final class BackToFrontCompositor implements Compositor {
    private double r, g, b, a;

    BackToFrontCompositor(RenderSettings settings) {}

    @Override
    public boolean walksBackwards() {
        return true;
    }

    @Override
    public void add(RayIntegrator.Samples samples, int k) {
        Rgba c = samples.piece(k);
        double alpha = c.a();
        r = (1 - alpha) * r + alpha * c.r();
        g = (1 - alpha) * g + alpha * c.g();
        b = (1 - alpha) * b + alpha * c.b();
        a = (1 - alpha) * a + alpha;
    }

    @Override
    public RayIntegrator.Composite finish(RayIntegrator.Samples samples, int taken) {
        return new RayIntegrator.Composite(r, g, b, a, taken);
    }
}
