package tiger.render;

import tiger.math.Ray;
import tiger.volume.Volume;

/**
 * The pixels whose ray has {@code L/Δ} so close to an integer that float32 may round {@code n = ceil(L/Δ)} the
 * other way than float64: within a relative 1e-6, about ten float32 ulps of the ray's inputs and slab test. There
 * the GPU takes one sample more or fewer, every sample moves by up to a step, and the pixel may differ from the
 * reference by as much as the discretization error at that step, not by rounding. Such rays are about one in 10⁴.
 */
final class IllConditionedRays {
    private IllConditionedRays() {}

    static boolean[] mask(Volume volume, RenderSettings s) {
        return mask(volume, s, OpaqueSurfaces.NONE);
    }

    /** The same with opaque geometry, whose hit ends a ray's segment (docs/rendering.md section 8). */
    static boolean[] mask(Volume volume, RenderSettings s, OpaqueSurfaces surfaces) {
        VolumeBox box = VolumeBox.of(volume);
        double spacing = s.step() * box.referenceStep();
        boolean[] mask = new boolean[s.width() * s.height()];
        for (int py = 0; py < s.height(); py++) {
            for (int px = 0; px < s.width(); px++) {
                Ray ray = s.camera().ray(px, py, s.width(), s.height());
                int at = py * s.width() + px;
                OpaqueSurfaces.Hit hit = surfaces.hit(ray);
                box.clip(ray, s.clipping()).ifPresent(seg -> {
                    double end = hit == null ? seg.tOut() : Math.min(seg.tOut(), hit.t());
                    double pieces = (end - seg.tIn()) / spacing;
                    mask[at] = Math.abs(pieces - Math.rint(pieces)) < 1e-6 * pieces;
                });
            }
        }
        return mask;
    }

    static int count(boolean[] mask) {
        int n = 0;
        for (boolean b : mask) if (b) n++;
        return n;
    }
}
