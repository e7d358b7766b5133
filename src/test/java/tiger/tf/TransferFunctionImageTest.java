package tiger.tf;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Transparency;
import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.ComponentColorModel;
import java.awt.image.DataBuffer;
import java.awt.image.IndexColorModel;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Random;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.math.Rgba;

class TransferFunctionImageTest {
    @TempDir
    Path dir;

    private static BufferedImage componentImage(int w, int h, ColorSpace space, int bits, boolean alpha) {
        int bands = space.getNumComponents() + (alpha ? 1 : 0);
        int[] sizes = new int[bands];
        Arrays.fill(sizes, bits);
        ComponentColorModel model = new ComponentColorModel(
                space,
                sizes,
                alpha,
                false,
                alpha ? Transparency.TRANSLUCENT : Transparency.OPAQUE,
                bits == 16 ? DataBuffer.TYPE_USHORT : DataBuffer.TYPE_BYTE);
        return new BufferedImage(model, model.createCompatibleWritableRaster(w, h), false, null);
    }

    private Path write(BufferedImage image, String name) throws IOException {
        Path file = dir.resolve(name);
        assertTrue(
                ImageIO.write(image, name.substring(name.lastIndexOf('.') + 1), file.toFile()), "writer for " + name);
        return file;
    }

    private static void assertRgba(double r, double g, double b, double a, Rgba actual) {
        assertEquals(r, actual.r(), 1e-7, () -> "r of " + actual);
        assertEquals(g, actual.g(), 1e-7, () -> "g of " + actual);
        assertEquals(b, actual.b(), 1e-7, () -> "b of " + actual);
        assertEquals(a, actual.a(), 1e-7, () -> "a of " + actual);
    }

    @Test
    void sixteenBitPngKeepsSixteenBits() throws IOException {
        BufferedImage image = componentImage(4, 1, ColorSpace.getInstance(ColorSpace.CS_sRGB), 16, true);
        int[] values = {0, 1, 32769, 65535};
        for (int x = 0; x < 4; x++) {
            image.getRaster().setPixel(x, 0, new int[] {values[x], 65535 - values[x], 257, values[3 - x]});
        }
        TransferFunctionImage tf = TransferFunctionImage.read(write(image, "tf16.png"));
        for (int x = 0; x < 4; x++) {
            Rgba t = tf.texel(x, 0);
            assertEquals((float) (values[x] / 65535.0), (float) t.r());
            assertEquals((float) ((65535 - values[x]) / 65535.0), (float) t.g());
            assertEquals((float) (257 / 65535.0), (float) t.b());
            assertEquals((float) (values[3 - x] / 65535.0), (float) t.a());
        }
        assertTrue(tf.texel(1, 0).r() > 0, "1/65535 survives, which 8 bits would round to 0");
    }

    @Test
    void eightBitRgbaIsDividedBy255() throws IOException {
        BufferedImage image = new BufferedImage(2, 1, BufferedImage.TYPE_INT_ARGB);
        image.setRGB(0, 0, 0x80FF4001);
        image.setRGB(1, 0, 0x00000000);
        TransferFunctionImage tf = TransferFunctionImage.read(write(image, "tf8.png"));
        assertRgba(1, 64 / 255.0, 1 / 255.0, 128 / 255.0, tf.texel(0, 0));
        assertRgba(0, 0, 0, 0, tf.texel(1, 0));
    }

