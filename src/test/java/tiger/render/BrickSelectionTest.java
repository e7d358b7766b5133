package tiger.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import tiger.math.Camera;
import tiger.math.Vec3;
import tiger.volume.brick.BrickKey;
import tiger.volume.brick.BrickLayout;

/** The level a footprint picks, the bricks a view needs in their order, and the slots they take. */
class BrickSelectionTest {
    /** 48³ in bricks of 14: 4³ bricks at level 0, 2³ at level 1 (24³), one at level 2 (12³). */
    private static final BrickLayout LAYOUT =
            new BrickLayout(new int[][] {{48, 48, 48}, {24, 24, 24}, {12, 12, 12}}, 14);

    private static final Vec3 HALF = new Vec3(0.5, 0.5, 0.5);
    private static final Vec3 EYE = new Vec3(2, 1, 1.5);
    private static final double DELTA = 1 / 48.0;

    @Test
    void theFootprintPicksTheLevel() {
        // orthographic, 1.2 high over 100 pixels: a pixel is 0.012, four voxels of 0.003: level 2 at any distance
        LevelOfDetail ortho = LevelOfDetail.of(Camera.defaults().withOrthographic(1.2), 100, 0);
        assertEquals(2, ortho.level(3, 0.003, 5));
        assertEquals(1, ortho.level(3, 0.003, 1), "clamped to the coarsest");
        assertEquals(
                1,
                LevelOfDetail.of(Camera.defaults().withOrthographic(1.2), 100, -1)
                        .level(7, 0.003, 5));
        // perspective, 30°: a pixel at distance r is 2 r tan 15° / H; at r = 3 and H = 100, 0.0161, 2.1 voxels of
        // 0.0075 (level 1), at r = 6, 4.3 voxels (level 2)
        LevelOfDetail persp = LevelOfDetail.of(Camera.defaults(), 100, 0);
        assertEquals(1, persp.level(3, 0.0075, 5));
        assertEquals(2, persp.level(6, 0.0075, 5));
        assertEquals(
                0,
                LevelOfDetail.of(Camera.defaults(), 100, LevelOfDetail.FULL_DETAIL)
                        .level(60, 0.0075, 5));
    }

    @Test
    void atFullDetailEveryBrickIsNeededEachAfterTheOneHoldingIt() {
        LevelOfDetail full = LevelOfDetail.of(Camera.defaults(), 100, LevelOfDetail.FULL_DETAIL);
        List<BrickKey> all = BrickSelection.of(LAYOUT, HALF, EYE, DELTA, full, 1000);
        assertEquals(64 + 8 + 1, all.size());
        assertEquals(new BrickKey(2, 0, 0, 0), all.get(0), "the coarsest level leads");
        for (int i = 1; i < all.size(); i++) {
            BrickKey k = all.get(i);
            if (k.level() == 0) {
                BrickKey parent = new BrickKey(1, k.x() / 2, k.y() / 2, k.z() / 2);
                assertTrue(all.indexOf(parent) < i, k + " after " + parent);
            }
        }
        assertEquals(new BrickKey(1, 1, 1, 1), all.get(1), "the nearest corner first");
        List<BrickKey> capped = BrickSelection.of(LAYOUT, HALF, EYE, DELTA, full, 20);
        assertEquals(all.subList(0, 20), capped);
        LevelOfDetail coarse = LevelOfDetail.of(Camera.defaults(), 100, 100);
        assertEquals(List.of(new BrickKey(2, 0, 0, 0)), BrickSelection.of(LAYOUT, HALF, EYE, DELTA, coarse, 1000));
    }

    @Test
    void childrenAreTheFinerBricksABrickCovers() {
        assertEquals(
                8, BrickSelection.children(LAYOUT, new BrickKey(1, 0, 0, 0)).size());
        assertEquals(
                new BrickKey(0, 2, 2, 2),
                BrickSelection.children(LAYOUT, new BrickKey(1, 1, 1, 1)).get(0));
        assertEquals(
                8, BrickSelection.children(LAYOUT, new BrickKey(2, 0, 0, 0)).size());
    }

    @Test
    void slotsGoToTheNeededEvictingOnlyTheUnneededAndNeverThePinned() {
        BrickKey root = new BrickKey(2, 0, 0, 0), a = new BrickKey(1, 0, 0, 0), b = new BrickKey(1, 1, 0, 0);
        BrickKey c = new BrickKey(1, 0, 1, 0), d = new BrickKey(1, 1, 1, 0);
        BrickResidency r = new BrickResidency(3, 2);
        r.beginFrame(List.of(root, a, b));
        assertNull(r.place(root).evicted());
        r.place(a);
        r.place(b);
        assertEquals(3, r.residentCount());
        r.beginFrame(List.of(root, c, d));
        BrickKey first = r.place(c).evicted(), second = r.place(d).evicted();
        assertTrue(List.of(first, second).containsAll(List.of(a, b)), first + ", " + second);
        assertTrue(r.isResident(root) && r.isResident(c) && r.isResident(d) && !r.isResident(a));
        assertThrows(IllegalStateException.class, () -> r.place(new BrickKey(0, 0, 0, 0)));
    }
}
