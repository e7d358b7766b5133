package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

import org.junit.jupiter.api.Test;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;
import tiger.volume.VoxelType;

class EightBitVolumeTest {
    @Test
    void keepsRangeAndEveryValueWithinHalfAQuantizationStep() {
        Volume ml = SyntheticVolumes.marschnerLobb(17);
        Volume eight = EightBitVolume.of(ml);
        assertEquals(VoxelType.UINT8, eight.type());
        assertEquals(ml.min(), eight.min(), 1e-12);
        assertEquals(ml.max(), eight.max(), 1e-9);
        double halfStep = (ml.max() - ml.min()) / 255 / 2;
        for (int k = 0; k < ml.nz(); k++) {
            for (int j = 0; j < ml.ny(); j++) {
                for (int i = 0; i < ml.nx(); i++)
                    assertEquals(ml.value(i, j, k), eight.value(i, j, k), halfStep + 1e-9);
            }
        }
    }

    @Test
    void keepsTheAffine() {
        tiger.math.Mat4 affine = tiger.math.Mat4.ofRows(0, 0, -2, 1, 1.5, 0, 0, 2, 0, 3, 0, 3, 0, 0, 0, 1);
        Volume placed = SyntheticVolumes.marschnerLobb(9).withAffine(affine);
        assertSame(affine, EightBitVolume.of(placed).affine().orElseThrow());
    }
}
