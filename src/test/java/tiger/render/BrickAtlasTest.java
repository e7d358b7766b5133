package tiger.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import org.junit.jupiter.api.Test;
import tiger.volume.VoxelType;
import tiger.volume.brick.BrickLayout;

/** How many slots an atlas takes and which level of bricks fits a GPU budget and the 3D texture size limit. */
class BrickAtlasTest {
    /** The 3072×2614 single frame: 50×43 bricks of 62×62×1 in slots of 64×64×3, and its coarser levels. */
    private static final BrickLayout FRAME = new BrickLayout(
            new int[][] {{3072, 2614, 1}, {1536, 1307, 1}, {768, 654, 1}, {384, 327, 1}, {192, 164, 1}}, 62);

    @Test
    void slotsFillXThenYThenZWithinTheTextureLimit() {
        assertEquals(2150, FRAME.brickCount(0));
        // 32 × 32 slots a layer within 2048 texels, 3 layers, then 23 rows suffice: 2208 slots, 2048×1472×9 texels
        assertArrayEquals(new int[] {32, 23, 3}, BrickAtlas.arrangement(FRAME, 2150, 2048));
        assertArrayEquals(new int[] {5, 1, 1}, BrickAtlas.arrangement(FRAME, 5, 2048));
        assertEquals(32L * 32 * 3 * 64 * 64 * 3, BrickAtlas.texels(FRAME, new int[] {32, 32, 3}));
        // 64³ slots, 2 a row within 128 texels: 9 slots need 3 layers of 2×2, more than 8 cannot fit
        BrickLayout cubes = new BrickLayout(new int[][] {{1000, 1000, 1000}}, 62);
        assertArrayEquals(new int[] {2, 2, 2}, BrickAtlas.arrangement(cubes, 8, 128));
        assertNull(BrickAtlas.arrangement(cubes, 9, 128));
    }

    @Test
    void theFinestLevelThatFitsTheBudgetIsChosen() {
        // level 0: 2208 slots of 12 288 texels as R32F, 104 MiB; a byte less and level 1 (25×22 bricks) is chosen
        assertEquals(0, BrickedVolume.finestLevelThatFits(FRAME, VoxelType.UINT16, 1L << 30, 2048));
        long level0 = BrickAtlas.texels(FRAME, BrickAtlas.arrangement(FRAME, 2150, 2048)) * 4;
        assertEquals(1, BrickedVolume.finestLevelThatFits(FRAME, VoxelType.UINT16, level0 - 1, 2048));
        assertEquals(-1, BrickedVolume.finestLevelThatFits(FRAME, VoxelType.UINT16, 1000, 2048));
    }
}
