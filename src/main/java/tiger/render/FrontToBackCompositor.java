package tiger.render;

import tiger.math.Rgba;

/** Front-to-back: the samples' corrected opacities composited from the eye outwards ({@link FrontToBackSum}). */
final class FrontToBackCompositor implements Compositor {
    private final FrontToBackSum sum;

    FrontToBackCompositor(RenderSettings settings) {
        sum = new FrontToBackSum(settings);
    }

    @Override
    public void add(RayIntegrator.Samples samples, int k) {
        Rgba c = samples.colour(k);
        sum.add(c, samples.correctedOpacity(c.a()));
    }

    @Override
    public boolean done() {
        return sum.done();
    }

    @Override
    public RayIntegrator.Composite finish(RayIntegrator.Samples samples, int taken) {
        return sum.composite(taken);
    }
}