    @Test
    void greyGreyAlphaRgbAndPaletteConvertAsDocumented() throws IOException {
        BufferedImage grey = componentImage(1, 1, ColorSpace.getInstance(ColorSpace.CS_GRAY), 16, false);
        grey.getRaster().setPixel(0, 0, new int[] {1000});
        assertRgba(
                1000 / 65535.0,
                1000 / 65535.0,
                1000 / 65535.0,
                1,
                TransferFunctionImage.read(write(grey, "grey.png")).texel(0, 0));

        BufferedImage greyAlpha = componentImage(1, 1, ColorSpace.getInstance(ColorSpace.CS_GRAY), 8, true);
        greyAlpha.getRaster().setPixel(0, 0, new int[] {51, 204});
        assertRgba(
                0.2,
                0.2,
                0.2,
                0.8,
                TransferFunctionImage.read(write(greyAlpha, "greyalpha.png")).texel(0, 0));

        BufferedImage rgb = new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB);
        rgb.setRGB(0, 0, 0x336699);
        assertRgba(
                0.2,
                0.4,
                0.6,
                1,
                TransferFunctionImage.read(write(rgb, "rgb.png")).texel(0, 0));

        IndexColorModel palette = new IndexColorModel(
                8, 2, new byte[] {0, (byte) 255}, new byte[] {0, 51}, new byte[] {0, 102}, new byte[] {0, (byte) 153});
        BufferedImage indexed = new BufferedImage(2, 1, BufferedImage.TYPE_BYTE_INDEXED, palette);
        indexed.getRaster().setSample(1, 0, 0, 1);
        TransferFunctionImage tf = TransferFunctionImage.read(write(indexed, "palette.png"));
        assertRgba(1, 0.2, 0.4, 0.6, tf.texel(1, 0));
        assertRgba(0, 0, 0, 0, tf.texel(0, 0));
    }

    @Test
    void tableRowZeroIsTheImagesBottomRow() throws IOException {
        BufferedImage image = new BufferedImage(3, 2, BufferedImage.TYPE_INT_ARGB);
        for (int x = 0; x < 3; x++) {
            image.setRGB(x, 0, 0xFFFF0000);
            image.setRGB(x, 1, 0x800000FF);
        }
        TransferFunctionImage tf = TransferFunctionImage.read(write(image, "rows.png"));
        assertRgba(0, 0, 1, 128 / 255.0, tf.texel(1, 0));
        assertRgba(1, 0, 0, 1, tf.texel(1, 1));
        assertRgba(0, 0, 1, 128 / 255.0, tf.lookup2D(0.5, 0));
        assertRgba(1, 0, 0, 1, tf.lookup2D(0.5, 1));
        float[] texels = tf.texels();
        assertArrayEquals(new float[] {0, 0, 1, 128 / 255f}, Arrays.copyOfRange(texels, 0, 4));
        assertArrayEquals(new float[] {1, 0, 0, 1}, Arrays.copyOfRange(texels, 12, 16));
    }

    private static TransferFunctionImage random(int w, int h, long seed) {
        Random random = new Random(seed);
        float[] rgba = new float[w * h * 4];
        for (int i = 0; i < rgba.length; i++) rgba[i] = random.nextFloat();
        return TransferFunctionImage.fromRgba(w, h, rgba);
    }

    @Test
    void aTableIsTransparentOnlyWhileNoTexelHasOpacity() {
        float[] rgba = new float[3 * 2 * 4];
        for (int i = 0; i < rgba.length; i++) rgba[i] = i % 4 == 3 ? 0 : 1; // white, opacity 0
        assertTrue(TransferFunctionImage.fromRgba(3, 2, rgba).isTransparent());
        rgba[rgba.length - 1] = Float.MIN_VALUE; // the top row's last texel, which a 1D lookup never reads
        assertFalse(TransferFunctionImage.fromRgba(3, 2, rgba).isTransparent());
    }

    @Test
    void lookupAtTexelCentresReturnsTheTexelExactly() {
        TransferFunctionImage tf1 = random(256, 1, 1);
        for (int k = 0; k < 256; k++) assertEquals(tf1.texel(k, 0), tf1.lookup1D((k + 0.5) / 256));
        TransferFunctionImage tf2 = random(8, 4, 2);
        for (int row = 0; row < 4; row++) {
            for (int k = 0; k < 8; k++) assertEquals(tf2.texel(k, row), tf2.lookup2D((k + 0.5) / 8, (row + 0.5) / 4));
        }
    }

    @Test
    void lookupIsLinearBetweenCentresAndClampedOutside() {
        TransferFunctionImage tf =
                TransferFunctionImage.fromRgba(2, 1, new float[] {0, 0.5f, 1, 0.25f, 1, 0.5f, 0, 0.75f});
        assertRgba(0.5, 0.5, 0.5, 0.5, tf.lookup1D(0.5));
        assertRgba(0.25, 0.5, 0.75, 0.375, tf.lookup1D(0.375));
        assertRgba(0, 0.5, 1, 0.25, tf.lookup1D(0));
        assertRgba(0, 0.5, 1, 0.25, tf.lookup1D(-3));
        assertRgba(1, 0.5, 0, 0.75, tf.lookup1D(1));
    }

    @Test
    void oneDimensionalLookupIsAtTheVerticalMiddle() {
        TransferFunctionImage two = TransferFunctionImage.fromRgba(1, 2, new float[] {0, 0, 0, 0, 1, 1, 1, 1});
        assertRgba(0.5, 0.5, 0.5, 0.5, two.lookup1D(0.3));
        TransferFunctionImage three =
                TransferFunctionImage.fromRgba(1, 3, new float[] {0, 0, 0, 0, 0.2f, 0.2f, 0.2f, 0.2f, 1, 1, 1, 1});
        assertRgba(0.2, 0.2, 0.2, 0.2, three.lookup1D(0.9));
    }

    @Test
    void badFilesRaiseErrorsNamingTheFile() throws IOException {
        Path empty = Files.createFile(dir.resolve("empty.png"));
        Path text = Files.writeString(dir.resolve("text.png"), "not a picture", StandardCharsets.UTF_8);
        BufferedImage image = new BufferedImage(64, 64, BufferedImage.TYPE_INT_ARGB);
        for (int y = 0; y < 64; y++) {
            for (int x = 0; x < 64; x++) image.setRGB(x, y, x * 0x040302 + y * 0x03000001);
        }
        byte[] png = Files.readAllBytes(write(image, "whole.png"));
        Path truncated = Files.write(dir.resolve("truncated.png"), Arrays.copyOf(png, png.length / 2));
        byte[] garbage = new byte[200];
        new Random(3).nextBytes(garbage);
        System.arraycopy(png, 0, garbage, 0, 8);
        Path corrupt = Files.write(dir.resolve("corrupt.png"), garbage);
        BufferedImage rgb = new BufferedImage(4, 4, BufferedImage.TYPE_INT_RGB);
        Path jpeg = write(rgb, "photo.jpg");
        for (Path bad : new Path[] {dir.resolve("missing.png"), empty, text, truncated, corrupt, jpeg, dir}) {
            IOException e = assertThrows(IOException.class, () -> TransferFunctionImage.read(bad), bad.toString());
            assertTrue(e.getMessage().startsWith(bad.toString()), e.getMessage());
        }
    }

    @Test
    void programmaticTablesAreValidated() {
        assertThrows(IllegalArgumentException.class, () -> TransferFunctionImage.fromRgba(2, 1, new float[4]));
        assertThrows(IllegalArgumentException.class, () -> TransferFunctionImage.fromRgba(0, 1, new float[0]));
        assertThrows(
                IllegalArgumentException.class,
                () -> TransferFunctionImage.fromRgba(1, 1, new float[] {0, 0, 0, 1.5f}));
        assertThrows(
                IllegalArgumentException.class,
                () -> TransferFunctionImage.fromRgba(1, 1, new float[] {0, Float.NaN, 0, 1}));
    }

    @Test
    void tablesAreCopiedInAndOut() {
        float[] rgba = {0.1f, 0.2f, 0.3f, 0.4f};
        TransferFunctionImage tf = TransferFunctionImage.fromRgba(1, 1, rgba);
        rgba[0] = 0.9f;
        tf.texels()[1] = 0.9f;
        assertArrayEquals(new float[] {0.1f, 0.2f, 0.3f, 0.4f}, tf.texels());
    }
}
