package tiger.volume.io;

import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import tiger.volume.Volume;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;

/**
 * The datasets the repository itself carries in {@code datasets/} (see each folder's ATTRIBUTION.md), so that a
 * bare clone runs the real-data tests: the engine CT and the small VTKData volumes (headsq, headmr, avg152T1,
 * hydrogen, ironprot, neghip), 5 MB in all. Only the larger volumes come from {@code ../shared}
 * ({@link SharedDatasets}), and their tests skip without it.
 */
public final class BundledDatasets {
    private static final Path ROOT = Path.of("datasets");
    /** The engine block CT, 256×256×128 8-bit little-endian raw, gzip-compressed. */
    public static final Path ENGINE = ROOT.resolve("engine/engine_256x256x128_uint8.raw.gz");

    private BundledDatasets() {}

    /**
     * The bundled dataset's folder, named as in {@code ../shared/datasets}; a test run outside the checkout's root
     * fails here, saying where it looked, rather than skipping.
     */
    static Path folder(String name) {
        Path folder = ROOT.resolve(name);
        if (!Files.isDirectory(folder)) {
            throw new AssertionError("bundled dataset folder " + folder.toAbsolutePath() + " is missing");
        }
        return folder;
    }

    public static Volume engine() throws VolumeException {
        return Volumes.read(
                ENGINE,
                ReadOptions.builder()
                        .raw(256, 256, 128, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 1, 1, 1)
                        .build());
    }
}
