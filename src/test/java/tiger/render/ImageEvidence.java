package tiger.render;

import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import javax.imageio.ImageIO;
import tiger.core.GLTestContext;

/**
 * A GPU image against the CPU reference, held to two bounds: the contract's, for any driver (RMSE 0.5/255, max
 * 3/255: float32 against float64 and n = ceil(L/Δ) flipping on a few rays), and on Mesa llvmpipe, the development
 * machine's rasterizer, a tight one (RMSE 0.05/255, max 1/255) a few times what it measures there (RMSE up to
 * 0.011/255, max 1/255), so that a change which stays inside the contract but moves the picture still fails. A
 * failing comparison writes the GPU image, the reference and their difference (×32, so one level shows) under
 * {@code target/image-evidence/} and names the files in its message.
 */
public final class ImageEvidence {
    public static final double CONTRACT_RMSE = 0.5;
    public static final int CONTRACT_MAX = 3;
    public static final double LLVMPIPE_RMSE = 0.05;
    public static final int LLVMPIPE_MAX = 1;
    private static final Path FOLDER = Path.of(System.getProperty("tiger.evidence", "target/image-evidence"));

    private ImageEvidence() {}

    /** Asserts the contract's bound, and the tight one on llvmpipe; returns the difference for reports. */
    public static ImageDifference assertMatchesReference(
            String label, BufferedImage gpu, BufferedImage reference, boolean[] excluded) {
        return assertMatchesReference(label, gpu, reference, excluded, LLVMPIPE_RMSE, LLVMPIPE_MAX);
    }

    /** The same with llvmpipe's bound given, for images with a source of rounding the default's does not measure. */
    public static ImageDifference assertMatchesReference(
            String label,
            BufferedImage gpu,
            BufferedImage reference,
            boolean[] excluded,
            double llvmpipeRmse,
            int llvmpipeMax) {
        ImageDifference d = ImageDifference.of(gpu, reference, excluded);
        if (d.rmse() > CONTRACT_RMSE || d.max() > CONTRACT_MAX) {
            fail(label + ": " + d + " exceeds the contract's RMSE " + CONTRACT_RMSE + ", max " + CONTRACT_MAX + "; "
                    + write(label, gpu, reference));
        }
        if (onLlvmpipe() && (d.rmse() > llvmpipeRmse || d.max() > llvmpipeMax)) {
            fail(label + ": " + d + " exceeds llvmpipe's RMSE " + llvmpipeRmse + ", max " + llvmpipeMax + "; "
                    + write(label, gpu, reference));
        }
        return d;
    }

    private static boolean onLlvmpipe() {
        try {
            return GLTestContext.get()
                    .info()
                    .renderer()
                    .toLowerCase(Locale.ROOT)
                    .contains("llvmpipe");
        } catch (Exception e) {
            throw new IllegalStateException("no GL context to ask for its renderer", e);
        }
    }

    /** Writes the GPU image, the reference and the amplified difference; returns a sentence naming them. */
    public static String write(String label, BufferedImage gpu, BufferedImage reference) {
        String stem = label.replaceAll("[^A-Za-z0-9.-]+", "-");
        try {
            Files.createDirectories(FOLDER);
            Path g = FOLDER.resolve(stem + "-gpu.png"), r = FOLDER.resolve(stem + "-reference.png");
            Path d = FOLDER.resolve(stem + "-difference.png");
            ImageIO.write(gpu, "png", g.toFile());
            ImageIO.write(reference, "png", r.toFile());
            ImageIO.write(difference(gpu, reference), "png", d.toFile());
            return "see " + g.toAbsolutePath() + ", " + r.getFileName() + " and " + d.getFileName();
        } catch (IOException e) {
            throw new UncheckedIOException("could not write the image evidence for " + label, e);
        }
    }

    /** |gpu − reference| per channel, times 32 and clamped, so that a difference of one level shows. */
    private static BufferedImage difference(BufferedImage a, BufferedImage b) {
        BufferedImage out = new BufferedImage(a.getWidth(), a.getHeight(), BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                int p = a.getRGB(x, y), q = b.getRGB(x, y), rgb = 0;
                for (int shift = 0; shift <= 16; shift += 8) {
                    int d = Math.abs(((p >> shift) & 0xFF) - ((q >> shift) & 0xFF));
                    rgb |= Math.min(255, 32 * d) << shift;
                }
                out.setRGB(x, y, rgb);
            }
        }
        return out;
    }
}
