package tiger.volume.io;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import tiger.volume.Volume;
import tiger.volume.VolumeException;

/**
 * One headerless file, plain or gzip-compressed, read with the options' {@link RawLayout}. With {@code nz = 0}
 * the slice count is the size of a plain file divided by the size of one slice.
 */
final class RawReader implements VolumeReader {
    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        return options.raw().isPresent() && Files.isRegularFile(path);
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        RawLayout layout = options.raw().orElseThrow();
        DataPart part = DataPart.sniffed(path);
        long nz = layout.nz() != 0 ? layout.nz() : slicesInFile(path, part, layout);
        VoxelGrid grid = VoxelGrid.checked(
                path, layout.nx(), layout.ny(), nz, layout.type(), layout.sx(), layout.sy(), layout.sz());
        return VoxelSource.headerless(path, grid, layout.order(), List.of(part)).read(options);
    }

    /** The slice count of a plain raw file: its size over one slice's, which must divide it. */
    static long slicesInFile(Path path, DataPart part, RawLayout layout) throws VolumeException {
        if (part.compression() != Compression.NONE) {
            throw new VolumeException(path, "is compressed, so its slice count cannot come from its size; give nz");
        }
        long size = VolumeFiles.size(path),
                slice = (long) layout.nx() * layout.ny() * layout.type().bytes();
        if (size == 0 || size % slice != 0) {
            throw new VolumeException(
                    path,
                    "holds " + size + " bytes, not a whole number of " + layout.nx() + "x" + layout.ny() + " "
                            + layout.type().label() + " slices of " + slice + " bytes");
        }
        return size / slice;
    }
}
