package tiger.render;

import java.awt.image.BufferedImage;
import tiger.math.Rgb;

/**
 * A picture of the CPU reference renderer: the composited colour {@code out = C + (1 − A)·B} of every pixel in
 * double precision, before clamping and rounding, and the number of samples the rays took. {@link #toImage()}
 * quantizes it as RENDER_CONTRACT section 5 says. Immutable.
 */
public final class ReferenceResult {
    private final int width, height;
    private final double[] rgb;
    private final long samples;

    /** @param rgb {@code width·height·3} channels, rows top first; kept, not copied (the renderer hands it over) */
    ReferenceResult(int width, int height, double[] rgb, long samples) {
        this.width = width;
        this.height = height;
        this.rgb = rgb;
        this.samples = samples;
    }

    public int width() { return width; }

    public int height() { return height; }

    /** Samples taken over all rays (those skipped by early termination not counted). */
    public long samples() { return samples; }

    /** The unquantized colour of pixel {@code (px, py)}, row 0 at the top. */
    public Rgb pixel(int px, int py) {
        int at = (py * width + px) * 3;
        return new Rgb(rgb[at], rgb[at + 1], rgb[at + 2]);
    }

    /** The final 8-bit RGB image, each channel {@link #quantize quantized}. */
    public BufferedImage toImage() {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        for (int py = 0; py < height; py++) {
            for (int px = 0; px < width; px++) {
                int at = (py * width + px) * 3;
                image.setRGB(px, py, quantize(rgb[at]) << 16 | quantize(rgb[at + 1]) << 8 | quantize(rgb[at + 2]));
            }
        }
        return image;
    }

    /** {@code round(255·clamp(c, 0, 1))}, halves rounded up as {@link Math#round(double)} does. */
    public static int quantize(double channel) {
        return (int) Math.round(255 * Math.min(1, Math.max(0, channel)));
    }
}
