package tiger.volume;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class VolumeHistogramTest {
    @Test
    void binsSpanTheRangeAndTheMaximumFallsInTheLast() {
        Volume v = TestVolumes.of(4, 2, 1, 0, 1, 2, 3, 4, 5, 6, 8);
        assertArrayEquals(new long[] {2, 2, 2, 2}, v.histogram(4));
        assertArrayEquals(
                new long[] {7, 1},
                TestVolumes.of(4, 2, 1, 0, 0, 0, 0, 0, 0, 0, 1).histogram(2));
    }

    @Test
    void binsSpanAGivenRangeAndValuesOutsideItFallInTheEndBins() {
        Volume v = TestVolumes.of(4, 2, 1, 0, 1, 2, 3, 4, 5, 6, 8);
        // [2, 6] in 2 bins of width 2: 0 1 2 3 in the first, 4 5 6 8 in the last (6 is the top, 8 above it)
        assertArrayEquals(new long[] {4, 4}, v.histogram(2, new ValueRange(2, 6)));
        assertArrayEquals(new long[] {8, 0}, v.histogram(2, new ValueRange(3, 3)), "an empty range: bin 0");
    }

    @Test
    void constantVolumeCountsEverythingInTheFirstBin() {
        assertArrayEquals(
                new long[] {6, 0, 0}, TestVolumes.of(3, 2, 1, 5, 5, 5, 5, 5, 5).histogram(3));
    }

    @Test
    void binsArePhysicalValues() {
        Volume v = TestVolumes.random(16, 16, 4, VoxelType.INT16, -2, 50);
        long[] counts = v.histogram(10);
        long total = 0;
        for (long c : counts) total += c;
        assertEquals(v.voxelCount(), total);
        assertTrue(counts[0] > 0 && counts[9] > 0, "the extremes land in the end bins");
    }
}
