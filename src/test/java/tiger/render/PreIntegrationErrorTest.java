package tiger.render;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import tiger.math.Rgb;
import tiger.tf.TransferFunctionImage;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * Pre-integration's error against the continuous integral (docs/rendering.md section 6), the reference's midpoint
 * rule at step 1/16 standing in for it, where its premise holds: a ramp volume, whose value is linear along every
 * ray inside the box, with the thesis's narrow high band, which the midpoint rule steps over. The errors are RMSE
 * in 1/255 over the unquantized images, so that 8-bit rounding (about 0.3/255 between two images) does not hide
 * them, and without early termination, whose last piece's overshoot differs from step to step. With a linear value
 * pre-integration is exact up to its table, so its error stays at the table's floor (measured 0.048/255 at step 2,
 * 0.054 at 1, 0.067 at 0.5, growing a little with the pieces that each add the table's error; bound 0.1/255) while
 * the midpoint rule's falls with the step (0.75/255 at step 2, 0.26 at 1, 0.059 at 0.5): below a quarter of it at
 * steps 2 and 1.
 * Where the value bends between samples (the Marschner–Lobb signal at step 2) the linear value is the larger
 * error and the midpoint rule can be the more accurate; docs/benchmarks.md's study 2 measures real data.
 */
class PreIntegrationErrorTest {
    private static final int SIZE = 64;

    @Test
    void withALinearValueTheErrorStaysAtTheTablesFloorWhileTheMidpointRulesFalls() {
        Volume ramp = SyntheticVolumes.ramp(48, 48, 48, 0);
        ReferenceRenderer reference = new ReferenceRenderer(ramp);
        TransferFunctionImage band = TransferFunctionPresets.highBand().bake(256);
        RenderSettings.Builder b =
                RenderSettings.builder(SIZE, SIZE).transferFunction1D(band).ertThreshold(1);
        ReferenceResult continuous = reference.render(b.step(1.0 / 16).build());
        StringBuilder report = new StringBuilder();
        for (double step : new double[] {2, 1, 0.5}) {
            double midpoint = rmse(reference.render(b.step(step).build()), continuous);
            double pre = rmse(
                    reference.render(
                            b.classification(Classification.PREINTEGRATED).build()),
                    continuous);
            b.classification(Classification.MIDPOINT);
            report.append(
                    String.format("step %.1f: midpoint %.3f/255, pre-integrated %.3f/255%n", step, midpoint, pre));
            assertTrue(pre < 0.1, "pre-integration's error exceeds the table's floor at step " + step + "\n" + report);
            assertTrue(
                    step < 1 || pre < midpoint / 4,
                    "pre-integration's error is not below a quarter of the midpoint rule's at" + " step " + step + "\n"
                            + report);
        }
        System.out.print(report);
    }

    /** RMSE over all pixels and channels of two unquantized images, in 1/255. */
    private static double rmse(ReferenceResult a, ReferenceResult b) {
        double sum = 0;
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                Rgb p = a.pixel(x, y), q = b.pixel(x, y);
                sum += sq(p.r() - q.r()) + sq(p.g() - q.g()) + sq(p.b() - q.b());
            }
        }
        return 255 * Math.sqrt(sum / (3.0 * SIZE * SIZE));
    }

    private static double sq(double x) {
        return x * x;
    }
}
