package tiger.bench;

import java.awt.image.BufferedImage;
import java.util.List;

/**
 * The error of an 8-bit RGB image against a reference image, as RENDER_CONTRACT section 6 measures it: RMSE and
 * maximum absolute difference over every channel of every pixel, in units of 1/255.
 */
public record ImageError(double rmse, int max) {

    public static ImageError between(BufferedImage image, BufferedImage reference) {
        if (image.getWidth() != reference.getWidth() || image.getHeight() != reference.getHeight()) {
            throw new IllegalArgumentException("image is " + image.getWidth() + "x" + image.getHeight()
                    + ", reference " + reference.getWidth() + "x" + reference.getHeight());
        }
        double squares = 0;
        int max = 0;
        for (int y = 0; y < image.getHeight(); y++) {
            for (int x = 0; x < image.getWidth(); x++) {
                int p = image.getRGB(x, y), q = reference.getRGB(x, y);
                for (int shift = 0; shift <= 16; shift += 8) {
                    int d = Math.abs(((p >> shift) & 0xFF) - ((q >> shift) & 0xFF));
                    squares += d * d;
                    max = Math.max(max, d);
                }
            }
        }
        return new ImageError(Math.sqrt(squares / (3.0 * image.getWidth() * image.getHeight())), max);
    }

    /** The error over several images of one size taken together: the RMSE of all their pixels, the largest max. */
    public static ImageError pooled(List<ImageError> errors) {
        if (errors.isEmpty()) throw new IllegalArgumentException("no errors to pool");
        double meanSquare = errors.stream().mapToDouble(e -> e.rmse * e.rmse).average().orElseThrow();
        return new ImageError(Math.sqrt(meanSquare), errors.stream().mapToInt(ImageError::max).max().orElseThrow());
    }
}
