package tiger.render;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/**
 * Isosurfaces: {@code τ_i} is hit between samples {@code k − 1} and {@code k} when {@code (v_(k−1) < τ_i) ≠ (v_k < τ_i)},
 * at the fraction {@code (τ_i − v_(k−1))/(v_k − v_(k−1))} of the piece between them; hits are composited front to
 * back in order of {@code t} (ties in order of {@code i}), {@code C ← C + (1 − A)·α_i·c'}, {@code A ← A + (1 − A)·α_i},
 * with {@code c'} the surface's colour shaded at the hit when shading is on, stopping once {@code A ≥ t_ert}.
 */
final class IsoSurfaceCompositor implements Compositor {
    private record Hit(double fraction, int surface) {}

    private static final Comparator<Hit> IN_ORDER =
            Comparator.comparingDouble(Hit::fraction).thenComparingInt(Hit::surface);

    private final List<IsoSurface> surfaces;
    private final FrontToBackSum sum;
    private double previous;

    IsoSurfaceCompositor(RenderSettings settings) {
        surfaces = settings.isoSurfaces();
        sum = new FrontToBackSum(settings);
    }

    @Override
    public void add(RayIntegrator.Samples samples, int k) {
        double v = samples.value(k);
        if (k > 0) addHits(samples, k, previous, v);
        previous = v;
    }

    /** The hits between samples {@code k − 1} (value {@code v0}) and {@code k} (value {@code v1}). */
    private void addHits(RayIntegrator.Samples samples, int k, double v0, double v1) {
        List<Hit> hits = new ArrayList<>();
        for (int i = 0; i < surfaces.size(); i++) {
            double tau = surfaces.get(i).value();
            if ((v0 < tau) != (v1 < tau)) hits.add(new Hit((tau - v0) / (v1 - v0), i));
        }
        hits.sort(IN_ORDER);
        for (Hit hit : hits) {
            if (done()) return;
            IsoSurface s = surfaces.get(hit.surface());
            sum.add(
                    samples.shadedAt(k - 1 + hit.fraction(), s.colour()),
                    s.colour().a());
        }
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
