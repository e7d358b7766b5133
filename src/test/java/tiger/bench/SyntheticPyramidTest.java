package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.zarr.Halving;
import tiger.volume.zarr.HttpStore;
import tiger.volume.zarr.OmeZarr;

/**
 * A small synthetic pyramid (300×260×140, 4 levels) read back over HTTP from {@link StoreServer} through
 * {@link HttpStore}: level 0 equals {@link SyntheticPyramid#value} at every voxel, exactly, and each further level
 * equals {@link Halving#halve} of the level below as read, exactly; the chunks beyond the tissue are left out (the
 * server answers 404, read as the fill value 0), and the stored chunks take under a third of the voxels' bytes.
 */
@Timeout(value = 120, unit = TimeUnit.SECONDS)
class SyntheticPyramidTest {
    @TempDir
    Path dir;

    @Test
    void theStoreReadsBackOverHttpAsGenerated() throws IOException {
        int[] size = {300, 260, 140};
        Path out = dir.resolve("large.ome.zarr");
        SyntheticPyramid.Report report = SyntheticPyramid.write(out, size, 2);
        assertEquals(4, report.levels().size());
        assertTrue(report.chunksOmitted() > 0, "corner chunks lie outside the tissue");
        long files;
        try (var walk = Files.walk(out)) {
            files = walk.filter(f -> f.getFileName().toString().matches("\\d+\\.\\d+\\.\\d+"))
                    .count();
        }
        assertEquals(report.chunksWritten(), files);
        long voxelBytes = 2L * report.voxels();
        assertTrue(report.storedBytes() * 3 < voxelBytes, report.storedBytes() + " of " + voxelBytes + " bytes");
        try (StoreServer server = new StoreServer(out, 4)) {
            OmeZarr image = OmeZarr.open(new HttpStore(server.uri(), HttpStore.Limits.defaults()));
            assertEquals(4, image.levelCount());
            assertEquals(Optional.of(SyntheticPyramid.VALUE_RANGE), image.valueRange(), "omero's window");
            Volume level = image.readVolume(0);
            ValueRange data = ValueRange.of(level);
            assertTrue(
                    data.lo() >= SyntheticPyramid.VALUE_RANGE.lo() && data.hi() <= SyntheticPyramid.VALUE_RANGE.hi(),
                    "the window bounds the data's " + data);
            for (int z = 0; z < size[2]; z++) {
                for (int y = 0; y < size[1]; y++) {
                    for (int x = 0; x < size[0]; x++) {
                        if (level.stored(level.index(x, y, z)) != SyntheticPyramid.value(x, y, z, size)) {
                            throw new AssertionError("voxel " + x + "," + y + "," + z + ": "
                                    + level.stored(level.index(x, y, z)) + ", generated "
                                    + SyntheticPyramid.value(x, y, z, size));
                        }
                    }
                }
            }
            for (int l = 1; l < image.levelCount(); l++) {
                Volume expected = Halving.halve(level);
                level = image.readVolume(l);
                assertEquals(expected.nx(), level.nx());
                assertEquals(expected.nz(), level.nz());
                assertEquals(expected.data(), level.data(), "level " + l);
            }
            // .zattrs, 4 .zarray, and every chunk once: the omitted ones as 404s
            assertEquals(5 + report.chunksWritten() + report.chunksOmitted(), server.requests());
        }
    }
}
