package tiger.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.ByteBuffer;
import org.junit.jupiter.api.Test;

/**
 * The gradient grid's layout as the renderer uploads it: sizes with the ghost layer, the byte count, a read-only
 * little-endian view whose shorts are the texels, and a magnitude pass that agrees with the grid it builds.
 */
class GradientGridTest {
    @Test
    void theGridIsTheVolumePlusItsGhostLayerFourShortsAVoxel() {
        Volume v = TestVolumes.random(5, 4, 3, VoxelType.INT16, 1, 0);
        ValueRange range = ValueRange.of(v);
        GradientVolume g = GradientVolume.compute(v, range);
        assertEquals(5, g.nx());
        assertEquals(4, g.ny());
        assertEquals(3, g.nz());
        assertEquals(range, g.range());
        assertEquals(7, g.gridX());
        assertEquals(6, g.gridY());
        assertEquals(5, g.gridZ());
        assertEquals(7L * 6 * 5 * GradientVolume.CHANNELS * Short.BYTES, g.byteCount());
        ByteBuffer d = g.data();
        assertTrue(d.isReadOnly());
        assertEquals(0, d.position());
        assertEquals(g.byteCount(), d.capacity());
        // texel (i, j, k) of the grid sits at ((k + 1)·gridY + j + 1)·gridX + i + 1, channels innermost
        for (int k = -1; k <= 3; k++) {
            for (int j = -1; j <= 4; j++) {
                for (int i = -1; i <= 5; i++) {
                    int at = (((k + 1) * 6 + j + 1) * 7 + i + 1) * GradientVolume.CHANNELS;
                    for (int c = 0; c < GradientVolume.CHANNELS; c++) {
                        assertEquals(
                                g.texel(i, j, k, c),
                                d.getShort(2 * (at + c)),
                                "texel " + i + "," + j + "," + k + "," + c);
                    }
                }
            }
        }
        assertEquals(
                g.gmax(), GradientVolume.maxMagnitude(v, range, TaskProgress.NONE), 0, "the magnitude pass agrees");
    }

    @Test
    void progressRisesFromZeroToOneOverTheSlices() {
        Volume v = TestVolumes.random(4, 4, 9, VoxelType.UINT8, 1, 0);
        java.util.List<Double> seen = new java.util.concurrent.CopyOnWriteArrayList<>();
        GradientVolume.compute(v, ValueRange.of(v), new TaskProgress((stage, f) -> seen.add(f), () -> false));
        assertEquals(0, seen.get(0), 0, "starts at 0");
        assertEquals(1, seen.stream().mapToDouble(Double::doubleValue).max().orElseThrow(), 0, "ends at 1");
        assertTrue(seen.stream().allMatch(f -> f >= 0 && f <= 1), "every report in [0, 1]: " + seen);
        assertTrue(seen.size() >= 9, "a report per slice: " + seen);
    }
}
