package tiger.tf;

import java.awt.image.BufferedImage;
import java.awt.image.ColorModel;
import java.awt.image.ComponentColorModel;
import java.awt.image.IndexColorModel;
import java.awt.image.Raster;
import java.io.BufferedInputStream;
import java.io.DataInputStream;
import java.io.EOFException;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Iterator;
import java.util.zip.CRC32;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.FileImageInputStream;
import javax.imageio.stream.ImageInputStream;
import tiger.math.Rgba;

/**
 * A transfer function as the image it is stored in (docs/rendering.md section 3): a W×H table of straight RGBA in
 * [0, 1], whose alpha is the opacity of one reference step. Row 0 of the table is the image's <em>bottom</em> row,
 * so that the gradient coordinate y of a 2D TF runs up the picture and the table uploads with
 * {@code glTexImage2D}, which also takes rows bottom first. Immutable.
 *
 * <p>Lookups filter as {@code GL_LINEAR} with {@code GL_CLAMP_TO_EDGE} does on that texture: linear between texel
 * centres {@code (k + ½)/W} (and {@code (r + ½)/H}), clamped outside them.
 */
public final class TransferFunctionImage {
    /** More texels than any sensible TF texture; larger files are refused before they are decoded. */
    private static final long MAX_TEXELS = 1 << 24;

    private static final byte[] PNG_SIGNATURE = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

    private final int width, height;
    private final float[] rgba;

    private TransferFunctionImage(int width, int height, float[] rgba) {
        this.width = width;
        this.height = height;
        this.rgba = rgba;
    }

