package tiger.render;

import java.awt.image.BufferedImage;

/**
 * RMSE and maximum absolute difference of two 8-bit RGB images over every channel of every pixel, in units of
 * 1/255 (docs/rendering.md section 6), and where the maximum is.
 */
public record ImageDifference(double rmse, int max, int worstX, int worstY) {
    /**
     * RMSE and maximum over every pixel.
     * @param a one image
     * @param b the other, the same size
     * @return the difference
     * @throws IllegalArgumentException when the sizes differ
     */
    public static ImageDifference of(BufferedImage a, BufferedImage b) {
        return of(a, b, null);
    }

    /**
     * RMSE over every pixel, maximum over the pixels {@code excluded} does not mark (rows top first, null: none):
     * pixels whose value the contract leaves open, such as rays whose sample count float32 cannot decide.
     * @param a one image
     * @param b the other, the same size
     * @param excluded one flag a pixel, rows top first, true where the maximum ignores it; or null
     * @return the difference
     * @throws IllegalArgumentException when the sizes differ
     */
    public static ImageDifference of(BufferedImage a, BufferedImage b, boolean[] excluded) {
        if (a.getWidth() != b.getWidth() || a.getHeight() != b.getHeight()) {
            throw new IllegalArgumentException("image sizes differ");
        }
        double sum = 0;
        int max = 0, wx = -1, wy = -1;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                int p = a.getRGB(x, y), q = b.getRGB(x, y);
                for (int shift = 0; shift <= 16; shift += 8) {
                    int d = Math.abs(((p >> shift) & 0xFF) - ((q >> shift) & 0xFF));
                    sum += d * d;
                    if (d > max && (excluded == null || !excluded[y * a.getWidth() + x])) {
                        max = d;
                        wx = x;
                        wy = y;
                    }
                }
            }
        }
        return new ImageDifference(Math.sqrt(sum / (3.0 * a.getWidth() * a.getHeight())), max, wx, wy);
    }

    @Override
    public String toString() {
        return String.format("RMSE %.3f/255, max %d/255 at (%d, %d)", rmse, max, worstX, worstY);
    }
}
