package tiger.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class SyntheticVolumesTest {
    @Test
    void marschnerLobbFollowsItsFormulaAtTheVoxelCentres() {
        Volume ml = SyntheticVolumes.marschnerLobb();
        assertEquals(41, ml.nx());
        assertEquals(41, ml.nz());
        assertEquals(VoxelType.FLOAT32, ml.type());
        // voxel 20 of 41 is the grid's centre (0, 0, 0): (1 − 0 + ¼(1 + cos 12π))/2.5 = 0.6
        assertEquals(0.6, ml.value(20, 20, 20), 1e-7);
        // voxel (40, 20, 0) sits at x = 40/41, y = 0, z = −40/41
        double x = 40 / 41.0, z = -40 / 41.0;
        double expected =
                (1 - Math.sin(Math.PI * z / 2) + 0.25 * (1 + Math.cos(12 * Math.PI * Math.cos(Math.PI * x / 2)))) / 2.5;
        assertEquals(expected, ml.value(40, 20, 0), 1e-7);
        assertEquals(0, ml.min(), 0.02);
        assertEquals(1, ml.max(), 0.02);
    }

    @Test
    void smallGeneratorsHoldWhatTheirNamesSay() {
        Volume constant = SyntheticVolumes.constant(2, 3, 4, 5);
        assertEquals(5, constant.min());
        assertEquals(5, constant.max());
        Volume voxel = SyntheticVolumes.brightVoxel(3, 3, 3, 2, 1, 0);
        assertEquals(1, voxel.value(2, 1, 0));
        assertEquals(0, voxel.value(1, 1, 0));
        assertEquals(1, voxel.max());
        Volume ramp = SyntheticVolumes.ramp(2, 5, 3, 1);
        assertEquals(3, ramp.value(1, 3, 2));
        assertEquals(4, ramp.max());
        Volume sphere = SyntheticVolumes.sphere(9, 0.5);
        assertEquals(1, sphere.value(4, 4, 4));
        assertEquals(0, sphere.value(0, 4, 4));
        assertThrows(IllegalArgumentException.class, () -> SyntheticVolumes.ramp(2, 2, 2, 3));
        assertThrows(IllegalArgumentException.class, () -> SyntheticVolumes.brightVoxel(2, 2, 2, 2, 0, 0));
    }
}
