package tiger.stress;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static tiger.stress.StressVolumes.filled;
import static tiger.volume.VoxelType.FLOAT32;

import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLTestContext;
import tiger.render.GradientSource;
import tiger.render.RenderSettings;
import tiger.render.VolumeField;
import tiger.tf.TransferFunctionImage;
import tiger.volume.GradientVolume;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * Gradients at their extremes, with a 2D TF that is opaque at zero gradient and changes colour with it: regions of
 * zero gradient (nothing may normalize a zero vector), a volume with no gradient at all (gmax = 0), an axis one voxel
 * long, and the box's border, where the central differences clamp to the edge voxels and halve; each with the
 * shader's gradient and the precomputed one against the reference, which evaluates the contract's definition.
 */
@Tag("gl")
class GradientExtremesGLTest {
    private static final int N = 9;
    /** A ramp along x: v = i/8, so |g| = 1/8 inside, 1/16 at the clamped edge voxels, and gmax = 1/8. */
    private static final Volume RAMP = filled(FLOAT32, N, N, N, (i, j, k) -> i).build();

    @Test
    void theReferenceHalvesTheGradientAtTheClampedBorder() {
        VolumeField field = new VolumeField(RAMP, ValueRange.of(RAMP));
        assertEquals(1.0 / 8, field.gradientMagnitude(4.5 / N, 0.5, 0.5), 1e-12);
        assertEquals(1.0 / 16, field.gradientMagnitude(0.5 / N, 0.5, 0.5), 1e-12, "one-sided at the edge voxel");
        assertEquals(
                1.0 / 32,
                field.gradientMagnitude(0, 0.5, 0.5),
                1e-12,
                "half a voxel outside: v(p + 1/9) is halfway to voxel 1, v(p − 1/9) clamps to voxel 0");
        assertEquals(1.0 / 8, field.maxGradientMagnitude(), 1e-12);
    }

    private record Case(String label, Volume volume, RenderSettings settings) {}

    @Test
    void zeroGradientsAndTheBorderMatchTheReferenceWithEitherGradientSource() throws Exception {
        RenderSettings base = RenderSettings.builder(40, 40)
                .transferFunction2D(gradientColours())
                .build();
        List<Case> cases = List.of(
                new Case(
                        "a step: zero gradient on both sides",
                        filled(FLOAT32, 16, 16, 16, (i, j, k) -> i < 8 ? 0 : 1).build(),
                        base),
                new Case(
                        "a constant volume: gmax = 0",
                        filled(FLOAT32, 8, 8, 8, (i, j, k) -> 5).build(),
                        base),
                new Case(
                        "a 1×12×12 plate: no gradient along x",
                        filled(FLOAT32, 1, 12, 12, StressVolumes.random(12, 0, 1, false))
                                .build(),
                        base),
                // straight at the x = 1 face: the first samples lie in the outer half voxel, where the gradient
                // across the face falls to half the edge voxel's
                new Case(
                        "a ramp seen at its border",
                        RAMP,
                        base.toBuilder().camera(StressVolumes.ALONG_X).build()));
        GLTestContext.get().run(gl -> {
            for (Case c : cases) {
                GpuAndReference both = new GpuAndReference(gl, c.volume());
                try {
                    both.renderer().setGradients(gl, GradientVolume.compute(c.volume(), ValueRange.of(c.volume())));
                    System.out.println(both.compare(gl, c.label() + ", shader gradient", c.settings())
                            .assertMatches());
                    RenderSettings pre = c.settings().toBuilder()
                            .gradientSource(GradientSource.PRECOMPUTED)
                            .build();
                    // the texture's gradient vectors, ghost layer included, filter to the definition's
                    System.out.println(both.compare(gl, c.label() + ", precomputed gradient", pre)
                            .assertMatches());
                } finally {
                    both.dispose(gl);
                }
            }
            return null;
        });
    }

    /** Opacity 0.2 at zero gradient rising to 0.8 at gmax; red follows the value, green the gradient magnitude. */
    private static TransferFunctionImage gradientColours() {
        int w = 32, h = 32;
        float[] t = new float[w * h * 4];
        for (int row = 0; row < h; row++) {
            for (int x = 0; x < w; x++) {
                float v = (x + 0.5f) / w, y = (row + 0.5f) / h;
                int at = 4 * (row * w + x);
                t[at] = v;
                t[at + 1] = y;
                t[at + 2] = 0.5f;
                t[at + 3] = 0.2f + 0.6f * y;
            }
        }
        return TransferFunctionImage.fromRgba(w, h, t);
    }
}
