package tiger.render;

import java.util.Optional;
import tiger.math.Ray;
import tiger.math.Rgba;
import tiger.math.Vec3;
import tiger.tf.TransferFunctionImage;

/**
 * Integrates one ray through the volume as docs/rendering.md sections 4–5 and 8 say, in double precision: clip to the
 * box, the crop box and the clip planes, end it at opaque geometry, cut the segment into
 * {@code n = min(ceil(L/Δ), N_max)} pieces of {@code Δ' = L/n} ({@link ReferenceRenderer#MAX_SAMPLES_PER_RAY}),
 * sample at {@code t_in + (k + j)·Δ'}, classify,
 * correct opacity by {@code α' = 1 − (1 − α)^(Δ'/δ)}; or, pre-integrated ({@link Classification}), take each piece's
 * colour and opacity from a {@link PreIntegrationTable} of its own, in double, at the values sampled at the piece's two
 * ends ({@code j = 0}, {@code n + 1} samples), the pieces of the table's {@code Δ} but the last, which ends at
 * {@code t_out}, as the GPU does from the same table in float. The walk is written once: it hands the samples, in the order the
 * scheme asks for, to the scheme's {@link Compositor} until that is done. The result is premultiplied colour and
 * opacity before the background, which the renderer adds. Immutable and safe to share between threads.
 */
final class RayIntegrator {
    /** Premultiplied colour {@code C}, opacity {@code A} and the number of samples taken along one ray. */
    record Composite(double r, double g, double b, double alpha, int samples) {
        static final Composite EMPTY = new Composite(0, 0, 0, 0, 0);
    }

    private final RenderSettings settings;
    private final VolumeBox box;
    private final VolumeField field;
    private final TransferFunctionImage tf1D, tf2D;
    private final double maxGradient;
    private final PreIntegrationTable table; // null for the midpoint rule

    /** Prepares for the settings; with a 2D TF this scans the volume once for {@code gmax}. */
    RayIntegrator(RenderSettings settings, VolumeBox box, VolumeField field) {
        this.settings = settings;
        this.box = box;
        this.field = field;
        this.tf1D = settings.transferFunction1D();
        this.tf2D = settings.transferFunction2D();
        this.maxGradient = settings.transferFunction2D() != null ? field.maxGradientMagnitude() : 0;
        if (settings.isPreIntegrated()) PreIntegrationTable.requireFewEnoughPieces(box, settings.step());
        this.table = settings.isPreIntegrated() ? PreIntegrationTable.of(tf1D, settings.step()) : null;
    }

    /**
     * Composites the ray up to {@code tEnd} (where opaque geometry begins; infinite for none), its samples offset by
     * {@code j ∈ [0, 1)} within their pieces (½ is the midpoint rule; pre-integration samples the pieces' ends
     * instead, whatever {@code j}). A segment the geometry leaves no longer than
     * the grazing length shows the background, as one the box leaves so short does.
     */
    Composite integrate(Ray ray, double j, double tEnd) {
        Optional<VolumeBox.Segment> clipped = box.clip(ray, settings.clipping());
        if (clipped.isEmpty()) return Composite.EMPTY;
        VolumeBox.Segment segment = clipped.get();
        if (tEnd < segment.tOut()) {
            if (!(tEnd - segment.tIn() > box.grazingLength())) return Composite.EMPTY;
            segment = new VolumeBox.Segment(segment.tIn(), tEnd);
        }
        double spacing = settings.step() * box.referenceStep(), length = segment.length();
        int n = (int) Math.min(Math.ceil(length / spacing), ReferenceRenderer.MAX_SAMPLES_PER_RAY);
        Samples samples = table != null
                ? new Samples(ray, segment.tIn(), spacing, 0, n, length)
                : new Samples(ray, segment.tIn(), length / n, j, n, length);
        Compositor compositor = settings.mode().compositor(settings);
        boolean backwards = compositor.walksBackwards();
        int taken = 0;
        while (taken < n && !compositor.done()) {
            compositor.add(samples, backwards ? n - 1 - taken : taken);
            taken++;
        }
        return compositor.finish(samples, taken);
    }

    /**
     * The {@code count} samples {@code t_in + (k + offset)·piece} of one clipped ray of {@code length}, {@code k} from
     * the eye, sample {@code count} (pre-integration's last end) at its exit point, with what the compositors read
     * at them.
     */
    final class Samples {
        private final Ray ray;
        private final double tIn, piece, offset, exponent, length;
        private final int count;

        private Samples(Ray ray, double tIn, double piece, double offset, int count, double length) {
            this.ray = ray;
            this.tIn = tIn;
            this.piece = piece;
            this.offset = offset;
            this.count = count;
            this.length = length;
            this.exponent = piece / box.referenceStep();
        }

        int count() {
            return count;
        }

        /** The normalized value at sample {@code k}. */
        double value(int k) {
            Vec3 p = box.toTexture(world(k));
            return field.value(p.x(), p.y(), p.z());
        }

        /** The TF colour (straight) and opacity at sample {@code k}, shaded when the settings ask for it. */
        Rgba colour(int k) {
            return classify(world(k), ray.direction());
        }

        /**
         * Colour {@code c} at fractional sample index {@code index} (between samples, where an isosurface is hit),
         * shaded there when the settings ask for it.
         */
        Rgba shadedAt(double index, Rgba c) {
            if (!settings.isShaded()) return c;
            Vec3 p = box.toTexture(world(index));
            return shaded(c, field.gradient(p.x(), p.y(), p.z()), ray.direction());
        }

        /**
         * The colour (straight) and opacity piece {@code k} adds: the midpoint sample's TF colour with its opacity
         * corrected to {@code Δ'}, or, pre-integrated, the table's piece from sample {@code k} to {@code k + 1}
         * (the last one ending at the exit point).
         */
        Rgba piece(int k) {
            if (table != null) {
                return table.piece(value(k), value(k + 1), k == count - 1 ? length / piece - k : 1);
            }
            Rgba c = colour(k);
            return new Rgba(c.r(), c.g(), c.b(), correctedOpacity(c.a()));
        }

        /** Opacity correction: the TF's {@code α} is per reference step {@code δ}; a piece is {@code Δ'}. */
        private double correctedOpacity(double alpha) {
            return 1 - Math.pow(1 - alpha, exponent);
        }

        private Vec3 world(double k) {
            return ray.at(tIn + (k >= count ? length : (k + offset) * piece)); // pre-integration's last end: t_out
        }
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
        return settings.isShaded() ? shaded(c, g, direction) : c;
    }

    /** Colour {@code c} shaded for gradient {@code g} and a ray running along {@code direction}. */
    private Rgba shaded(Rgba c, double[] g, Vec3 direction) {
        double d = Shading.facing(box.normal(g), direction.times(-1));
        if (d < 0) return c;
        Shading s = settings.shading();
        return new Rgba(s.shade(c.r(), d), s.shade(c.g(), d), s.shade(c.b(), d), c.a());
    }
}
