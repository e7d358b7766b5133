package tiger.stress;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static tiger.render.CompositingMode.BACK_TO_FRONT;
import static tiger.render.CompositingMode.FRONT_TO_BACK;
import static tiger.stress.CompositingEmulator.Storage.FLOAT16;
import static tiger.stress.CompositingEmulator.Storage.FLOAT16_TOWARD_ZERO;
import static tiger.stress.CompositingEmulator.Storage.FLOAT32;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import tiger.render.CompositingMode;

/**
 * The accumulated-error study: how far the compositing recurrences drift from {@code 1 − (1 − α')^n} as one medium
 * is cut into more and more samples, front to back and back to front, with the running opacity kept in float32 or
 * float16 (rounded to nearest, or toward zero as llvmpipe writes half-float targets). Each row composites
 * {@value #MEDIA} media of optical depth τ from 0.8 to 1.2 (opacity 0.55 to 0.70) as n samples of
 * {@code α' = 1 − e^(−τ/n)} and reports the largest error, for float16 over both orders (they compute the same A up
 * to a float32 rounding, which the float16 store absorbs but for an ulp now and then). docs/stability.md shows the
 * table next to the GPU's own numbers (OpacityExtremesGLTest).
 */
class AccumulationErrorTest {
    private static final int[] SAMPLE_COUNTS = {1 << 7, 1 << 10, 1 << 13, 1 << 15, 1 << 17, 1 << 20};
    private static final int MEDIA = 16;
    private static final double ONE_LEVEL = 1 / 255.0;

    /** The largest |error| over the media for n samples: float32 per order, float16 over both orders. */
    private record Row(int n, double ftb32, double btf32, double half, double halfTowardZero) {
        @Override
        public String toString() {
            return String.format("| %,9d | %.1e | %.1e | %.1e | %.1e |", n, ftb32, btf32, half, halfTowardZero);
        }
    }

    @Test
    void halfFloatRoundingIsBinary16() {
        assertEquals(1f, CompositingEmulator.toHalf(1 - 1e-4f), "1 − 1e-4 is closer to 1 than to 1 − 2^-11");
        assertEquals(1f, CompositingEmulator.toHalf(1 + 0x1p-11f), "a tie rounds to the even neighbour");
        assertEquals(1 + 0x1p-9f, CompositingEmulator.toHalf(1 + 0x1.8p-10f), "a tie rounds to the even neighbour");
        assertEquals(65504f, CompositingEmulator.toHalf(65519f));
        assertEquals(Float.POSITIVE_INFINITY, CompositingEmulator.toHalf(65520f));
        assertEquals(0x1p-24f, CompositingEmulator.toHalf(0x1.4p-24f), "the smallest subnormal");
        assertEquals(0f, CompositingEmulator.toHalf(0x1p-26f));
    }

    @Test
    void backToFrontDriftsFasterThanFrontToBackAndHalfFloatStalls() {
        List<Row> rows = new ArrayList<>();
        for (int n : SAMPLE_COUNTS) {
            rows.add(new Row(
                    n,
                    worst(FRONT_TO_BACK, FLOAT32, n),
                    worst(BACK_TO_FRONT, FLOAT32, n),
                    worstOfBothOrders(FLOAT16, n),
                    worstOfBothOrders(FLOAT16_TOWARD_ZERO, n)));
        }
        System.out.println("| samples | ftb float32 | btf float32 | float16 nearest | float16 toward zero |");
        rows.forEach(System.out::println);
        for (Row r : rows) {
            // Back to front rounds 1 − α' once, the same way at every step: a bias of at most 2^-25 on each α',
            // which moves A by at most n·2^-25; front to back's own roundings stay below that bound too.
            double bound = r.n * 0x1p-25;
            assertTrue(r.ftb32 <= bound && r.btf32 <= bound, r + " exceeds n·2^-25 = " + bound);
            // Up to 2^17 samples float32 is invisible in an 8-bit image, in either order.
            if (r.n <= 1 << 17) assertTrue(r.btf32 < ONE_LEVEL && r.ftb32 < ONE_LEVEL, r::toString);
            // Front to back adds exact α' and only rounds the sum; from 2^13 samples its error is over ten times
            // smaller, until its increments near an ulp of A (2^20) and it drifts as well.
            if (r.n >= 1 << 13 && r.n <= 1 << 17) assertTrue(r.btf32 > 10 * r.ftb32, r::toString);
            // A float16 target holds A to 2^-11 relative: from 2^10 samples each increment is below half an ulp of
            // A, the sum stalls (rounding to nearest) or loses up to an ulp a step (toward zero): visibly wrong.
            if (r.n >= 1 << 10) assertTrue(r.half > ONE_LEVEL && r.halfTowardZero > ONE_LEVEL, r::toString);
        }
    }

    private static double worstOfBothOrders(CompositingEmulator.Storage storage, int n) {
        return Math.max(worst(FRONT_TO_BACK, storage, n), worst(BACK_TO_FRONT, storage, n));
    }

    /** The largest error of {@code order} at {@code storage} over the media, each cut into {@code n} samples. */
    private static double worst(CompositingMode order, CompositingEmulator.Storage storage, int n) {
        double worst = 0;
        for (int m = 0; m < MEDIA; m++) {
            double tau = 0.8 + 0.4 * m / (MEDIA - 1);
            float alpha = (float) -Math.expm1(-tau / n);
            double exact = CompositingEmulator.exact(alpha, n);
            worst = Math.max(worst, Math.abs(CompositingEmulator.accumulate(order, storage, alpha, n) - exact));
        }
        return worst;
    }
}
