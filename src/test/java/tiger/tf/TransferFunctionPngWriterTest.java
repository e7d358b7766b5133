package tiger.tf;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.awt.image.BufferedImage;
import java.awt.image.Raster;
import java.io.IOException;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class TransferFunctionPngWriterTest {
    /** Two rows that differ, with colour kept under zero opacity and values between the 8-bit steps. */
    private static final TransferFunctionImage TABLE = TransferFunctionImage.fromRgba(3, 2, new float[] {
        0.2f, 0.4f, 0.6f, 0f, 1f, 0f, 0.5f, 0.001f, 0.123456f, 0.5f, 0.999f, 1f,
        0f, 0f, 0f, 1f, 0.75f, 0.25f, 0.01f, 0.3333f, 1f, 1f, 1f, 0.5f
    });

    @Test
    void eightBitPngsHoldEachChannelRoundedToTheNearest255th(@TempDir Path dir) throws IOException {
        assertRoundTrip(dir.resolve("tf8.png"), PngDepth.BITS_8);
    }

    @Test
    void sixteenBitPngsHoldEachChannelRoundedToTheNearest65535th(@TempDir Path dir) throws IOException {
        assertRoundTrip(dir.resolve("tf16.png"), PngDepth.BITS_16);
    }

    @Test
    void tableRowZeroIsTheImagesBottomRow(@TempDir Path dir) throws IOException {
        Path png = dir.resolve("rows.png");
        TransferFunctionPngWriter.write(TABLE, PngDepth.BITS_8, png);
        Raster raster = ImageIO.read(png.toFile()).getRaster();
        assertEquals(Math.round(0.2f * 255), raster.getSample(0, 1, 0));
        assertEquals(0, raster.getSample(0, 0, 0));
        assertEquals(255, raster.getSample(0, 0, 3));
    }

    private static void assertRoundTrip(Path png, PngDepth depth) throws IOException {
        TransferFunctionPngWriter.write(TABLE, depth, png);
        BufferedImage image = ImageIO.read(png.toFile());
        for (int band = 0; band < 4; band++)
            assertEquals(depth.bits(), image.getColorModel().getComponentSize(band));
        float[] written = TABLE.texels(), read = TransferFunctionImage.read(png).texels();
        int max = depth.maxSample();
        for (int i = 0; i < written.length; i++) {
            assertEquals(Math.round(written[i] * max) / (double) max, read[i], 1e-7, "channel " + i);
        }
    }
}
