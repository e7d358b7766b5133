package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;
import tiger.tf.TransferFunctionImage;
import tiger.volume.SyntheticVolumes;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * Occupancy against a direct reading of its definition: a block may contribute exactly when a texel of non-zero
 * opacity lies among those linear filtering can blend over the block's value range (the texel below the lowest
 * value through the texel above the highest), in the middle two rows for a 1D TF and from row 0 through the row
 * above {@code √3·(vmax − vmin)/2 / gmax} for a 2D TF. The oracle scans those texels one by one, where Occupancy
 * uses prefix sums; random sparse TFs and a partial last block, for both. Also the grid's bounding box and fraction,
 * and each block's clearance against the chessboard distance to every occupied block in turn.
 */
class OccupancyOracleTest {
    private static int lower(double x, int n) {
        return Math.max(0, Math.min(n - 1, (int) Math.floor(x * n - 0.5)));
    }

    private static boolean oracle(
            BlockGrid g, Volume v, ValueRange range, TransferFunctionImage tf, boolean twoD, double gmax, int b) {
        double a = range.normalize(v.slope() * g.min(b) + v.intercept());
        double c = range.normalize(v.slope() * g.max(b) + v.intercept());
        double lo = Math.min(a, c), hi = Math.max(a, c);
        int w = tf.width(), h = tf.height();
        int r0 = twoD ? 0 : lower(0.5, h);
        int r1 = twoD ? lower(gmax > 0 ? Math.sqrt(3) * (hi - lo) / 2 / gmax : 0, h) + 1 : r0 + 1;
        float[] t = tf.texels();
        for (int r = r0; r <= Math.min(r1, h - 1); r++) {
            for (int col = lower(lo, w); col <= Math.min(lower(hi, w) + 1, w - 1); col++) {
                if (t[4 * (r * w + col) + 3] > 0) return true;
            }
        }
        return false;
    }

    private static TransferFunctionImage sparse(Random random, int w, int h, double density) {
        float[] t = new float[4 * w * h];
        for (int n = 0; n < w * h; n++) {
            t[4 * n] = 1;
            if (random.nextDouble() < density) t[4 * n + 3] = 0.5f;
        }
        return TransferFunctionImage.fromRgba(w, h, t);
    }

    private static void check(Volume v, TransferFunctionImage tf, boolean twoD, double gmax, String label) {
        BlockGrid g = new BlockGrid(v, twoD ? BlockGrid.GRADIENT_MARGIN : BlockGrid.VALUE_MARGIN);
        ValueRange range = ValueRange.of(v);
        Occupancy o = new Occupancy(g, range, tf, twoD, gmax);
        int count = 0;
        int[] min = {Integer.MAX_VALUE, Integer.MAX_VALUE, Integer.MAX_VALUE}, max = {-1, -1, -1};
        for (int b = 0; b < g.blockCount(); b++) {
            boolean want = oracle(g, v, range, tf, twoD, gmax, b);
            assertEquals(want ? 1 : 0, o.occupied()[b], label + ": block " + b);
            if (want) {
                count++;
                int[] at = {b % g.blocksX(), (b / g.blocksX()) % g.blocksY(), b / (g.blocksX() * g.blocksY())};
                for (int axis = 0; axis < 3; axis++) {
                    min[axis] = Math.min(min[axis], at[axis]);
                    max[axis] = Math.max(max[axis], at[axis]);
                }
            }
        }
        assertEquals(count, o.occupiedCount(), label);
        assertEquals((double) count / g.blockCount(), o.fraction(), 0, label);
        assertEquals(count == 0, o.isEmpty(), label);
        for (int b = 0; b < g.blockCount(); b++) {
            assertEquals(
                    clearance(g, o.occupied(), b), Byte.toUnsignedInt(o.clearance()[b]), label + ": clearance " + b);
        }
        if (count > 0) {
            for (int axis = 0; axis < 3; axis++) {
                assertEquals(min[axis], o.boundsMin(axis), label + " axis " + axis);
                assertEquals(max[axis], o.boundsMax(axis), label + " axis " + axis);
            }
        }
    }

