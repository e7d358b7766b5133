package tiger.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import tiger.volume.TestVolumes;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

/**
 * {@link OmeZarrWriter} then {@link OmeZarr}, for every voxel type over its whole range with odd dims and a rescale:
 * level 0 reads back byte for byte with its spacing and rescale; every coarser level equals the 2×2×2 mean computed
 * here from the finer level (integers rounded half up, odd far edges averaging the voxels they hold), with twice its
 * spacing and its first centre half a finer voxel further on.
 */
class PyramidRoundTripTest {
    @TempDir
    Path dir;

    @ParameterizedTest
    @EnumSource(VoxelType.class)
    void levelZeroIsExactAndEachLevelTheMeanOfTheOneBelow(VoxelType type) {
        Volume v = TestVolumes.random(131, 67, 9, type, 2, -1024);
        List<Volume> written = OmeZarrWriter.write(v, dir.resolve("v.ome.zarr"));
        OmeZarr image = OmeZarr.open(new LocalStore(dir.resolve("v.ome.zarr")));
        assertEquals(3, image.levelCount()); // 131 -> 66 -> 33: the largest side at most 64
        assertEquals(written.size(), image.levelCount());
        Volume level0 = image.readVolume(0);
        assertEquals(v.toString(), level0.toString());
        assertEquals(v.data(), level0.data());
        assertEquals(2, level0.slope());
        assertEquals(-1024, level0.intercept());
        ValueRange window =
                image.valueRange().orElseThrow(); // omero's window, rescaled: exact up to the rescale's rounding
        assertEquals(v.min(), window.lo(), 1e-12 * Math.max(1, Math.abs(v.min())));
        assertEquals(v.max(), window.hi(), 1e-12 * Math.max(1, Math.abs(v.max())));
        Volume finer = level0;
        double[] centre = {0, 0, 0};
        for (int l = 1; l < image.levelCount(); l++) {
            Volume coarse = image.readVolume(l);
            assertEquals((finer.nx() + 1) / 2, coarse.nx());
            assertEquals((finer.ny() + 1) / 2, coarse.ny());
            assertEquals(finer.nz() == 1 ? 1 : (finer.nz() + 1) / 2, coarse.nz());
            assertArrayEquals(
                    new double[] {2 * finer.sx(), 2 * finer.sy(), (finer.nz() == 1 ? 1 : 2) * finer.sz()},
                    image.level(l).scale(),
                    0);
            centre[0] += finer.sx() / 2;
            centre[1] += finer.sy() / 2;
            centre[2] += finer.nz() == 1 ? 0 : finer.sz() / 2;
            assertArrayEquals(centre, image.level(l).translation(), 1e-12);
            for (int k = 0; k < coarse.nz(); k++) {
                for (int j = 0; j < coarse.ny(); j++) {
                    for (int i = 0; i < coarse.nx(); i++) {
                        assertEquals(
                                mean(finer, i, j, k, coarse.nz() == finer.nz()),
                                coarse.stored(coarse.index(i, j, k)),
                                0,
                                "level " + l + " voxel " + i + "," + j + "," + k);
                    }
                }
            }
            finer = coarse;
        }
    }

    /** The stored value of the coarse voxel (i, j, k): the mean of the finer block, rounded as the type needs. */
    private static double mean(Volume finer, int i, int j, int k, boolean keepZ) {
        double sum = 0;
        int n = 0;
        int zs = keepZ ? k : 2 * k, ze = keepZ ? k + 1 : Math.min(finer.nz(), 2 * k + 2);
        for (int z = zs; z < ze; z++) {
            for (int y = 2 * j; y < Math.min(finer.ny(), 2 * j + 2); y++) {
                for (int x = 2 * i; x < Math.min(finer.nx(), 2 * i + 2); x++) {
                    sum += finer.stored(finer.index(x, y, z));
                    n++;
                }
            }
        }
        double mean = sum / n;
        switch (finer.type()) {
            case FLOAT32:
                return (float) mean;
            case FLOAT64:
                return mean;
            default:
                return Math.floor(mean + 0.5);
        }
    }
}
