package tiger.tf;

import tiger.math.Rgba;

/**
 * A transfer function: straight colour and opacity over normalized value {@code v} and normalized gradient
 * magnitude {@code y} (docs/rendering.md sections 2 and 3). Implementations are immutable, so that an editor keeps
 * earlier ones for undo and a renderer may hold one on another thread.
 */
public sealed interface TransferFunction permits TransferFunction1D, TransferFunction2D, FixedTransferFunction {
    /** The table size a baked TF gets unless the caller asks for another. */
    int DEFAULT_RESOLUTION = 256;

    /** {@return whether the colour depends on gradient magnitude too, so that a renderer needs the 2D table} */
    boolean usesGradient();

    /**
     * The colour at normalized value {@code value} and normalized gradient magnitude {@code gradient}, both in [0, 1].
     * @param value the normalized value
     * @param gradient the normalized gradient magnitude
     * @return straight colour and opacity per reference step
     */
    Rgba evaluate(double value, double gradient);

    /**
     * This TF sampled at the texel centres of a {@code width × height} table: column {@code i} at value
     * {@code (i + ½)/width}, row {@code r} (0 = the image's bottom row) at gradient {@code (r + ½)/height}. The
     * contract's lookup hits those centres exactly, so the baked TF equals this one there and interpolates
     * linearly between them.
     * @param width the table's width, positive
     * @param height the table's height, positive
     * @return the table
     */
    default TransferFunctionImage bake(int width, int height) {
        if (width <= 0 || height <= 0)
            throw new IllegalArgumentException("bake size must be positive, got " + width + "x" + height);
        float[] rgba = new float[Math.multiplyExact(Math.multiplyExact(width, height), 4)];
        int at = 0;
        for (int row = 0; row < height; row++) {
            double gradient = (row + 0.5) / height;
            for (int column = 0; column < width; column++) {
                Rgba c = evaluate((column + 0.5) / width, gradient);
                rgba[at++] = (float) c.r();
                rgba[at++] = (float) c.g();
                rgba[at++] = (float) c.b();
                rgba[at++] = (float) c.a();
            }
        }
        return TransferFunctionImage.fromRgba(width, height, rgba);
    }

    /**
     * The table a renderer takes at {@code resolution} texels per axis: {@code resolution × 1} when the TF ignores
     * gradient magnitude (any height reads the same), {@code resolution × resolution} when it does not.
     * @param resolution texels per axis
     * @return the table
     */
    default TransferFunctionImage bake(int resolution) {
        return bake(resolution, usesGradient() ? resolution : 1);
    }
}
