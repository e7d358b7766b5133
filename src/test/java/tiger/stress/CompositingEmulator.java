package tiger.stress;

import java.util.List;
import tiger.render.CompositingMode;

/**
 * The opacity recurrences of docs/rendering.md section 5 on a ray of n samples of one corrected opacity α' and colour 1
 * (so that the colour follows the opacity exactly), in binary32 arithmetic as a shader does them, with the running
 * opacity stored after every step at a chosen precision: float32 (a register, or an RGBA32F target) or float16 (an
 * RGBA16F target between passes). Java's float arithmetic is IEEE binary32, round to nearest even; a GPU may fuse a
 * multiply and an add, which changes single roundings, not the trend.
 */
final class CompositingEmulator {
    /** The two compositing orders, whose drift the study compares. */
    static final List<CompositingMode> ORDERS = List.of(CompositingMode.FRONT_TO_BACK, CompositingMode.BACK_TO_FRONT);

    private CompositingEmulator() {}

    /** Where the running opacity lives between steps. */
    enum Storage {
        FLOAT32 {
            @Override
            float store(float x) {
                return x;
            }
        },
        FLOAT16 {
            @Override
            float store(float x) {
                return toHalf(x);
            }
        },
        FLOAT16_TOWARD_ZERO {
            @Override
            float store(float x) {
                return toHalfTowardZero(x);
            }
        };

        abstract float store(float x);
    }

    /** The opacity after {@code n} samples composited front to back ({@code A += (1 − A)·α'}) or back to front. */
    static float accumulate(CompositingMode order, Storage storage, float alpha, int n) {
        float a = 0;
        for (int k = 0; k < n; k++) {
            a = storage.store(order == CompositingMode.FRONT_TO_BACK ? a + (1 - a) * alpha : (1 - alpha) * a + alpha);
        }
        return a;
    }

    /** The exact opacity of {@code n} samples of opacity {@code alpha}, {@code 1 − (1 − α)^n}, in double. */
    static double exact(double alpha, double n) {
        return -Math.expm1(n * Math.log1p(-alpha));
    }

    /** {@code x} rounded to the nearest binary16 value, ties to even, with subnormals, and infinite past 65504. */
    static float toHalf(float x) {
        if (x == 0 || !Float.isFinite(x)) return x;
        double rounded = Math.rint(x / halfUlp(x)) * halfUlp(x);
        return Math.abs(rounded) > 65504 ? Math.copySign(Float.POSITIVE_INFINITY, x) : (float) rounded;
    }

    /** {@code x} rounded toward zero to a binary16 value, with subnormals; past 65504 it stays 65504. */
    static float toHalfTowardZero(float x) {
        if (x == 0 || !Float.isFinite(x)) return x;
        double truncated = (long) (x / halfUlp(x)) * halfUlp(x);
        return (float) Math.copySign(Math.min(Math.abs(truncated), 65504), x);
    }

    /** The spacing of binary16 values around {@code x}: 2^(e − 10), subnormals sharing e = −14. */
    private static double halfUlp(float x) {
        return Math.scalb(1.0, Math.max(Math.getExponent(x), -14) - 10);
    }
}
