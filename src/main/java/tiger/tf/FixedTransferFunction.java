package tiger.tf;

import java.util.Arrays;
import java.util.Objects;
import tiger.math.Rgba;

/**
 * A transfer function known only as an image — a PNG without a sidecar — so it cannot be edited, only shown and
 * used. It is looked up as the renderers look it up (docs/rendering.md section 3).
 */
public final class FixedTransferFunction implements TransferFunction {
    private final TransferFunctionImage image;
    private final boolean usesGradient;

    /**
     * A TF that is {@code image} as it stands.
     * @param image the table, looked up as the renderers look it up
     */
    public FixedTransferFunction(TransferFunctionImage image) {
        this.image = Objects.requireNonNull(image, "image");
        this.usesGradient = rowsDiffer(image);
    }

    /** {@return the table this TF is} */
    public TransferFunctionImage image() {
        return image;
    }

    /** True when the image's rows differ; an image of identical rows is a 1D TF of any height. */
    @Override
    public boolean usesGradient() {
        return usesGradient;
    }

    @Override
    public Rgba evaluate(double value, double gradient) {
        return image.lookup2D(value, gradient);
    }

    private static boolean rowsDiffer(TransferFunctionImage image) {
        float[] texels = image.texels();
        int row = image.width() * 4;
        for (int start = row; start < texels.length; start += row) {
            if (!Arrays.equals(texels, start, start + row, texels, 0, row)) return true;
        }
        return false;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof FixedTransferFunction f && f.image.equals(image);
    }

    @Override
    public int hashCode() {
        return image.hashCode();
    }

    @Override
    public String toString() {
        return "FixedTransferFunction[" + image.width() + "x" + image.height() + "]";
    }
}
