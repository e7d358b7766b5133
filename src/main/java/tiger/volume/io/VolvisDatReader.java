package tiger.volume.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * The volvis {@code .dat} format the original Tiger read with {@code loadDat}: three unsigned 16-bit little-endian
 * dims, then exactly that many unsigned 16-bit little-endian voxels. It has no magic and no spacing (1 is used),
 * so the file must be exactly as long as its dims say.
 */
final class VolvisDatReader implements VolumeReader {
    private static final int HEADER_BYTES = 6;

    @Override
    public boolean canRead(Path path, byte[] head, ReadOptions options) {
        return path.getFileName() != null
                && path.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".dat");
    }

    @Override
    public Volume read(Path path, ReadOptions options) throws VolumeException {
        ByteBuffer dims;
        try (InputStream in = VolumeFiles.open(path)) {
            dims = ByteBuffer.wrap(in.readNBytes(HEADER_BYTES)).order(ByteOrder.LITTLE_ENDIAN);
        } catch (IOException e) {
            throw VolumeFiles.failure(path, e);
        }
        if (dims.remaining() < HEADER_BYTES) throw new VolumeException(path, "is shorter than the 6-byte .dat header");
        VoxelGrid grid = VoxelGrid.checked(
                path,
                dims.getShort(0) & 0xFFFF,
                dims.getShort(2) & 0xFFFF,
                dims.getShort(4) & 0xFFFF,
                VoxelType.UINT16,
                1,
                1,
                1);
        DataPart voxels = new DataPart(path, HEADER_BYTES, Compression.NONE, 0);
        return VoxelSource.headerless(path, grid, ByteOrder.LITTLE_ENDIAN, List.of(voxels))
                .read(options);
    }
}
