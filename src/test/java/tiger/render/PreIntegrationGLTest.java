package tiger.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.tf.TransferFunctionImage;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * The GPU's pre-integrated composite against the CPU reference's at the same settings on the Marschner–Lobb signal:
 * both read a table integrated in double, the GPU its float32 copy through the texture's linear filter, so they
 * differ by float rounding only and take the ray caster's bounds (RMSE ≤ 0.5/255, max ≤ 3/255; on llvmpipe 0.05
 * and 1, {@link ImageEvidence}), the ill-conditioned rays left out of the maximum. Empty-space skipping of pieces
 * must change nothing, bit for bit in float.
 */
@Tag("gl")
class PreIntegrationGLTest {
    private static final int SIZE = 128;

    @Test
    void gpuMatchesTheReferenceInBothOrdersAndSteps() throws Exception {
        Volume ml = SyntheticVolumes.marschnerLobb();
        ReferenceRenderer reference = new ReferenceRenderer(ml);
        TransferFunctionImage band = TransferFunctionPresets.middleBand().bake(256);
        StringBuilder report = new StringBuilder();
        WithRenderer.call(ml, (gl, renderer) -> {
            for (CompositingMode mode :
                    new CompositingMode[] {CompositingMode.FRONT_TO_BACK, CompositingMode.BACK_TO_FRONT}) {
                for (TransferFunctionImage tf : new TransferFunctionImage[] {band, TestTransferFunctions.ramp1D()}) {
                    for (double step : new double[] {0.5, 2}) {
                        RenderSettings s = settings(tf, step).mode(mode).build();
                        renderer.render(gl, s);
                        BufferedImage gpu = renderer.image(gl);
                        String label =
                                "preintegrated " + mode.cliName() + " step " + step + (tf == band ? " band" : " ramp");
                        ImageDifference d = ImageEvidence.assertMatchesReference(
                                label, gpu, reference.render(s).toImage(), IllConditionedRays.mask(ml, s));
                        assertTrue(renderer.variant().preIntegrated(), label + " used the pre-integrated variant");
                        report.append(label).append(": ").append(d).append('\n');
                    }
                }
            }
            return null;
        });
        System.out.print(report);
    }

    /**
     * A constant medium, where pre-integration and the midpoint rule are both exact: the GPU's pre-integrated image is
     * the reference's midpoint image at the same step, to the ray caster's rounding (llvmpipe's bound). Its pieces are
     * the table's {@code Δ} but each ray's last, which ends at the exit point; composited at full length, that piece
     * would add up to a piece too many a ray (measured without the shortening: RMSE 4.0/255, max 15 at step 3).
     */
    @Test
    void aConstantMediumIsExactUpToTheExitPoint() throws Exception {
        Volume cube = SyntheticVolumes.constant(32, 32, 32, 0);
        ReferenceRenderer reference = new ReferenceRenderer(cube);
        TransferFunctionImage medium = TestTransferFunctions.constant(1, 0.8f, 0.5f, 0.02f);
        StringBuilder report = new StringBuilder();
        WithRenderer.call(cube, (gl, renderer) -> {
            for (CompositingMode mode :
                    new CompositingMode[] {CompositingMode.FRONT_TO_BACK, CompositingMode.BACK_TO_FRONT}) {
                for (double step : new double[] {3, 1.5}) {
                    RenderSettings s =
                            settings(medium, step).mode(mode).ertThreshold(1).build();
                    renderer.render(gl, s);
                    RenderSettings midpoint = s.toBuilder()
                            .classification(Classification.MIDPOINT)
                            .build();
                    String label = "constant medium, preintegrated " + mode.cliName() + " step " + step;
                    ImageDifference d = ImageEvidence.assertMatchesReference(
                            label,
                            renderer.image(gl),
                            reference.render(midpoint).toImage(),
                            IllConditionedRays.mask(cube, s));
                    report.append(label).append(": ").append(d).append('\n');
                }
            }
            return null;
        });
        System.out.print(report);
    }

    /**
     * Distance from the centre: the high band lies in the box's eight corners, which make the occupied box the whole
     * box, and leaves the blocks between them empty, so pieces leap; the picture is the one without leaps, bit for bit, in both walking directions and at a step that crosses
     * a block in a few pieces.
     */
    @Test
    void skippingPiecesChangesNothing() throws Exception {
        Volume shell = SyntheticVolumes.generate(48, 48, 48, (i, j, k) ->
                (float) Math.sqrt((i - 23.5) * (i - 23.5) + (j - 23.5) * (j - 23.5) + (k - 23.5) * (k - 23.5)));
        TransferFunctionImage band = TransferFunctionPresets.highBand().bake(256);
        WithRenderer.call(shell, (gl, renderer) -> {
            for (CompositingMode mode :
                    new CompositingMode[] {CompositingMode.FRONT_TO_BACK, CompositingMode.BACK_TO_FRONT}) {
                for (double step : new double[] {0.5, 1.5}) {
                    RenderSettings s = settings(band, step).mode(mode).build();
                    RayStatistics leaping = renderer.countedFrame(gl, s);
                    assertTrue(
                            renderer.variant().emptySpaceSkipping() && leaping.leaps() > 0,
                            "the band leaps: " + renderer.variant() + " " + leaping);
                    float[] skipped = renderer.rgb(gl);
                    double sum = 0;
                    for (float v : skipped) sum += v;
                    assertTrue(sum > 1, "the corners show");
                    renderer.render(gl, s.toBuilder().skipEmptySpace(false).build());
                    assertTrue(!renderer.variant().emptySpaceSkipping());
                    assertArrayEquals(renderer.rgb(gl), skipped, mode.cliName() + " step " + step);
                }
            }
            return null;
        });
    }

    private static RenderSettings.Builder settings(TransferFunctionImage tf, double step) {
        return RenderSettings.builder(SIZE, SIZE)
                .transferFunction1D(tf)
                .step(step)
                .classification(Classification.PREINTEGRATED);
    }
}
