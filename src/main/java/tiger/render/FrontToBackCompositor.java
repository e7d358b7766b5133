package tiger.render;

import tiger.math.Rgba;

/** Front-to-back: the pieces' colours and opacities ({@link RayIntegrator.Samples#piece}) composited from the eye outwards ({@link FrontToBackSum}). */
final class FrontToBackCompositor implements Compositor {
    private final FrontToBackSum sum;

    FrontToBackCompositor(RenderSettings settings) {
        sum = new FrontToBackSum(settings);
    }

    @Override
    public void add(RayIntegrator.Samples samples, int k) {
        Rgba c = samples.piece(k);
        sum.add(c, c.a());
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
