package tiger.volume.io;

import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.DataBuffer;
import java.awt.image.Raster;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Path;
import java.util.Iterator;
import java.util.List;
import java.util.concurrent.CancellationException;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * A slice series of greyscale images, one PNG or TIFF per slice, decoded with ImageIO: 8-bit images give uint8,
 * 16-bit ones uint16 (int16 for signed TIFF). Dims and type come from the first image, whose size is checked
 * against the files before the volume is allocated; spacing from the options' layout when given (whose dims and
 * type must then match the images), else 1.
 */
final class ImageSlices {
    static final int MAGIC_BYTES = 8;
    private static final byte[] PNG = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    private static final byte[] TIFF_LE = {'I', 'I', 42, 0};
    private static final byte[] TIFF_BE = {'M', 'M', 0, 42};

    private ImageSlices() {}

    static boolean isImage(byte[] head) {
        return startsWith(head, PNG) || startsWith(head, TIFF_LE) || startsWith(head, TIFF_BE);
    }

    static Volume read(Path series, List<Path> files, ReadOptions options) throws VolumeException {
        VoxelSink sink = null;
        for (int k = 0; k < files.size(); k++) {
            Path file = files.get(k);
            try (ImageInputStream in = ImageIO.createImageInputStream(file.toFile())) {
                ImageReader reader = readerFor(file, in);
                try {
                    reader.setInput(in, true, true);
                    if (sink == null) sink = allocate(series, files, reader, options);
                    copy(file, reader, sink);
                } finally {
                    reader.dispose();
                }
            } catch (CancellationException e) {
                throw e;
            } catch (IOException | RuntimeException e) {
                // ImageIO reports undecodable images with unchecked exceptions as well as IOExceptions
                throw new VolumeException(file, "cannot decode the image: " + e, e);
            }
        }
        return sink.build(1, 0);
    }

    private static ImageReader readerFor(Path file, ImageInputStream in) throws VolumeException {
        Iterator<ImageReader> readers = in == null ? null : ImageIO.getImageReaders(in);
        if (readers == null || !readers.hasNext()) throw new VolumeException(file, "no image reader for this file");
        return readers.next();
    }

    /** Allocates the volume from the first image's header, before any image is decoded. */
    private static VoxelSink allocate(Path series, List<Path> files, ImageReader first, ReadOptions options)
            throws IOException, VolumeException {
        int width = first.getWidth(0), height = first.getHeight(0);
        VoxelType type = voxelType(
                files.get(0), first.getRawImageType(0).getSampleModel().getDataType());
        RawLayout layout = options.raw().orElse(null);
        if (layout != null && (layout.nx() != width || layout.ny() != height || layout.type() != type)) {
            throw new VolumeException(
                    files.get(0),
                    "is a " + width + "x" + height + " " + type.label() + " image, but the" + " layout given says "
                            + layout.nx() + "x" + layout.ny() + " "
                            + layout.type().label());
        }
        double[] spacing =
                layout != null ? new double[] {layout.sx(), layout.sy(), layout.sz()} : new double[] {1, 1, 1};
        VoxelGrid grid =
                VoxelGrid.checked(series, width, height, files.size(), type, spacing[0], spacing[1], spacing[2]);
        long encoded = 0;
        for (Path file : files) encoded += VolumeFiles.size(file);
        if (grid.byteCount() > Compression.ZLIB.maxDecoded(encoded)) {
            throw new VolumeException(
                    files.get(0),
                    "image header claims " + width + "x" + height + " pixels, more than " + files.size() + " files of "
                            + encoded + " bytes can hold");
        }
        return VoxelSink.allocate(series, grid, options);
    }

    private static void copy(Path file, ImageReader reader, VoxelSink sink) throws IOException, VolumeException {
        BufferedImage image = reader.read(0);
        Raster raster = image.getRaster();
        VoxelGrid grid = sink.grid();
        boolean grey = raster.getNumBands() == 1
                && image.getColorModel().getColorSpace().getType() == ColorSpace.TYPE_GRAY;
        if (raster.getWidth() != grid.nx()
                || raster.getHeight() != grid.ny()
                || !grey
                || voxelType(file, raster.getDataBuffer().getDataType()) != grid.type()) {
            throw new VolumeException(
                    file,
                    "is a " + raster.getWidth() + "x" + raster.getHeight()
                            + (grey ? " greyscale" : " colour")
                            + " image, where the series needs " + grid.nx() + "x" + grid.ny()
                            + " greyscale " + grid.type().label() + " like its first slice");
        }
        ByteBuffer slice = sink.next((int) grid.sliceBytes());
        int[] row = new int[grid.nx()];
        for (int y = 0; y < grid.ny(); y++) {
            raster.getSamples(0, y, grid.nx(), 1, 0, row);
            for (int sample : row) {
                if (grid.type() == VoxelType.UINT8) slice.put((byte) sample);
                else slice.putShort((short) sample);
            }
        }
    }

    private static VoxelType voxelType(Path file, int dataType) throws VolumeException {
        switch (dataType) {
            case DataBuffer.TYPE_BYTE:
                return VoxelType.UINT8;
            case DataBuffer.TYPE_USHORT:
                return VoxelType.UINT16;
            case DataBuffer.TYPE_SHORT:
                return VoxelType.INT16;
            default:
                throw new VolumeException(file, "is not an 8- or 16-bit greyscale image");
        }
    }

    private static boolean startsWith(byte[] head, byte[] magic) {
        if (head.length < magic.length) return false;
        for (int n = 0; n < magic.length; n++) {
            if (head[n] != magic[n]) return false;
        }
        return true;
    }
}
