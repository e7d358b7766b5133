package tiger.render;

import java.util.Optional;
import tiger.math.Ray;
import tiger.math.Rgba;
import tiger.math.Vec3;
import tiger.tf.TransferFunctionImage;

/**
 * Integrates one ray through the volume as RENDER_CONTRACT sections 4–5 say, in double precision: clip to the box,
 * cut the segment into {@code n = min(ceil(L/Δ), N_max)} pieces of {@code Δ' = L/n}
 * ({@link ReferenceRenderer#MAX_SAMPLES_PER_RAY}), sample at {@code t_in + (k + j)·Δ'},
 * classify, correct opacity by {@code α' = 1 − (1 − α)^(Δ'/δ)} and composite by the settings' scheme. The
 * result is premultiplied colour and opacity before the background, which the renderer adds. Immutable and safe
 * to share between threads.
 */
final class RayIntegrator {
    /** Premultiplied colour {@code C}, opacity {@code A} and the number of samples taken along one ray. */
    record Composite(double r, double g, double b, double alpha, int samples) {
        static final Composite EMPTY = new Composite(0, 0, 0, 0, 0);
    }

    /** The {@code count} sample points {@code t_in + (k + offset)·piece} of a clipped ray. */
    private record Samples(Ray ray, double tIn, double piece, double offset, int count) {
        Vec3 world(int k) { return ray.at(tIn + (k + offset) * piece); }
    }

    private final RenderSettings settings;
    private final VolumeBox box;
    private final VolumeField field;
    private final TransferFunctionImage tf1D, tf2D;
    private final double maxGradient;
    private final Vec3 voxelSize;

    /** Prepares for the settings; with a 2D TF this scans the volume once for {@code gmax}. */
    RayIntegrator(RenderSettings settings, VolumeBox box, VolumeField field) {
        this.settings = settings;
        this.box = box;
        this.field = field;
        this.tf1D = settings.transferFunction1D();
        this.tf2D = settings.transferFunction2D();
        this.maxGradient = settings.transferFunction2D() != null ? field.maxGradientMagnitude() : 0;
        Vec3 h = box.halfSize();
        this.voxelSize = new Vec3(2 * h.x() / field.nx(), 2 * h.y() / field.ny(), 2 * h.z() / field.nz());
    }

    /** Composites the ray, its samples offset by {@code j ∈ [0, 1)} within their pieces (½ is the midpoint rule). */
    Composite integrate(Ray ray, double j) {
        Optional<VolumeBox.Segment> clipped = box.clip(ray);
        if (clipped.isEmpty()) return Composite.EMPTY;
        VolumeBox.Segment segment = clipped.get();
        int n = (int) Math.min(Math.ceil(segment.length() / (settings.step() * box.referenceStep())),
                ReferenceRenderer.MAX_SAMPLES_PER_RAY);
        Samples samples = new Samples(ray, segment.tIn(), segment.length() / n, j, n);
        switch (settings.mode()) {
            case FRONT_TO_BACK: return frontToBack(samples);
            case BACK_TO_FRONT: return backToFront(samples);
            default: return project(samples);
        }
    }

    private Composite frontToBack(Samples samples) {
        double exponent = samples.piece() / box.referenceStep();
        boolean mayStop = settings.earlyTermination();
        double r = 0, g = 0, b = 0, a = 0;
        int k = 0;
        while (k < samples.count()) {
            Rgba c = classify(samples.world(k++), samples.ray().direction());
            double weight = (1 - a) * correctedOpacity(c.a(), exponent);
            r += weight * c.r();
            g += weight * c.g();
            b += weight * c.b();
            a += weight;
            if (mayStop && a >= settings.ertThreshold()) break;
        }
        return new Composite(r, g, b, a, k);
    }

    private Composite backToFront(Samples samples) {
        double exponent = samples.piece() / box.referenceStep();
        double r = 0, g = 0, b = 0, a = 0;
        for (int k = samples.count() - 1; k >= 0; k--) {
            Rgba c = classify(samples.world(k), samples.ray().direction());
            double alpha = correctedOpacity(c.a(), exponent);
            r = (1 - alpha) * r + alpha * c.r();
            g = (1 - alpha) * g + alpha * c.g();
            b = (1 - alpha) * b + alpha * c.b();
            a = (1 - alpha) * a + alpha;
        }
        return new Composite(r, g, b, a, samples.count());
    }

    /** MIP, AIP or MinIP: one value {@code m}, grey and opaque without a TF, else {@code TF(m)} uncorrected. */
    private Composite project(Samples samples) {
        double max = Double.NEGATIVE_INFINITY, min = Double.POSITIVE_INFINITY, sum = 0;
        for (int k = 0; k < samples.count(); k++) {
            Vec3 p = box.toTexture(samples.world(k));
            double v = field.value(p.x(), p.y(), p.z());
            max = Math.max(max, v);
            min = Math.min(min, v);
            sum += v;
        }
        double m;
        switch (settings.mode()) {
            case MIP: m = max; break;
            case MINIP: m = min; break;
            case AIP: m = sum / samples.count(); break;
            default: throw new AssertionError(settings.mode());
        }
        if (tf1D == null) return new Composite(m, m, m, 1, samples.count());
        Rgba c = tf1D.lookup1D(m);
        return new Composite(c.r() * c.a(), c.g() * c.a(), c.b() * c.a(), c.a(), samples.count());
    }

    /**
     * The TF colour and opacity at a world point, 1D at {@code v} or 2D at {@code (v, |g|/gmax)}, shaded when the
     * settings ask for it, for a ray running along {@code direction}.
     */
    private Rgba classify(Vec3 world, Vec3 direction) {
        Vec3 p = box.toTexture(world);
        double v = field.value(p.x(), p.y(), p.z());
        if (tf2D == null && !settings.isShaded()) return tf1D.lookup1D(v);
        double[] g = field.gradient(p.x(), p.y(), p.z());
        Rgba c;
        if (tf2D == null) {
            c = tf1D.lookup1D(v);
        } else {
            double y = maxGradient > 0 ? Math.sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]) / maxGradient : 0;
            c = tf2D.lookup2D(v, y);
        }
        if (!settings.isShaded()) return c;
        double d = Shading.facing(g[0], g[1], g[2], voxelSize, direction.times(-1));
        if (d < 0) return c;
        Shading s = settings.shading();
        return new Rgba(s.shade(c.r(), d), s.shade(c.g(), d), s.shade(c.b(), d), c.a());
    }

    /** Opacity correction: the TF's {@code α} is per reference step {@code δ}; a piece is {@code exponent·δ}. */
    private static double correctedOpacity(double alpha, double exponent) {
        return 1 - Math.pow(1 - alpha, exponent);
    }
}
