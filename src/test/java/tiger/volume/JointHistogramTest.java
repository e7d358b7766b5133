package tiger.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class JointHistogramTest {
    @Test
    void countsEveryVoxelOnceAtItsValueAndGradient() {
        // a ramp along x: values spread evenly, and every interior voxel has the same gradient (|g| = gmax)
        Volume ramp = SyntheticVolumes.ramp(16, 5, 3, 0);
        long[][] h = JointHistogram.compute(ramp, ValueRange.of(ramp), 16, 4, TaskProgress.NONE);
        long total = 0, top = 0;
        for (long[] row : h) {
            for (int g = 0; g < row.length; g++) {
                total += row[g];
                if (g == 3) top += row[g];
            }
        }
        assertEquals(16 * 5 * 3, total);
        // the two edge columns difference one voxel only (clamped): half the magnitude, bin 2 of 4
        assertEquals(14 * 5 * 3, top);
        assertEquals(5 * 3, h[0][2] + h[0][1]);
        assertEquals(5 * 3, h[15][2] + h[15][1]);
        assertEquals(5 * 3, h[7][3]);
    }

    @Test
    void aConstantVolumeHasNoGradient() {
        Volume c = SyntheticVolumes.constant(4, 4, 4, 7);
        long[][] h = JointHistogram.compute(c, ValueRange.of(c), 8, 8, TaskProgress.NONE);
        assertEquals(64, h[0][0]);
    }
}
