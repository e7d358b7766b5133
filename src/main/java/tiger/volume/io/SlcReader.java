package tiger.volume.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Locale;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * SLC, the volume format of the Stony Brook VolVis system: a text header (magic {@code 11111}, dims and bits,
 * spacing, units and compression), an RGB icon, then each 8-bit slice as {@code "size X"} and that many bytes,
 * raw or run-length encoded. A run-length slice that decodes one byte short, as some writers leave it (the embryo
 * dataset), ends in a 0 voxel; any other shortfall is an error.
 */
final class SlcReader implements VolumeReader {
    private static final String MAGIC = "11111";
    /** A run of two bytes (count, value) decodes to at most 127 voxels. */
    private static final long MAX_RUN_LENGTH_RATIO = 64;

    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        String name =
                path.getFileName() == null ? "" : path.getFileName().toString().toLowerCase(Locale.ROOT);
        return new String(head, StandardCharsets.ISO_8859_1).startsWith(MAGIC + "\n") || name.endsWith(".slc");
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        HeaderFields fields = new HeaderFields(path);
        try (InputStream in = VolumeFiles.open(path)) {
            AsciiHeader header = new AsciiHeader(path, in);
            String magic = header.readLine();
            if (magic == null || !magic.trim().equals(MAGIC)) {
                throw new VolumeException(path, "does not start with the SLC magic 11111");
            }
            fields.put("dims and bits", line(header, fields));
            fields.put("spacing", line(header, fields));
            fields.put("units, source, modification and compression", line(header, fields));
            fields.put("icon size", header.readThrough('X'));
            long[] dims = fields.longs("dims and bits", 4);
            if (dims[3] != 8) throw fields.error("has " + dims[3] + " bits per voxel; only 8-bit SLC is read");
            double[] spacing = fields.doubles("spacing", 3);
            long compression = fields.longs("units, source, modification and compression", 4)[3];
            if (compression != 0 && compression != 1) {
                throw fields.error("compression " + compression + " is neither 0 (none) nor 1 (run-length)");
            }
            long[] icon = fields.longs("icon size", 2);
            if (icon[0] < 0 || icon[1] < 0 || icon[0] * icon[1] > VoxelGrid.MAX_BYTES) {
                throw fields.error("icon size is out of range");
            }
            header.skip(3 * icon[0] * icon[1]);
            VoxelGrid grid = VoxelGrid.checked(
                    path,
                    dims[0],
                    dims[1],
                    dims[2],
                    VoxelType.UINT8,
                    Math.abs(spacing[0]),
                    Math.abs(spacing[1]),
                    Math.abs(spacing[2]));
            long fileSize = VolumeFiles.size(path);
            if (grid.byteCount() > fileSize * (compression == 1 ? MAX_RUN_LENGTH_RATIO : 1)) {
                throw fields.error("header claims " + grid + ", more than the file's " + fileSize + " bytes can hold");
            }
            VoxelSink sink = VoxelSink.allocate(path, grid, options);
            for (int k = 0; k < grid.nz(); k++)
                readSlice(path, fileSize, in, header, fields, k, compression == 1, sink);
            return sink.build(1, 0);
        } catch (IOException e) {
            throw VolumeFiles.failure(path, e);
        }
    }

    private static void readSlice(
            Path path,
            long fileSize,
            InputStream in,
            AsciiHeader header,
            HeaderFields fields,
            int k,
            boolean runLength,
            VoxelSink sink)
            throws IOException, VolumeException {
        fields.put("size of slice " + k, header.readThrough('X'));
        long size = fields.longs("size of slice " + k, 1)[0];
        VoxelGrid grid = sink.grid();
        long slice = grid.sliceBytes();
        if (size < 0 || size > Math.min(2 * slice + 2, fileSize) || (!runLength && size != slice)) {
            throw new VolumeException(
                    path,
                    "slice " + k + " claims " + size + " bytes, impossible for " + grid.nx() + "x" + grid.ny()
                            + " voxels");
        }
        byte[] encoded = in.readNBytes((int) size);
        if (encoded.length < size) throw new VolumeException(path, "file ends inside slice " + k + " (truncated)");
        ByteBuffer voxels = sink.next((int) slice);
        if (runLength) decodeRuns(path, k, encoded, voxels);
        else voxels.put(encoded);
    }

    /**
     * SLC run-length code: a control byte whose low 7 bits count voxels (0 ends the slice); with the high bit set
     * that many literal bytes follow, else one byte to repeat.
     */
    private static void decodeRuns(Path path, int k, byte[] encoded, ByteBuffer voxels) throws VolumeException {
        int at = 0;
        while (at < encoded.length) {
            int control = encoded[at++] & 0xFF, count = control & 0x7F;
            if (count == 0) break;
            boolean literal = (control & 0x80) != 0;
            if (count > voxels.remaining() || at + (literal ? count : 1) > encoded.length) {
                throw new VolumeException(path, "slice " + k + " has a run-length code that overruns the slice");
            }
            if (literal) {
                voxels.put(encoded, at, count);
                at += count;
            } else {
                byte value = encoded[at++];
                for (int n = 0; n < count; n++) voxels.put(value);
            }
        }
        if (voxels.remaining() > 1) {
            throw new VolumeException(
                    path, "slice " + k + " decodes to " + voxels.position() + " of its " + voxels.limit() + " voxels");
        }
    }

    private static String line(AsciiHeader header, HeaderFields fields) throws VolumeException {
        String line = header.readLine();
        if (line == null) throw fields.error("header ends early");
        return line;
    }
}
