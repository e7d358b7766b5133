package tiger.render;

import java.util.Arrays;
import java.util.stream.IntStream;
import tiger.math.Camera;
import tiger.math.Ray;
import tiger.math.Rgb;
import tiger.volume.Volume;

/**
 * The CPU reference of docs/rendering.md sections 1–5: every pixel's ray integrated in double precision, the ground
 * truth that the GPU renderer, the tests and the benchmarks measure their error against (section 6). Rows are
 * rendered in parallel on the common fork–join pool. The volume's box has the identity model matrix.
 * {@link RenderSettings#gradientSource()} is ignored: the reference always evaluates the gradient's definition.
 */
public final class ReferenceRenderer {
    /**
     * The most samples one ray takes: a ray that needs more at the settings' step is cut into this many longer
     * pieces (the opacity correction keeps their sum the integral). Without a bound a vanishingly small step would
     * ask for billions of samples a ray; GPU drivers bound a shader's work too (llvmpipe ends a fragment's loops after
     * 65 535 iterations in all), so the GPU renderer must take the same bound to agree with the reference.
     */
    public static final int MAX_SAMPLES_PER_RAY = 65_000;

    private final Volume volume;
    private final VolumeBox box;

    /**
     * A reference renderer of {@code volume}; GL-free.
     * @param volume the volume
     */
    public ReferenceRenderer(Volume volume) {
        this.volume = volume;
        this.box = VolumeBox.of(volume);
    }

    /**
     * Renders one image. Each call copies the voxels into a float field at the settings' value range (and, with a
     * 2D TF, scans it once for {@code gmax}) before the rays; calls may run concurrently.
     * @param settings the settings
     * @return the unquantized image and its sample count
     */
    public ReferenceResult render(RenderSettings settings) {
        return render(settings, OpaqueSurfaces.NONE);
    }

    /**
     * Renders one image with opaque geometry (docs/rendering.md section 8): each ray ends where it meets a surface,
     * and that surface's colour is the pixel's background; the pixel is then opaque (its alpha 1). Otherwise as
     * {@link #render(RenderSettings)}.
     * @param settings the settings
     * @param surfaces the geometry, asked once per pixel
     * @return the unquantized image and its sample count
     */
    public ReferenceResult render(RenderSettings settings, OpaqueSurfaces surfaces) {
        int w = settings.width(), h = settings.height();
        RayIntegrator integrator = new RayIntegrator(settings, box, new VolumeField(volume, settings.rangeFor(volume)));
        Camera camera = settings.camera();
        Rgb background = settings.background();
        double[] rgba = new double[w * h * 4];
        long[] rowSamples = new long[h];
        IntStream.range(0, h).parallel().forEach(py -> {
            for (int px = 0; px < w; px++) {
                Ray ray = camera.ray(px, py, w, h);
                double j = settings.jitter() ? JitterHash.offset(px, py, settings.seed()) : 0.5;
                OpaqueSurfaces.Hit hit = surfaces.hit(ray);
                RayIntegrator.Composite c =
                        integrator.integrate(ray, j, hit == null ? Double.POSITIVE_INFINITY : hit.t());
                Rgb b = hit == null ? background : hit.colour();
                int at = (py * w + px) * 4;
                rgba[at] = c.r() + (1 - c.alpha()) * b.r();
                rgba[at + 1] = c.g() + (1 - c.alpha()) * b.g();
                rgba[at + 2] = c.b() + (1 - c.alpha()) * b.b();
                rgba[at + 3] = hit == null ? c.alpha() : 1; // over opaque geometry the pixel is opaque
                rowSamples[py] += c.samples();
            }
        });
        return new ReferenceResult(w, h, rgba, Arrays.stream(rowSamples).sum());
    }
}
