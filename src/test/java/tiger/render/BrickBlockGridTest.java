package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.Random;
import org.junit.jupiter.api.Test;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;
import tiger.volume.brick.BrickLayout;

/** The blocks of a volume out of core ({@link BlockGrid#BlockGrid(BrickLayout, float[], float[], int, double, double)}). */
class BrickBlockGridTest {
    /**
     * Blocks from brick ranges bound every voxel their samples read: each block's range holds the exact range of the
     * voxels within the margin of it, and a brick not read leaves every block that reads it at (−∞, +∞).
     */
    @Test
    void blocksFromBrickRangesBoundTheirVoxels() {
        Volume v = SyntheticVolumes.marschnerLobb();
        BrickLayout layout = new BrickLayout(new int[][] {{v.nx(), v.ny(), v.nz()}}, 10);
        int count = layout.brickCount(0);
        float[] lo = new float[count], hi = new float[count];
        for (int b = 0; b < count; b++) {
            int[] o = layout.origin(layout.key(0, b)), size = layout.boxSize();
            lo[b] = Float.POSITIVE_INFINITY;
            hi[b] = Float.NEGATIVE_INFINITY;
            for (int k = o[2]; k < o[2] + size[2]; k++) {
                for (int j = o[1]; j < o[1] + size[1]; j++) {
                    for (int i = o[0]; i < o[0] + size[0]; i++) {
                        float s = stored(v, i, j, k);
                        lo[b] = Math.min(lo[b], s);
                        hi[b] = Math.max(hi[b], s);
                    }
                }
            }
        }
        lo[0] = Float.NEGATIVE_INFINITY; // brick 0 not read yet
        hi[0] = Float.POSITIVE_INFINITY;
        int margin = BlockGrid.GRADIENT_MARGIN;
        BlockGrid g = new BlockGrid(layout, lo, hi, margin, 1, 0);
        assertEquals(count, g.blockCount());
        for (int b = 0; b < g.blockCount(); b++) {
            int[] first = {b % g.blocksX(), (b / g.blocksX()) % g.blocksY(), b / (g.blocksX() * g.blocksY())};
            float min = Float.POSITIVE_INFINITY, max = Float.NEGATIVE_INFINITY;
            for (int k = first[2] * 10 - margin; k < first[2] * 10 + 10 + margin; k++) {
                for (int j = first[1] * 10 - margin; j < first[1] * 10 + 10 + margin; j++) {
                    for (int i = first[0] * 10 - margin; i < first[0] * 10 + 10 + margin; i++) {
                        float s = stored(v, i, j, k);
                        min = Math.min(min, s);
                        max = Math.max(max, s);
                    }
                }
            }
            assertTrue(g.min(b) <= min && max <= g.max(b), "block " + b + " bounds its voxels");
            boolean readsBrick0 = first[0] <= 1 && first[1] <= 1 && first[2] <= 1;
            assertEquals(readsBrick0, g.min(b) == Float.NEGATIVE_INFINITY, "block " + b + " reads brick 0");
        }
    }

    /**
     * A block's range is the union of the ranges of every brick in the box its reads reach, each brick within
     * {@code margin} voxels along every axis: checked brick by brick against that box, on uneven grids with margins
     * from one voxel to several bricks (a coarse level's reach), where the union is taken an axis at a time.
     */
    @Test
    void aBlocksRangeIsTheUnionOverTheBoxOfBricksItsReadsReach() {
        Random random = new Random(18);
        int[][] grids = {{100, 37, 61}, {13, 200, 9}, {64, 64, 64}};
        for (int[] n : grids) {
            BrickLayout layout = new BrickLayout(new int[][] {n}, 10);
            int count = layout.brickCount(0);
            float[] lo = new float[count], hi = new float[count];
            for (int b = 0; b < count; b++) {
                lo[b] = random.nextInt(8) == 0 ? Float.NEGATIVE_INFINITY : random.nextFloat() * 100;
                hi[b] = lo[b] == Float.NEGATIVE_INFINITY ? Float.POSITIVE_INFINITY : lo[b] + random.nextFloat() * 50;
            }
            for (int margin : new int[] {1, 2, 10, 11, 35}) {
                BlockGrid g = new BlockGrid(layout, lo, hi, margin, 1, 0);
                int bx = g.blocksX(), by = g.blocksY();
                for (int b = 0; b < g.blockCount(); b++) {
                    int[] at = {b % bx, (b / bx) % by, b / (bx * by)}, first = new int[3], last = new int[3];
                    for (int axis = 0; axis < 3; axis++) {
                        first[axis] = layout.brickAt(0, axis, at[axis] * 10.0 - margin);
                        last[axis] = layout.brickAt(0, axis, (at[axis] + 1) * 10.0 - 1 + margin);
                    }
                    float min = Float.POSITIVE_INFINITY, max = Float.NEGATIVE_INFINITY;
                    for (int z = first[2]; z <= last[2]; z++) {
                        for (int y = first[1]; y <= last[1]; y++) {
                            for (int x = first[0]; x <= last[0]; x++) {
                                min = Math.min(min, lo[x + bx * (y + by * z)]);
                                max = Math.max(max, hi[x + bx * (y + by * z)]);
                            }
                        }
                    }
                    String where = Arrays.toString(n) + ", margin " + margin + ", block " + b;
                    assertEquals(min, g.min(b), where);
                    assertEquals(max, g.max(b), where);
                }
            }
        }
    }

    /** The stored value at a voxel, clamped to the grid as a trilinear read is. */
    private static float stored(Volume v, int i, int j, int k) {
        int x = Math.max(0, Math.min(v.nx() - 1, i)),
                y = Math.max(0, Math.min(v.ny() - 1, j)),
                z = Math.max(0, Math.min(v.nz() - 1, k));
        float[] one = new float[1];
        v.storedValues(v.index(x, y, z), one, 1);
        return one[0];
    }
}
