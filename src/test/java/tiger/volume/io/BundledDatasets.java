package tiger.volume.io;

import java.nio.ByteOrder;
import java.nio.file.Path;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * The datasets the repository itself carries in {@code datasets/} (see each folder's ATTRIBUTION.md), so that a
 * bare clone runs the real-data tests; only the large volumes come from {@code ../shared} ({@link SharedDatasets}).
 */
public final class BundledDatasets {
    /** The engine block CT, 256×256×128 8-bit little-endian raw, gzip-compressed. */
    public static final Path ENGINE = Path.of("datasets/engine/engine_256x256x128_uint8.raw.gz");

    private BundledDatasets() {}

    public static Volume engine() throws VolumeException {
        return Volumes.read(
                ENGINE,
                ReadOptions.builder()
                        .raw(256, 256, 128, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 1, 1, 1)
                        .build());
    }
}
