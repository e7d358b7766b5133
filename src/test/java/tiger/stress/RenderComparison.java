package tiger.stress;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import tiger.render.ImageDifference;
import tiger.render.ImageEvidence;
import tiger.render.ReferenceResult;

/**
 * A GPU frame next to the CPU reference of the same settings (docs/rendering.md section 6), and what every stress case
 * asks of a frame: no NaN or infinity in what the GPU wrote (either would quantize to a black pixel: a seam), a
 * reference that is not all black background (so that agreeing means something), and an 8-bit difference within a
 * tolerance.
 *
 * @param gpuRgb     the GPU's composite before quantization, {@code 3·w·h} floats
 * @param difference the GPU's 8-bit image against the reference's
 */
record RenderComparison(
        String label, BufferedImage gpu, float[] gpuRgb, ReferenceResult reference, ImageDifference difference) {
    /**
     * The tolerance of a frame whose settings the renderer handles as the contract says: the GPU differs from the
     * reference by float32 arithmetic only (sample positions about 1e-7 apart) and by n = ceil(L/Δ) flipping by one
     * on a few pixels, which moves a ray's samples by under half a step (VolumeRendererGLTest's bound).
     */
    static final double CONTRACT_RMSE = ImageEvidence.CONTRACT_RMSE;

    static final int CONTRACT_MAX = ImageEvidence.CONTRACT_MAX;

    static RenderComparison of(String label, BufferedImage gpu, float[] gpuRgb, ReferenceResult reference) {
        return new RenderComparison(label, gpu, gpuRgb, reference, ImageDifference.of(gpu, reference.toImage()));
    }

    /** GPU floats that are NaN or infinite. */
    int nonFinite() {
        int n = 0;
        for (float c : gpuRgb) {
            if (!Float.isFinite(c)) n++;
        }
        return n;
    }

    /** Asserts a finite GPU frame of a non-blank reference within {@link #CONTRACT_RMSE} and {@link #CONTRACT_MAX}. */
    RenderComparison assertMatches() {
        return assertWithin(CONTRACT_RMSE, CONTRACT_MAX);
    }

    /** Asserts a finite GPU frame of a non-blank reference within {@code rmse} and {@code max} (in 1/255). */
    RenderComparison assertWithin(double rmse, int max) {
        assertEquals(0, nonFinite(), label + ": NaN or infinite GPU values");
        assertTrue(
                nonBlackPixels(reference.toImage()) > 0,
                label + ": the reference is all black, so agreeing " + "proves nothing");
        assertTrue(
                difference.rmse() <= rmse && difference.max() <= max,
                () -> this + " exceeds RMSE " + rmse + ", max " + max + "; "
                        + ImageEvidence.write(label, gpu, reference.toImage()));
        return this;
    }

    /** The pixels of {@code img} that are not black (the stress cases' background). */
    static long nonBlackPixels(BufferedImage img) {
        long n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                if ((img.getRGB(x, y) & 0xFFFFFF) != 0) n++;
            }
        }
        return n;
    }

    @Override
    public String toString() {
        return label + ": " + difference;
    }
}
