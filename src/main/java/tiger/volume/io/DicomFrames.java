package tiger.volume.io;

import java.awt.image.Raster;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import tiger.volume.VolumeException;

/**
 * One frame of a DICOM image as a volume's slice holds it, little-endian: native frames read (and swapped, and
 * 1-bit samples unpacked to one byte each), RLE and 12-bit JPEG frames decoded here, other JPEG frames through
 * ImageIO, whose TwelveMonkeys reader takes baseline, 8-bit extended and lossless (process 14) JPEG. For images that
 * cannot be copied
 * from the file as they are (see {@link DicomImage#copiesFrames}).
 */
final class DicomFrames {
    private DicomFrames() {}

    /** Frame {@code n} of {@code image}: {@link DicomImage#sliceBytes} bytes. */
    static byte[] read(DicomImage image, int n) throws VolumeException {
        if (!image.syntax().encapsulated()) return nativeFrame(image, n);
        // RLE takes any whole number of bytes per sample (one segment each); JPEG has no 32-bit samples
        if (image.bitsAllocated() == 1 || (image.bitsAllocated() == 32 && image.syntax() != DicomSyntax.RLE)) {
            throw new VolumeException(
                    image.file(),
                    image.bitsAllocated() + "-bit samples in " + image.syntax().label
                            + " are not read; gdcmconv --raw IN OUT makes them native");
        }
        byte[] encoded = encapsulatedFrame(image, n);
        int samples = image.rows() * image.columns(), bytes = image.bitsAllocated() / 8;
        if (image.syntax() == DicomSyntax.RLE) return RleDecoder.decode(image.file(), encoded, samples, bytes);
        return jpeg(image, encoded);
    }

    private static byte[] nativeFrame(DicomImage image, int n) throws VolumeException {
        DicomPixelData pixels = image.pixels();
        int samples = image.rows() * image.columns();
        long firstBit = image.bitsAllocated() == 1 ? (long) n * samples : 0;
        long start = image.bitsAllocated() == 1 ? firstBit / 8 : n * image.frameBytes();
        int count = (int) (image.bitsAllocated() == 1 ? (firstBit + samples + 7) / 8 - start : image.frameBytes());
        byte[] stored;
        DataPart part = pixels.isDeflated()
                ? new DataPart(image.file(), pixels.streamStart(), Compression.DEFLATE, pixels.offset() + start)
                : new DataPart(image.file(), pixels.offset() + start, Compression.NONE, 0);
        try (InputStream in = part.open()) {
            stored = in.readNBytes(count);
        } catch (IOException e) {
            throw VolumeFiles.failure(image.file(), e);
        }
        if (stored.length < count) throw new VolumeException(image.file(), "pixel data end inside frame " + n);
        if (image.bitsAllocated() == 1) return unpackBits(stored, (int) (firstBit % 8), samples);
        if (image.order() == ByteOrder.BIG_ENDIAN)
            VoxelSink.swapBytes(stored, stored.length, image.bitsAllocated() / 8);
        return stored;
    }

    /** 1-bit samples, least significant bit first, from bit {@code first} of {@code packed} on, one byte each. */
    private static byte[] unpackBits(byte[] packed, int first, int samples) {
        byte[] out = new byte[samples];
        for (int s = 0; s < samples; s++) {
            int bit = first + s;
            out[s] = (byte) (packed[bit >> 3] >> (bit & 7) & 1);
        }
        return out;
    }

