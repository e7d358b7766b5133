package tiger.bench;

import java.awt.image.BufferedImage;
import java.util.List;
import tiger.render.ImageDifference;

/**
 * The error of an 8-bit RGB image against a reference image, as docs/rendering.md section 6 measures it: RMSE and
 * maximum absolute difference over every channel of every pixel, in units of 1/255.
 */
public record ImageError(double rmse, int max) {

    public static ImageError between(BufferedImage image, BufferedImage reference) {
        ImageDifference d = ImageDifference.of(image, reference);
        return new ImageError(d.rmse(), d.max());
    }

    /** The error over several images of one size taken together: the RMSE of all their pixels, the largest max. */
    public static ImageError pooled(List<ImageError> errors) {
        if (errors.isEmpty()) throw new IllegalArgumentException("no errors to pool");
        double meanSquare =
                errors.stream().mapToDouble(e -> e.rmse * e.rmse).average().orElseThrow();
        return new ImageError(
                Math.sqrt(meanSquare),
                errors.stream().mapToInt(ImageError::max).max().orElseThrow());
    }
}
