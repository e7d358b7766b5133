package tiger.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import tiger.tf.TransferFunctionImage;
import tiger.volume.SyntheticVolumes;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

class OccupancyTest {
    @Test
    void blockRangesCoverTheirFootprint() {
        Volume v = SyntheticVolumes.marschnerLobb(29); // 29 = 3·8 + 5 = 7·4 + 1 = 14·2 + 1: a partial last block
        for (int edge : BlockGrid.EDGES) {
            int n = (29 + edge - 1) / edge;
            for (int margin : new int[] {BlockGrid.VALUE_MARGIN, BlockGrid.GRADIENT_MARGIN}) {
                BlockGrid g = new BlockGrid(v, margin, edge);
                String at = "edge " + edge + " margin " + margin + " block ";
                assertEquals(n * n * n, g.blockCount(), at);
                for (int b = 0; b < g.blockCount(); b++) {
                    int ib = b % n, jb = (b / n) % n, kb = b / (n * n);
                    double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
                    for (int k = Math.max(0, kb * edge - margin);
                            k <= Math.min(28, (kb + 1) * edge - 1 + margin);
                            k++) {
                        for (int j = Math.max(0, jb * edge - margin);
                                j <= Math.min(28, (jb + 1) * edge - 1 + margin);
                                j++) {
                            for (int i = Math.max(0, ib * edge - margin);
                                    i <= Math.min(28, (ib + 1) * edge - 1 + margin);
                                    i++) {
                                double s = v.stored(v.index(i, j, k));
                                lo = Math.min(lo, s);
                                hi = Math.max(hi, s);
                            }
                        }
                    }
                    assertEquals(lo, g.min(b), 0, at + b);
                    assertEquals(hi, g.max(b), 0, at + b);
                }
            }
        }
    }

    @Test
    void aVolumeHasTheFinestBlocksItsBudgetAllows() {
        // 2^18 blocks: 128^3 voxels in blocks of 2, one voxel more on an axis needs blocks of 4; the bunny's 8
        assertEquals(2, BlockGrid.edgeFor(128, 128, 128));
        assertEquals(4, BlockGrid.edgeFor(129, 128, 128));
        assertEquals(4, BlockGrid.edgeFor(256, 256, 128));
        assertEquals(8, BlockGrid.edgeFor(512, 512, 361));
        assertEquals(8, BlockGrid.edgeFor(4096, 4096, 2048), "past the budget at every edge: the coarsest");
        assertEquals(4, new BlockGrid(SyntheticVolumes.ramp(129, 128, 128, 0), BlockGrid.VALUE_MARGIN).blockSize(2));
    }

    @Test
    void aBlockIsEmptyExactlyWhenTheTfIsTransparentOverItsRange() {
        Volume bright = SyntheticVolumes.brightVoxel(24, 24, 24, 12, 12, 12);
        BlockGrid g = new BlockGrid(bright, BlockGrid.VALUE_MARGIN, 8);
        TransferFunctionImage opaqueAbove = SkippingGLTest.brightOnly();
        Occupancy o = new Occupancy(g, ValueRange.of(bright), opaqueAbove, false, 0);
        // voxel 12 lies in block 1 and within one voxel of no other block's edge: blocks (1,1,1) only
        assertEquals(1, o.occupiedCount());
        assertTrue(o.occupied()[(1 * 3 + 1) * 3 + 1] == 1);
        assertEquals(1, o.boundsMin(0));
        assertEquals(1, o.boundsMax(2));
        // a TF that is transparent everywhere empties everything
        TransferFunctionImage clear = TransferFunctionImage.fromRgba(4, 1, new float[16]);
        assertTrue(new Occupancy(g, ValueRange.of(bright), clear, false, 0).isEmpty());
    }

    @Test
    void theEmptyOccupancyIsWhatATransparentTfGives() {
        Volume bright = SyntheticVolumes.brightVoxel(24, 24, 24, 12, 12, 12);
        BlockGrid g = new BlockGrid(bright, BlockGrid.VALUE_MARGIN);
        Occupancy none = Occupancy.none(g);
        Occupancy clear =
                new Occupancy(g, ValueRange.of(bright), TransferFunctionImage.fromRgba(4, 1, new float[16]), false, 0);
        assertTrue(none.isEmpty());
        assertEquals(0, none.fraction());
        assertArrayEquals(clear.occupied(), none.occupied());
        assertArrayEquals(clear.clearance(), none.clearance());
        for (byte c : none.clearance()) assertEquals(Occupancy.MAX_CLEARANCE, c & 0xFF);
    }

    @Test
    void twoDOccupancyBoundsTheGradientMagnitude() {
        Volume ramp = SyntheticVolumes.ramp(16, 16, 16, 0);
        BlockGrid g = new BlockGrid(ramp, BlockGrid.GRADIENT_MARGIN);
        // opaque only at high gradient magnitude (the top row): a linear ramp's |g| is gmax everywhere
        float[] t = new float[4 * 4 * 4];
        for (int c = 0; c < 4; c++) t[4 * (3 * 4 + c) + 3] = 1;
        TransferFunctionImage highGradient = TransferFunctionImage.fromRgba(4, 4, t);
        double gmax = new VolumeField(ramp, ValueRange.of(ramp)).maxGradientMagnitude();
        Occupancy o = new Occupancy(g, ValueRange.of(ramp), highGradient, true, gmax);
        assertEquals(g.blockCount(), o.occupiedCount(), "every block may reach the top row");
    }
}
