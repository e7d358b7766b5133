package tiger.render;

import java.awt.image.BufferedImage;
import java.util.function.IntToDoubleFunction;
import tiger.math.Rgb;

/**
 * A picture of the CPU reference renderer: the composited colour {@code out = C + (1 − A)·B} and the opacity
 * {@code A} of every pixel in double precision, before clamping and rounding, and the number of samples the rays
 * took. {@link #toImage()} quantizes it as docs/rendering.md section 5 says. Immutable.
 */
public final class ReferenceResult {
    private final int width, height;
    private final double[] rgba;
    private final long samples;

    /** @param rgba {@code width·height·4} channels, rows top first; kept, not copied (the renderer hands it over) */
    ReferenceResult(int width, int height, double[] rgba, long samples) {
        this.width = width;
        this.height = height;
        this.rgba = rgba;
        this.samples = samples;
    }

    /** {@return the image's width in pixels} */
    public int width() {
        return width;
    }

    /** {@return the image's height in pixels} */
    public int height() {
        return height;
    }

    /** {@return the samples taken over all rays (those skipped by early termination not counted)} */
    public long samples() {
        return samples;
    }

    /**
     * {@return the unquantized colour of pixel {@code (px, py)}, row 0 at the top}
     * @param px the column
     * @param py the row, 0 at the top
     */
    public Rgb pixel(int px, int py) {
        int at = (py * width + px) * 4;
        return new Rgb(rgba[at], rgba[at + 1], rgba[at + 2]);
    }

    /**
     * {@return the unquantized opacity {@code A} of pixel {@code (px, py)}, row 0 at the top}
     * @param px the column
     * @param py the row, 0 at the top
     */
    public double alpha(int px, int py) {
        return rgba[(py * width + px) * 4 + 3];
    }

    /** {@return the final 8-bit RGB image, each channel {@link #quantize quantized}} */
    public BufferedImage toImage() {
        return quantized(width, height, i -> rgba[i], false);
    }

    /** {@return the final 8-bit image with the opacity as alpha, as {@link VolumeRenderer#imageWithAlpha} makes it} */
    public BufferedImage toImageWithAlpha() {
        return quantized(width, height, i -> rgba[i], true);
    }

    /**
     * Quantizes {@code width·height} pixels whose channel {@code c} of pixel {@code i} (rows top first) is
     * {@code rgba(4·i + c)}: an RGB image, or with {@code withAlpha} a premultiplied ARGB one whose alpha is the
     * quantized opacity (over a black background the colour is the composite's premultiplied colour).
     */
    static BufferedImage quantized(int width, int height, IntToDoubleFunction rgba, boolean withAlpha) {
        BufferedImage image = new BufferedImage(
                width, height, withAlpha ? BufferedImage.TYPE_INT_ARGB_PRE : BufferedImage.TYPE_INT_RGB);
        int[] pixels = new int[width * height];
        for (int i = 0; i < pixels.length; i++) {
            int at = 4 * i;
            pixels[i] = quantize(rgba.applyAsDouble(at)) << 16
                    | quantize(rgba.applyAsDouble(at + 1)) << 8
                    | quantize(rgba.applyAsDouble(at + 2));
            if (withAlpha) pixels[i] |= quantize(rgba.applyAsDouble(at + 3)) << 24;
        }
        image.getRaster().setDataElements(0, 0, width, height, pixels); // as stored: setRGB would premultiply
        return image;
    }

    /**
     * {@return {@code round(255·clamp(c, 0, 1))}, halves rounded up as {@link Math#round(double)} does}
     * @param channel {@code c}
     */
    public static int quantize(double channel) {
        return (int) Math.round(255 * Math.min(1, Math.max(0, channel)));
    }
}
