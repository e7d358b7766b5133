package tiger.volume.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.List;
import tiger.volume.Volume;
import tiger.volume.VolumeException;

/**
 * Where a header says a volume's voxels are and how they are stored: the grid, the byte order, the files that
 * each hold an equal share in order, and the rescale to physical values. Reading it is the same for every format
 * whose voxels are plain or deflated bytes, so the readers of those formats only parse headers into one of these.
 */
final class VoxelSource {
    private final Path file;
    private final VoxelGrid grid;
    private final ByteOrder order;
    private final List<DataPart> parts;
    private final double slope, intercept;
    private final boolean exact;

    private VoxelSource(Path file, VoxelGrid grid, ByteOrder order, List<DataPart> parts,
                        double slope, double intercept, boolean exact) {
        this.file = file;
        this.grid = grid;
        this.order = order;
        this.parts = List.copyOf(parts);
        this.slope = slope;
        this.intercept = intercept;
        this.exact = exact;
    }

    /**
     * @param file  the file messages about the volume name (the header, the folder, the slice pattern)
     * @param exact whether each part must end where its share ends: for headerless data, whose size is all that
     *              can tell wrong dims; a header format may leave other data after the voxels
     * @throws VolumeException if the parts cannot split the voxels evenly
     */
    static VoxelSource of(Path file, VoxelGrid grid, ByteOrder order, List<DataPart> parts,
                          double slope, double intercept, boolean exact) throws VolumeException {
        if (parts.isEmpty() || grid.byteCount() % parts.size() != 0 || grid.byteCount() / parts.size() % grid.type().bytes() != 0) {
            throw new VolumeException(file, parts.size() + " data files cannot hold equal shares of " + grid);
        }
        return new VoxelSource(file, grid, order, parts, slope, intercept, exact);
    }

    /** A volume in one headerless share: no rescale, nothing after the voxels. */
    static VoxelSource headerless(Path file, VoxelGrid grid, ByteOrder order, List<DataPart> parts) throws VolumeException {
        return of(file, grid, order, parts, 1, 0, true);
    }

    /**
     * Checks every part against its file's size, then allocates the volume and reads the parts into it.
     * @throws VolumeException naming the file at fault
     */
    Volume read(ReadOptions options) throws VolumeException {
        long share = grid.byteCount() / parts.size();
        for (DataPart part : parts) checkSize(part, share);
        VoxelSink sink = VoxelSink.allocate(file, grid, options);
        for (DataPart part : parts) {
            try (InputStream in = part.open()) {
                sink.read(in, share, order, part.file());
                if (exact && in.read() != -1) throw tooLong(part, share);
            } catch (IOException e) {
                throw VolumeFiles.failure(part.file(), e);
            }
        }
        return sink.build(slope, intercept);
    }

    private void checkSize(DataPart part, long share) throws VolumeException {
        long available = part.maxVoxelBytes();
        boolean plain = part.compression() == Compression.NONE;
        if (available < share) {
            throw new VolumeException(part.file(), (plain ? "holds " : "decodes to at most ") + available
                    + " bytes of voxels, less than " + describeShare(share) + " (truncated, or the header's dims are wrong)");
        }
        if (exact && plain && available > share) throw tooLong(part, share);
    }

    private VolumeException tooLong(DataPart part, long share) {
        return new VolumeException(part.file(), "holds more than " + describeShare(share)
                + " (are the dims or the voxel type wrong?)");
    }

    /** For messages: the bytes one part should hold. */
    private String describeShare(long share) {
        return parts.size() == 1 ? "the " + share + " bytes of " + grid
                : "the " + share + " bytes per file that " + parts.size() + " files of " + grid + " need";
    }
}