    /** The encoded bytes of frame {@code n}: its fragments, found one per frame, by the offset table, or by JPEG's SOI. */
    private static byte[] encapsulatedFrame(DicomImage image, int n) throws VolumeException {
        Path file = image.file();
        List<DicomPixelData.Fragment> all = image.pixels().fragments(), mine = new ArrayList<>();
        long[] table = image.pixels().offsetTable();
        try (FileChannel channel = FileChannel.open(file, StandardOpenOption.READ)) {
            if (image.frames() == 1) {
                mine = all;
            } else if (table.length == image.frames()) {
                long base = all.get(0).itemStart(),
                        from = table[n],
                        to = n + 1 < table.length ? table[n + 1] : Long.MAX_VALUE;
                for (DicomPixelData.Fragment f : all) {
                    if (f.itemStart() - base >= from && f.itemStart() - base < to) mine.add(f);
                }
            } else if (all.size() == image.frames()) {
                mine = List.of(all.get(n));
            } else if (image.syntax().jpeg()) {
                mine = jpegFrame(channel, all, n);
            }
            if (mine.isEmpty()) {
                throw new VolumeException(
                        file,
                        "frame " + n + " of " + image.frames() + " cannot be found among " + all.size()
                                + " fragments without an offset table");
            }
            long total = 0;
            for (DicomPixelData.Fragment f : mine) total += f.length();
            if (total > channel.size())
                throw new VolumeException(file, "fragments of " + total + " bytes exceed the file");
            ByteBuffer bytes = ByteBuffer.allocate((int) total);
            for (DicomPixelData.Fragment f : mine) {
                long at = f.offset();
                for (long end = at + f.length(); at < end; ) {
                    int got = channel.read(bytes, at);
                    if (got < 0) throw new VolumeException(file, "ends inside a pixel data fragment");
                    at += got;
                }
            }
            return bytes.array();
        } catch (IOException e) {
            throw VolumeFiles.failure(file, e);
        }
    }

    /** The fragments of JPEG frame {@code n}: a frame starts with a fragment that starts with SOI (FF D8). */
    private static List<DicomPixelData.Fragment> jpegFrame(
            FileChannel channel, List<DicomPixelData.Fragment> all, int n) throws IOException {
        List<DicomPixelData.Fragment> mine = new ArrayList<>();
        int frame = -1;
        ByteBuffer soi = ByteBuffer.allocate(2);
        for (DicomPixelData.Fragment f : all) {
            soi.clear();
            channel.read(soi, f.offset());
            if (soi.position() == 2 && (soi.get(0) & 0xFF) == 0xFF && (soi.get(1) & 0xFF) == 0xD8) frame++;
            if (frame == n) mine.add(f);
        }
        return mine;
    }

    /**
     * A JPEG frame's one band of samples, checked against the image's size first: 12-bit DCT frames by
     * {@link JpegDctDecoder} (ImageIO refuses their precision), others through ImageIO.
     */
    private static byte[] jpeg(DicomImage image, byte[] encoded) throws VolumeException {
        Path file = image.file();
        if (JpegDctDecoder.decodesTwelveBit(encoded)) {
            int[] samples = JpegDctDecoder.decode(file, encoded, image.columns(), image.rows(), image.bitsAllocated());
            return littleEndian(samples, image.bitsAllocated() / 8);
        }
        try (ImageInputStream in = ImageIO.createImageInputStream(new ByteArrayInputStream(encoded))) {
            Iterator<ImageReader> readers = ImageIO.getImageReaders(in);
            if (!readers.hasNext()) throw new VolumeException(file, image.syntax().label + " frame is not JPEG data");
            ImageReader reader = readers.next();
            try {
                reader.setInput(in);
                if (reader.getWidth(0) != image.columns() || reader.getHeight(0) != image.rows()) {
                    throw new VolumeException(
                            file,
                            "JPEG frame is " + reader.getWidth(0) + "x" + reader.getHeight(0)
                                    + " where the header says " + image.columns() + "x" + image.rows());
                }
                Raster raster = reader.readRaster(0, null);
                if (raster.getNumBands() != 1) {
                    throw new VolumeException(
                            file,
                            "JPEG frame has " + raster.getNumBands() + " components; only"
                                    + " greyscale images are read as volumes");
                }
                int[] samples = raster.getSamples(
                        raster.getMinX(), raster.getMinY(), raster.getWidth(), raster.getHeight(), 0, (int[]) null);
                return littleEndian(samples, image.bitsAllocated() / 8);
            } finally {
                reader.dispose();
            }
        } catch (IOException | RuntimeException e) {
            // ImageIO reports corrupt JPEG data as IIOException, and some malformed headers as runtime exceptions
            throw new VolumeException(file, image.syntax().label + " frame cannot be decoded: " + e.getMessage(), e);
        }
    }

    /** Samples as a volume's slice holds them: {@code bytes} (1 or 2) each, little-endian. */
    private static byte[] littleEndian(int[] samples, int bytes) {
        ByteBuffer out = ByteBuffer.allocate(samples.length * bytes).order(ByteOrder.LITTLE_ENDIAN);
        for (int v : samples) {
            if (bytes == 1) out.put((byte) v);
            else out.putShort((short) v);
        }
        return out.array();
    }
}