    /**
     * A TF from a table given in code (tests, generated TFs).
     *
     * @param rgba {@code width·height·4} values in [0, 1], straight RGBA, rows bottom first; copied
     * @param width the table's width W
     * @param height the table's height H
     * @return the TF
     */
    public static TransferFunctionImage fromRgba(int width, int height, float[] rgba) {
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException("transfer function size must be positive, got " + width + "x" + height);
        }
        if ((long) width * height > MAX_TEXELS) {
            throw new IllegalArgumentException(
                    "transfer function of " + width + "x" + height + " exceeds " + MAX_TEXELS + " texels");
        }
        if (rgba.length != width * height * 4) {
            throw new IllegalArgumentException("a " + width + "x" + height + " RGBA table needs " + width * height * 4
                    + " values, got " + rgba.length);
        }
        for (int i = 0; i < rgba.length; i++) {
            if (!(rgba[i] >= 0 && rgba[i] <= 1)) {
                throw new IllegalArgumentException("table value " + i + " is " + rgba[i] + ", outside [0, 1]");
            }
        }
        return new TransferFunctionImage(width, height, rgba.clone());
    }

    /**
     * Reads a TF PNG. Channels are divided by {@code 2^bits − 1} as stored, with no gamma or colour-profile
     * conversion, so that 16-bit files keep all 16 bits. Images without all four channels convert thus:
     * grey {@code g} → {@code (g, g, g, 1)}; grey + alpha → {@code (g, g, g, a)}; RGB → {@code (r, g, b, 1)};
     * palette → the palette entry, with its tRNS alpha (8 bits). Grey and RGB images with a tRNS chunk (a colour
     * key) give that one colour alpha 0. Grey of 1, 2 or 4 bits is divided by 1, 3 or 15.
     *
     * @param file the PNG
     * @return the table
     * @throws IOException naming the file, if it is missing, not a PNG, corrupt (a chunk failing its CRC, which the
     *                     JDK's decoder does not check, or a palette index past the palette) or of an unusable size
     */
    public static TransferFunctionImage read(Path file) throws IOException {
        BufferedImage image = decodePng(file);
        int w = image.getWidth(), h = image.getHeight();
        float[] table = new float[w * h * 4];
        ColorModel model = image.getColorModel();
        if (model instanceof ComponentColorModel && !model.isAlphaPremultiplied()) {
            copyComponents(image.getRaster(), model, table);
        } else {
            copyArgb(image, table);
        }
        return new TransferFunctionImage(w, h, table);
    }

    /** The decoded image of a PNG whose chunks and palette indices have been checked. */
    private static BufferedImage decodePng(Path file) throws IOException {
        int paletteEntries = checkChunks(file);
        BufferedImage image = decode(file);
        if (image.getColorModel() instanceof IndexColorModel && paletteEntries > 0) {
            Raster raster = image.getRaster();
            for (int y = 0; y < raster.getHeight(); y++) {
                for (int x = 0; x < raster.getWidth(); x++) {
                    int index = raster.getSample(x, y, 0);
                    if (index >= paletteEntries) {
                        throw new IOException(file + ": corrupt PNG (pixel (" + x + ", " + y + ") has palette index "
                                + index + " of a palette of " + paletteEntries + ")");
                    }
                }
            }
        }
        return image;
    }

    /**
     * Checks every chunk's CRC, which the JDK's decoder skips: a flipped bit in a palette or transparency chunk would
     * otherwise give other colours without a word. The file may end after any whole chunk (the decoder then decides
     * whether it has all it needs); a file without the PNG signature is left to {@link #decode} to name.
     *
     * @return the entries of the PLTE chunk, or 0 without one (the decoder pads a palette to 2^bits entries)
     */
    private static int checkChunks(Path file) throws IOException {
        if (!Files.isRegularFile(file)) return 0;
        try (DataInputStream in = new DataInputStream(new BufferedInputStream(Files.newInputStream(file)))) {
            if (!Arrays.equals(in.readNBytes(PNG_SIGNATURE.length), PNG_SIGNATURE)) return 0;
            byte[] buffer = new byte[8192];
            int paletteEntries = 0;
            for (long at = PNG_SIGNATURE.length; ; ) {
                int length;
                try {
                    length = in.readInt();
                } catch (EOFException e) {
                    return paletteEntries;
                }
                byte[] type = in.readNBytes(4);
                if (type.length < 4) throw new EOFException();
                String name = new String(type, StandardCharsets.ISO_8859_1);
                if (length < 0) {
                    throw new IOException(file + ": corrupt PNG (chunk " + name + " at byte " + at + " has length "
                            + Integer.toUnsignedString(length) + ")");
                }
                CRC32 crc = new CRC32();
                crc.update(type);
                for (int left = length; left > 0; ) {
                    int n = in.read(buffer, 0, Math.min(buffer.length, left));
                    if (n < 0) throw new EOFException();
                    crc.update(buffer, 0, n);
                    left -= n;
                }
                if (in.readInt() != (int) crc.getValue()) {
                    throw new IOException(file + ": corrupt PNG (chunk " + name + " at byte " + at + " fails its CRC)");
                }
                if (name.equals("PLTE")) paletteEntries = length / 3;
                if (name.equals("IEND")) return paletteEntries;
                at += 12L + length;
            }
        } catch (EOFException e) {
            throw new IOException(file + ": corrupt PNG (ends inside a chunk)", e);
        }
    }

    private static BufferedImage decode(Path file) throws IOException {
        if (!Files.isRegularFile(file)) throw new IOException(file + ": no such file");
        try (ImageInputStream in = new FileImageInputStream(file.toFile())) {
            Iterator<ImageReader> readers = ImageIO.getImageReaders(in);
            if (!readers.hasNext()) throw new IOException(file + ": not an image (a transfer function must be a PNG)");
            ImageReader reader = readers.next();
            try {
                if (!"png".equalsIgnoreCase(reader.getFormatName())) {
                    throw new IOException(
                            file + ": a " + reader.getFormatName() + " image; a transfer function must be a PNG");
                }
                reader.setInput(in, true, true);
                long texels;
                try {
                    texels = (long) reader.getWidth(0) * reader.getHeight(0);
                } catch (IOException | RuntimeException e) {
                    throw corrupt(file, e);
                }
                if (texels == 0 || texels > MAX_TEXELS) {
                    throw new IOException(file + ": " + reader.getWidth(0) + "x" + reader.getHeight(0)
                            + " pixels is not a usable transfer function size (1 to " + MAX_TEXELS + " texels)");
                }
                try {
                    return reader.read(0);
                } catch (IOException | RuntimeException e) {
                    throw corrupt(file, e);
                }
            } finally {
                reader.dispose();
            }
        }
    }

    /** The JDK's PNG decoder reports some malformed streams with unchecked exceptions, so both kinds land here. */
    private static IOException corrupt(Path file, Exception e) {
        return new IOException(file + ": corrupt PNG (" + e.getMessage() + ")", e);
    }

    /** Grey, grey + alpha, RGB or RGBA samples straight from the raster, at their stored bit depth. */
    private static void copyComponents(Raster raster, ColorModel model, float[] table) {
        int w = raster.getWidth(), h = raster.getHeight();
        boolean grey = model.getNumColorComponents() == 1;
        boolean alpha = model.hasAlpha();
        int bands = model.getNumComponents();
        double[] maxValue = new double[bands];
        for (int band = 0; band < bands; band++) maxValue[band] = (1L << model.getComponentSize(band)) - 1;
        int[] pixel = new int[bands];
        for (int row = 0; row < h; row++) {
            int imageY = h - 1 - row;
            for (int x = 0; x < w; x++) {
                raster.getPixel(x, imageY, pixel);
                int at = (row * w + x) * 4;
                for (int c = 0; c < 3; c++) {
                    int band = grey ? 0 : c;
                    table[at + c] = (float) (pixel[band] / maxValue[band]);
                }
                table[at + 3] = alpha ? (float) (pixel[bands - 1] / maxValue[bands - 1]) : 1f;
            }
        }
    }

    /** Palette and packed images through their colour model, 8 bits per channel. */
    private static void copyArgb(BufferedImage image, float[] table) {
        int w = image.getWidth(), h = image.getHeight();
        for (int row = 0; row < h; row++) {
            int imageY = h - 1 - row;
            for (int x = 0; x < w; x++) {
                int argb = image.getRGB(x, imageY);
                int at = (row * w + x) * 4;
                table[at] = ((argb >>> 16) & 0xFF) / 255f;
                table[at + 1] = ((argb >>> 8) & 0xFF) / 255f;
                table[at + 2] = (argb & 0xFF) / 255f;
                table[at + 3] = (argb >>> 24) / 255f;
            }
        }
    }

    /** {@return the table's width W in texels (the value axis)} */
    public int width() {
        return width;
    }

    /** {@return the table's height H in texels (1 for a 1D TF; the gradient axis of a 2D one)} */
    public int height() {
        return height;
    }

    /** {@return whether every texel's opacity is zero: whatever it classifies adds nothing to a composite} */
    public boolean isTransparent() {
        for (int i = 3; i < rgba.length; i += 4) {
            if (rgba[i] > 0) return false;
        }
        return true;
    }

    /**
     * {@return the texel in column {@code x} and table row {@code row} (0 = the image's bottom row)}
     * @param x the column, from 0
     * @param row the row, from 0 at the bottom
     */
    public Rgba texel(int x, int row) {
        int at = (row * width + x) * 4;
        return new Rgba(rgba[at], rgba[at + 1], rgba[at + 2], rgba[at + 3]);
    }

    /**
     * A copy of the whole table, {@code W·H·4} floats, rows bottom first: the pixels of
     * {@code glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, W, H, 0, GL_RGBA, GL_FLOAT, …)}.
     * @return the copy
     */
    public float[] texels() {
        return rgba.clone();
    }

    /**
     * {@return the 1D lookup at value {@code v}: across the width at the vertical middle, {@code texture(tf, vec2(v,
     * 0.5))}}
     * @param v the normalized value
     */
    public Rgba lookup1D(double v) {
        return lookup2D(v, 0.5);
    }

    /**
     * {@return the 2D lookup at value {@code v} (across) and gradient magnitude {@code y} (up from the bottom row)}
     * @param v the normalized value
     * @param y the normalized gradient magnitude
     */
    public Rgba lookup2D(double v, double y) {
        double u = v * width - 0.5, t = y * height - 0.5;
        int x0 = (int) Math.floor(u), r0 = (int) Math.floor(t);
        double fx = u - x0, fy = t - r0;
        int left = clamp(x0, width) * 4, right = clamp(x0 + 1, width) * 4;
        int bottom = clamp(r0, height) * width * 4, top = clamp(r0 + 1, height) * width * 4;
        int a = bottom + left, b = bottom + right, c = top + left, d = top + right;
        return new Rgba(
                bilinear(a, b, c, d, fx, fy),
                bilinear(a + 1, b + 1, c + 1, d + 1, fx, fy),
                bilinear(a + 2, b + 2, c + 2, d + 2, fx, fy),
                bilinear(a + 3, b + 3, c + 3, d + 3, fx, fy));
    }

    /** Interpolates table entries at the bottom-left, bottom-right, top-left and top-right texels. */
    private double bilinear(int bottomLeft, int bottomRight, int topLeft, int topRight, double fx, double fy) {
        return lerp(lerp(rgba[bottomLeft], rgba[bottomRight], fx), lerp(rgba[topLeft], rgba[topRight], fx), fy);
    }

    private static int clamp(int i, int n) {
        return i < 0 ? 0 : (i >= n ? n - 1 : i);
    }

    private static double lerp(double a, double b, double f) {
        return a + (b - a) * f;
    }

    @Override
    public boolean equals(Object o) {
        // the renderer asks every frame whether its TF changed; an unchanged frame holds the same table
        if (o == this) return true;
        return o instanceof TransferFunctionImage t
                && t.width == width
                && t.height == height
                && Arrays.equals(t.rgba, rgba);
    }

    @Override
    public int hashCode() {
        return 31 * (31 * width + height) + Arrays.hashCode(rgba);
    }
}
