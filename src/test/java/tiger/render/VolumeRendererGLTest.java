package tiger.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.GLObjectCounter;
import tiger.core.GLTestContext;
import tiger.tf.TransferFunctionImage;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * The GPU ray caster against the CPU reference at the same settings on the Marschner–Lobb signal (41³, fM = 6,
 * α = 0.25). Tolerances: RMSE ≤ 0.5/255 and max ≤ 3/255. They hold because both follow the contract and differ
 * only by float32 arithmetic: sample positions and opacity-correction exponents to about 1e-7, and texture
 * filtering, which llvmpipe does in float for R16, R32F and the RGBA32F TF. The maximum leaves out the few rays
 * whose n = ceil(L/Δ) float32 cannot decide ({@link IllConditionedRays}); the RMSE counts every pixel.
 */
@Tag("gl")
class VolumeRendererGLTest {
    private static final int SIZE = 256;

    @Test
    void everySchemeMatchesTheReference() throws Exception {
        Volume ml = SyntheticVolumes.marschnerLobb();
        ReferenceRenderer reference = new ReferenceRenderer(ml);
        TransferFunctionImage tf1 = TestTransferFunctions.ramp1D(), tf2 = TestTransferFunctions.boundaries2D();
        StringBuilder report = new StringBuilder();
        GLTestContext.get().run(gl -> {
            int before = GLObjectCounter.of(gl).total();
            VolumeTexture texture = new VolumeTexture(ml);
            texture.upload(gl);
            VolumeRenderer renderer = new VolumeRenderer(gl, texture);
            try {
                for (CompositingMode mode : CompositingMode.values()) {
                    TransferFunctionImage[][] tfs = mode.isProjection()
                            ? new TransferFunctionImage[][] {{null, null}, {tf1, null}}
                            : new TransferFunctionImage[][] {{tf1, null}, {null, tf2}};
                    for (TransferFunctionImage[] tf : tfs) {
                        RenderSettings.Builder b = RenderSettings.builder(SIZE, SIZE)
                                .mode(mode)
                                .isoSurfaces(TestTransferFunctions.isoSurfaces());
                        RenderSettings s =
                                (tf[1] != null ? b.transferFunction2D(tf[1]) : b.transferFunction1D(tf[0])).build();
                        renderer.render(gl, s);
                        BufferedImage gpu = renderer.image(gl);
                        BufferedImage cpu = reference.render(s).toImage();
                        String label = mode.cliName() + (tf[0] != null ? " 1D" : tf[1] != null ? " 2D" : " grey");
                        ImageDifference d =
                                ImageEvidence.assertMatchesReference(label, gpu, cpu, IllConditionedRays.mask(ml, s));
                        report.append(label).append(": ").append(d).append('\n');
                        assertTrue(nonBlank(gpu), label + " rendered nothing");
                    }
                }
            } finally {
                renderer.dispose(gl);
                texture.dispose(gl);
            }
            assertEquals(before, GLObjectCounter.of(gl).total(), "renderer freed every GL object");
            return null;
        });
        System.out.println(report);
    }

    /**
     * Precomputed gradients store the gradient vector at voxel centres, and filtering it is the contract's gradient
     * up to 16-bit quantization, except in the outer half voxel, where the texture clamps to the edge voxel's
     * gradient while the definition differences a clamped and an interpolated value. On Marschner–Lobb, a signal
     * near the grid's Nyquist limit, with a TF whose opacity follows the gradient magnitude, they match the
     * reference as the shader's gradient does (RMSE 0.5/255, max 3/255 over all but the ill-conditioned rays).
     */
    @Test
    void precomputedGradientsMatchTheReference() throws Exception {
        Volume v = SyntheticVolumes.marschnerLobb();
        tiger.volume.GradientVolume g = tiger.volume.GradientVolume.compute(v, tiger.volume.ValueRange.of(v));
        RenderSettings s = RenderSettings.builder(SIZE, SIZE)
                .transferFunction2D(TestTransferFunctions.boundaries2D())
                .gradientSource(GradientSource.PRECOMPUTED)
                .build();
        BufferedImage gpu = GLTestContext.get().call(gl -> {
            VolumeTexture texture = new VolumeTexture(v);
            texture.upload(gl);
            VolumeRenderer renderer = new VolumeRenderer(gl, texture);
            try {
                renderer.setGradients(gl, g);
                renderer.render(gl, s);
                return renderer.image(gl);
            } finally {
                renderer.dispose(gl);
                texture.dispose(gl);
            }
        });
        String label = v + " 2D, precomputed gradients";
        ImageDifference d = ImageEvidence.assertMatchesReference(
                label, gpu, new ReferenceRenderer(v).render(s).toImage(), IllConditionedRays.mask(v, s));
        System.out.println(label + ": " + d);
    }

    /**
     * The statistics target is written only by frames that count their rays: a frame that does not leaves it as the
     * last counted frame wrote it (an exact float comparison of the whole target), refuses to report counts, and
     * shows the same image, bit for bit, as the counted frame of the same settings.
     */
    @Test
    void raysAreCountedOnlyWhenAsked() throws Exception {
        Volume ml = SyntheticVolumes.marschnerLobb();
        WithRenderer.call(ml, (gl, renderer) -> {
            RenderSettings s = RenderSettings.builder(64, 64)
                    .transferFunction1D(TestTransferFunctions.ramp1D())
                    .build();
            RayStatistics counted = renderer.countedFrame(gl, s);
            float[] written = renderer.target().readFloats(gl, 1);
            RenderSettings moved = s.toBuilder()
                    .camera(tiger.math.Camera.defaults().withOrbit(120, -30, 2.5))
                    .build();
            renderer.render(gl, moved);
            BufferedImage uncounted = renderer.image(gl);
            assertArrayEquals(
                    written, renderer.target().readFloats(gl, 1), "an uncounted frame leaves the target as it was");
            assertThrows(IllegalStateException.class, () -> renderer.statistics(gl));
            RayStatistics movedCounts = renderer.countedFrame(gl, moved);
            ImageDifference d = ImageDifference.of(uncounted, renderer.image(gl));
            assertEquals(0, d.max(), "counting changes no pixel: " + d);
            assertTrue(counted.samples() > 0 && movedCounts.samples() > 0, "both frames took samples");
            return null;
        });
    }

    static boolean nonBlank(BufferedImage img) {
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                if ((img.getRGB(x, y) & 0xFFFFFF) != 0) return true;
            }
        }
        return false;
    }
}
