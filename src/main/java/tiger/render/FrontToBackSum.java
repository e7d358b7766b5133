package tiger.render;

import tiger.math.Rgba;

/**
 * What the front-to-back schemes share: {@code C ← C + (1 − A)·α·c}, {@code A ← A + (1 − A)·α} from the eye outwards,
 * and early termination once {@code A ≥ t_ert} (the thesis tested the sample's opacity, which never stops on faint
 * material).
 */
final class FrontToBackSum {
    private final boolean mayStop;
    private final double threshold;
    private double r, g, b, a;

    FrontToBackSum(RenderSettings settings) {
        mayStop = settings.earlyTermination();
        threshold = settings.ertThreshold();
    }

    /** Composites straight colour {@code c} with opacity {@code alpha} behind what is there. */
    void add(Rgba c, double alpha) {
        double weight = (1 - a) * alpha;
        r += weight * c.r();
        g += weight * c.g();
        b += weight * c.b();
        a += weight;
    }

    boolean done() {
        return mayStop && a >= threshold;
    }

    RayIntegrator.Composite composite(int taken) {
        return new RayIntegrator.Composite(r, g, b, a, taken);
    }
}
