package tiger.stress;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Arrays;
import java.util.zip.CRC32;
import java.util.zip.Deflater;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.tf.TransferFunctionImage;

/**
 * Transfer-function PNGs built byte by byte, as no image writer would make them: each is either refused with an
 * error that names the file and says what is wrong, or converted as {@link TransferFunctionImage#read} documents.
 * TransferFunctionImageTest covers what image writers do make (8- and 16-bit RGBA, grey, RGB, palettes) and files
 * that are not PNGs at all.
 */
class BadTransferFunctionFilesTest {
    private static final int GREY = 0, RGB = 2, PALETTE = 3, GREY_ALPHA = 4, RGBA = 6;
    /** One row of two RGBA8 pixels, after its filter byte 0. */
    private static final byte[] TWO_RGBA_PIXELS = {0, 10, 20, 30, 40, 50, 60, 70, 80};

    @TempDir
    Path dir;

    /** A chunk: length, type, data and the CRC of type and data. */
    private static byte[] chunk(String type, byte[] data) {
        byte[] name = type.getBytes(StandardCharsets.US_ASCII);
        CRC32 crc = new CRC32();
        crc.update(name);
        crc.update(data);
        return ByteBuffer.allocate(12 + data.length)
                .putInt(data.length)
                .put(name)
                .put(data)
                .putInt((int) crc.getValue())
                .array();
    }

    /** {@code chunk} with the lowest bit of its data byte {@code at} flipped and its CRC left as it was. */
    private static byte[] flipped(byte[] chunk, int at) {
        byte[] copy = chunk.clone();
        copy[8 + at] ^= 1;
        return copy;
    }

    private static byte[] header(int width, int height, int bits, int colourType, boolean interlaced) {
        return chunk(
                "IHDR",
                ByteBuffer.allocate(13)
                        .putInt(width)
                        .putInt(height)
                        .put((byte) bits)
                        .put((byte) colourType)
                        .put((byte) 0)
                        .put((byte) 0)
                        .put((byte) (interlaced ? 1 : 0))
                        .array());
    }

    private static byte[] header(int width, int height, int bits, int colourType) {
        return header(width, height, bits, colourType, false);
    }

    /** The IDAT chunk of {@code scanlines} (each row with its filter byte), deflated. */
    private static byte[] data(byte... scanlines) {
        Deflater deflater = new Deflater();
        deflater.setInput(scanlines);
        deflater.finish();
        byte[] out = new byte[scanlines.length + 64];
        int n = deflater.deflate(out);
        deflater.end();
        return chunk("IDAT", Arrays.copyOf(out, n));
    }

    private static final byte[] END = chunk("IEND", new byte[0]);

    private Path png(String name, byte[]... chunks) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.writeBytes(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'});
        for (byte[] c : chunks) out.writeBytes(c);
        return Files.write(dir.resolve(name + ".png"), out.toByteArray());
    }

    private static void assertRefused(Path file, String says) {
        IOException e = assertThrows(IOException.class, () -> TransferFunctionImage.read(file), file.toString());
        assertTrue(e.getMessage().startsWith(file.toString()) && e.getMessage().contains(says), e.getMessage());
    }

    @Test
    void malformedFilesAreRefusedNamingTheFileAndTheFault() throws IOException {
        assertRefused(png("zero-width", header(0, 1, 8, RGBA), data(TWO_RGBA_PIXELS), END), "corrupt PNG");
        assertRefused(png("zero-height", header(2, 0, 8, RGBA), data(TWO_RGBA_PIXELS), END), "corrupt PNG");
        assertRefused(png("bit-depth-3", header(2, 1, 3, RGBA), data(TWO_RGBA_PIXELS), END), "corrupt PNG");
        assertRefused(png("colour-type-5", header(2, 1, 8, 5), data(TWO_RGBA_PIXELS), END), "corrupt PNG");
        assertRefused(png("no-image-data", header(2, 1, 8, RGBA), END), "corrupt PNG");
        assertRefused(png("too-little-data", header(2, 2, 8, RGBA), data(TWO_RGBA_PIXELS), END), "corrupt PNG");
        assertRefused(
                png("not-deflated", header(2, 1, 8, RGBA), chunk("IDAT", new byte[] {1, 2, 3, 4, 5, 6, 7}), END),
                "corrupt PNG");
        assertRefused(png("palette-missing", header(2, 1, 8, PALETTE), data(new byte[] {0, 0, 1}), END), "corrupt PNG");
    }

