package tiger.tf;

import java.awt.Transparency;
import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.ComponentColorModel;
import java.awt.image.WritableRaster;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;

/**
 * Writes a baked TF as the RGBA PNG that {@link TransferFunctionImage#read} reads back: straight colour, table row
 * 0 as the image's bottom row, each channel stored as {@code round(x·(2^bits − 1))}.
 */
public final class TransferFunctionPngWriter {
    private TransferFunctionPngWriter() {}

    /**
     * The TF as a non-premultiplied RGBA image of {@code depth} bits per channel; for 16 bits a
     * {@link BufferedImage#TYPE_CUSTOM} image over unsigned shorts, which ImageIO writes as a 16-bit PNG.
     * @param table the TF
     * @param depth bits per channel
     * @return the image
     */
    public static BufferedImage toImage(TransferFunctionImage table, PngDepth depth) {
        ComponentColorModel model = new ComponentColorModel(
                ColorSpace.getInstance(ColorSpace.CS_sRGB), true, false, Transparency.TRANSLUCENT, depth.dataType());
        int w = table.width(), h = table.height();
        WritableRaster raster = model.createCompatibleWritableRaster(w, h);
        float[] texels = table.texels();
        int max = depth.maxSample();
        for (int row = 0; row < h; row++) {
            for (int x = 0; x < w; x++) {
                int at = (row * w + x) * 4;
                for (int c = 0; c < 4; c++) raster.setSample(x, h - 1 - row, c, Math.round(texels[at + c] * max));
            }
        }
        return new BufferedImage(model, raster, false, null);
    }

    /**
     * Writes {@code table} to {@code file} as a PNG of {@code depth} bits per channel, replacing the file.
     * @param table the TF
     * @param depth bits per channel
     * @param file the PNG to write
     * @throws java.io.IOException if the file cannot be written
     */
    public static void write(TransferFunctionImage table, PngDepth depth, Path file) throws IOException {
        try (OutputStream out = Files.newOutputStream(file)) {
            if (!ImageIO.write(toImage(table, depth), "png", out)) {
                throw new IOException(file + ": this JDK has no PNG writer for " + depth.bits() + "-bit RGBA");
            }
        }
    }
}
