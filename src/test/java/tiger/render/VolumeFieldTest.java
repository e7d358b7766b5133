package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import tiger.volume.SyntheticVolumes;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

class VolumeFieldTest {
    /** A ramp 0..7 along Z: v = k/7 at the centre of slice k. */
    private static final Volume RAMP = SyntheticVolumes.ramp(4, 4, 8, 2);

    private static double centre(int i, int n) {
        return (i + 0.5) / n;
    }

    @Test
    void voxelCentresGiveTheNormalizedVoxels() {
        VolumeField field = new VolumeField(RAMP, ValueRange.of(RAMP));
        for (int k = 0; k < 8; k++) assertEquals(k / 7.0, field.value(0.3, 0.6, centre(k, 8)), 1e-15);
    }

    @Test
    void reconstructionIsLinearBetweenCentresAndClampedOutside() {
        VolumeField field = new VolumeField(RAMP, ValueRange.of(RAMP));
        assertEquals(2.5 / 7, field.value(0.5, 0.5, 3 / 8.0), 1e-15);
        assertEquals(0, field.value(0.5, 0.5, 0.01), 1e-15);
        assertEquals(1, field.value(0.5, 0.5, 1.2), 1e-15);
    }

    @Test
    void givenRangeNormalizesAndClamps() {
        VolumeField field = new VolumeField(RAMP, new ValueRange(2, 4));
        assertEquals(0, field.value(0.5, 0.5, centre(1, 8)));
        assertEquals(0.5, field.value(0.5, 0.5, centre(3, 8)), 1e-15);
        assertEquals(1, field.value(0.5, 0.5, centre(6, 8)));
    }

    @Test
    void constantVolumeIsZero() {
        Volume constant = SyntheticVolumes.constant(3, 3, 3, 7);
        assertEquals(0, new VolumeField(constant, ValueRange.of(constant)).value(0.4, 0.5, 0.6));
        assertEquals(0, new VolumeField(constant, ValueRange.of(constant)).maxGradientMagnitude());
    }

    @Test
    void gradientIsTheCentralDifferenceOneVoxelAway() {
        VolumeField field = new VolumeField(RAMP, ValueRange.of(RAMP));
        assertEquals(1 / 7.0, field.gradientMagnitude(0.5, 0.5, centre(3, 8)), 1e-15);
        assertEquals(1 / 7.0, field.gradientMagnitude(0.5, 0.5, 0.5), 1e-15);
        assertEquals(0.5 / 7, field.gradientMagnitude(0.5, 0.5, centre(0, 8)), 1e-15, "edge voxel clamped");
        assertEquals(1 / 7.0, field.maxGradientMagnitude(), 1e-15);
    }

    @Test
    void maxGradientIsTheLargestOverVoxelCentres() {
        Volume ml = SyntheticVolumes.marschnerLobb(9);
        VolumeField field = new VolumeField(ml, ValueRange.of(ml));
        double max = 0;
        for (int k = 0; k < 9; k++) {
            for (int j = 0; j < 9; j++) {
                for (int i = 0; i < 9; i++) {
                    max = Math.max(max, field.gradientMagnitude(centre(i, 9), centre(j, 9), centre(k, 9)));
                }
            }
        }
        assertEquals(max, field.maxGradientMagnitude(), 1e-12);
    }
}
