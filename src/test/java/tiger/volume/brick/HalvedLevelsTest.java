package tiger.volume.brick;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import tiger.volume.TestVolumes;
import tiger.volume.Volume;
import tiger.volume.VoxelType;
import tiger.volume.io.ReadOptions;
import tiger.volume.zarr.Halving;

/**
 * Levels derived on demand from a memory-mapped raw file equal {@link Halving#halve} applied level by level to the
 * volume in memory, exactly, for every voxel type over odd dims (37×23×11 down to 3×2×1, odd far edges at every level), read as whole levels with an apron and as small boxes inside, with
 * finer blocks read whole and one slice at a time.
 */
class HalvedLevelsTest {
    @TempDir
    Path dir;

    @ParameterizedTest
    @EnumSource(VoxelType.class)
    void derivedLevelsEqualHalvingLevelByLevel(VoxelType type) throws IOException {
        Volume v = TestVolumes.random(37, 23, 11, type, 1, 0);
        Path file = dir.resolve("v.raw");
        Files.write(file, TestVolumes.storedBytes(v, ByteOrder.LITTLE_ENDIAN));
        BrickSource raw = MappedRawBrickSource.open(
                file,
                ReadOptions.builder()
                        .raw(37, 23, 11, type, ByteOrder.LITTLE_ENDIAN, 1, 1, 1)
                        .build());
        // blocks of any size, and of one slice at a time
        for (HalvedLevels levels : new HalvedLevels[] {new HalvedLevels(raw, 3), new HalvedLevels(raw, 3, 1)}) {
            assertLevelsHalve(v, levels);
        }
    }

    private static void assertLevelsHalve(Volume v, HalvedLevels levels) {
        VoxelType type = v.type();
        assertEquals(5, levels.levelCount()); // 37, 19, 10, 5, 3
        Volume expected = v;
        for (int l = 0; l < levels.levelCount(); l++) {
            int[] dims = {expected.nx(), expected.ny(), expected.nz()};
            assertArrayEquals(dims, levels.dimensions(l), "level " + l);
            int[][][] boxes = {
                {{-1, -1, -1}, {dims[0] + 2, dims[1] + 2, dims[2] + 2}},
                {{dims[0] / 2, dims[1] / 3, 0}, {2, 1, Math.max(1, dims[2] / 2)}}
            };
            for (int[][] box : boxes) {
                assertArrayEquals(
                        Boxes.clamped(expected, box[0], box[1]),
                        Boxes.read(levels, l, box[0], box[1]),
                        type + " level " + l + " box " + Arrays.deepToString(box));
            }
            if (l + 1 < levels.levelCount()) expected = Halving.halve(expected);
        }
        assertArrayEquals(new double[] {16, 16, 16}, levels.scale(4));
    }
}