    @Test
    void corruptionTheDecoderWouldMissIsCaught() throws IOException {
        byte[] palette = chunk("PLTE", new byte[] {1, 2, 3, 4, 5, 6});
        assertRefused(
                png("width-bit-flipped", flipped(header(2, 1, 8, RGBA), 3), data(TWO_RGBA_PIXELS), END),
                "chunk IHDR at byte 8 fails its CRC");
        // without the CRC this one decodes, its second colour's blue 7/255 instead of 6/255
        assertRefused(
                png(
                        "palette-bit-flipped",
                        header(2, 1, 8, PALETTE),
                        flipped(palette, 5),
                        data(new byte[] {0, 0, 1}),
                        END),
                "chunk PLTE at byte 33 fails its CRC");
        assertRefused(
                png("cut-in-a-chunk", header(2, 1, 8, RGBA), data(TWO_RGBA_PIXELS), new byte[] {0, 0, 0, 0, 'I'}),
                "ends inside a chunk");
        assertRefused(
                png("index-past-the-palette", header(2, 1, 8, PALETTE), palette, data(new byte[] {0, 0, 5}), END),
                "pixel (1, 0) has palette index 5 of a palette of 2");
    }

    @Test
    void aHugeHeaderIsRefusedBeforeAnythingIsDecoded() throws IOException {
        Path huge = png("huge", header(100_000, 100_000, 16, RGBA), data(TWO_RGBA_PIXELS), END);
        // 10^10 texels of 8 bytes would take 80 GB to decode: the refusal must come from the header alone, at once
        assertTimeoutPreemptively(
                Duration.ofSeconds(2), () -> assertRefused(huge, "not a usable transfer function size"));
    }

    @Test
    void unusualButValidFilesConvertAsDocumented() throws IOException {
        assertTable(
                png(
                        "grey-16-alpha",
                        header(1, 1, 16, GREY_ALPHA),
                        data((byte) 0, (byte) 0x12, (byte) 0x34, (byte) 0xFF, (byte) 0xFE),
                        END),
                0x1234 / 65535f,
                0x1234 / 65535f,
                0x1234 / 65535f,
                0xFFFE / 65535f);
        assertTable(
                png(
                        "rgb-16",
                        header(1, 1, 16, RGB),
                        data((byte) 0, (byte) 0, (byte) 1, (byte) 0x80, (byte) 0, (byte) 0xFF, (byte) 0xFF),
                        END),
                1 / 65535f,
                0x8000 / 65535f,
                1,
                1);
        assertTable(
                png("grey-1", header(4, 1, 1, GREY), data((byte) 0, (byte) 0b1010_0000), END),
                1,
                1,
                1,
                1,
                0,
                0,
                0,
                1,
                1,
                1,
                1,
                1,
                0,
                0,
                0,
                1);
        assertTable(
                png("grey-2", header(4, 1, 2, GREY), data((byte) 0, (byte) 0b00_01_10_11), END),
                0,
                0,
                0,
                1,
                1 / 3f,
                1 / 3f,
                1 / 3f,
                1,
                2 / 3f,
                2 / 3f,
                2 / 3f,
                1,
                1,
                1,
                1,
                1);
        assertTable(
                png("grey-4", header(2, 1, 4, GREY), data((byte) 0, (byte) 0x5F), END),
                1 / 3f,
                1 / 3f,
                1 / 3f,
                1,
                1,
                1,
                1,
                1);
        assertTable(
                png(
                        "rgb-colour-key",
                        header(2, 1, 8, RGB),
                        chunk("tRNS", new byte[] {0, 10, 0, 20, 0, 30}),
                        data((byte) 0, (byte) 10, (byte) 20, (byte) 30, (byte) 40, (byte) 50, (byte) 60),
                        END),
                10 / 255f,
                20 / 255f,
                30 / 255f,
                0,
                40 / 255f,
                50 / 255f,
                60 / 255f,
                1);
        assertTable(
                png(
                        "grey-colour-key",
                        header(2, 1, 8, GREY),
                        chunk("tRNS", new byte[] {0, 10}),
                        data((byte) 0, (byte) 10, (byte) 20),
                        END),
                10 / 255f,
                10 / 255f,
                10 / 255f,
                0,
                20 / 255f,
                20 / 255f,
                20 / 255f,
                1);
        float[] plain = {10 / 255f, 20 / 255f, 30 / 255f, 40 / 255f, 50 / 255f, 60 / 255f, 70 / 255f, 80 / 255f};
        assertTable(
                png(
                        "gamma-ignored",
                        header(2, 1, 8, RGBA),
                        chunk("gAMA", new byte[] {0, 0, 0x27, 0x10}),
                        data(TWO_RGBA_PIXELS),
                        END),
                plain);
        // Adam7: pass 1 holds pixel (0, 0), pass 6 pixel (1, 0); passes 2 to 5 and 7 are empty for a 2×1 image
        assertTable(
                png(
                        "interlaced",
                        header(2, 1, 8, RGBA, true),
                        data(
                                (byte) 0, (byte) 10, (byte) 20, (byte) 30, (byte) 40, (byte) 0, (byte) 50, (byte) 60,
                                (byte) 70, (byte) 80),
                        END),
                plain);
        assertTable(png("no-end-chunk", header(2, 1, 8, RGBA), data(TWO_RGBA_PIXELS)), plain);
    }

    private static void assertTable(Path file, float... rgba) throws IOException {
        assertArrayEquals(rgba, TransferFunctionImage.read(file).texels(), 1e-7f, file.toString());
    }
}