    /** The chessboard distance from block {@code b} to the nearest occupied block, capped as Occupancy caps it. */
    private static int clearance(BlockGrid g, byte[] occupied, int b) {
        int nx = g.blocksX(), ny = g.blocksY();
        int best = Occupancy.MAX_CLEARANCE;
        for (int q = 0; q < occupied.length; q++) {
            if (occupied[q] == 0) continue;
            int d = Math.max(
                    Math.abs(b % nx - q % nx),
                    Math.max(Math.abs(b / nx % ny - q / nx % ny), Math.abs(b / nx / ny - q / nx / ny)));
            best = Math.min(best, d);
        }
        return best;
    }

    @Test
    void clearanceIsTheChessboardDistanceToTheNearestOccupiedBlock() {
        // one bright voxel in block (2, 7, 5) of 12 x 10 x 9, more than a voxel from that block's faces: distances up
        // to 9 along x, and the cap where the TF is transparent everywhere
        Volume bright = SyntheticVolumes.brightVoxel(96, 80, 72, 20, 60, 44);
        BlockGrid g = new BlockGrid(bright, BlockGrid.VALUE_MARGIN, 8);
        Occupancy o = new Occupancy(g, ValueRange.of(bright), SkippingGLTest.brightOnly(), false, 0);
        assertEquals(1, o.occupiedCount());
        for (int b = 0; b < g.blockCount(); b++) {
            int x = b % 12, y = b / 12 % 10, z = b / 120;
            int want = Math.max(Math.abs(x - 2), Math.max(Math.abs(y - 7), Math.abs(z - 5)));
            assertEquals(want, Byte.toUnsignedInt(o.clearance()[b]), "block (" + x + ", " + y + ", " + z + ")");
        }
        Occupancy none =
                new Occupancy(g, ValueRange.of(bright), TransferFunctionImage.fromRgba(2, 1, new float[8]), false, 0);
        for (byte c : none.clearance()) assertEquals(Occupancy.MAX_CLEARANCE, Byte.toUnsignedInt(c));
    }

    @Test
    void oneDimensionalOccupancyIsTheDefinition() {
        Volume ml = SyntheticVolumes.marschnerLobb(29);
        Random random = new Random(11);
        for (int trial = 0; trial < 12; trial++) {
            int w = 8 + random.nextInt(120), h = 1 + random.nextInt(3);
            check(
                    ml,
                    sparse(random, w, h, 0.02 + 0.1 * random.nextDouble()),
                    false,
                    0,
                    "1D trial " + trial + " " + w + "x" + h);
        }
    }

    @Test
    void twoDimensionalOccupancyIsTheDefinition() {
        Volume ml = SyntheticVolumes.marschnerLobb(29);
        double gmax = new VolumeField(ml, ValueRange.of(ml)).maxGradientMagnitude();
        Random random = new Random(12);
        for (int trial = 0; trial < 12; trial++) {
            int w = 8 + random.nextInt(60), h = 4 + random.nextInt(60);
            check(
                    ml,
                    sparse(random, w, h, 0.01 + 0.05 * random.nextDouble()),
                    true,
                    gmax,
                    "2D trial " + trial + " " + w + "x" + h);
        }
        check(ml, sparse(random, 16, 16, 0.5), true, 0, "2D with gmax 0: the two bottom rows");
    }

    @Test
    void theFractionOfAnEmptyGridIsZero() {
        Volume ml = SyntheticVolumes.marschnerLobb(17);
        BlockGrid g = new BlockGrid(ml, BlockGrid.VALUE_MARGIN);
        Occupancy o = new Occupancy(g, ValueRange.of(ml), TransferFunctionImage.fromRgba(2, 1, new float[8]), false, 0);
        assertEquals(0, o.fraction(), 0);
        assertEquals(0, o.occupiedCount());
    }
}
