package tiger.volume.brick;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

/** The brick arithmetic of the layout convention, on even, odd and thin grids. */
class BrickLayoutTest {
    private static final BrickLayout ODD = new BrickLayout(new int[][] {{100, 31, 7}, {50, 16, 4}}, 14);

    @Test
    void bricksCoverTheGridAndBoxesCarryTheApron() {
        // 100 = 7·14 + 2: eight bricks, the last holding 2 voxels of payload
        assertEquals(8, ODD.bricks(0, 0));
        assertEquals(3, ODD.bricks(0, 1));
        assertEquals(1, ODD.bricks(0, 2)); // 7 < P: one brick of 7 along z
        assertEquals(4, ODD.bricks(1, 0));
        assertEquals(2, ODD.bricks(1, 1));
        assertEquals(24, ODD.brickCount(0));
        assertArrayEquals(new int[] {16, 16, 9}, ODD.boxSize());
        assertEquals(16 * 16 * 9, ODD.slotTexels());
        assertArrayEquals(new int[] {-1, -1, -1}, ODD.origin(new BrickKey(0, 0, 0, 0)));
        assertArrayEquals(new int[] {7 * 14 - 1, 2 * 14 - 1, -1}, ODD.origin(new BrickKey(0, 7, 2, 0)));
        assertThrows(IndexOutOfBoundsException.class, () -> ODD.origin(new BrickKey(0, 8, 0, 0)));
        assertThrows(IndexOutOfBoundsException.class, () -> ODD.origin(new BrickKey(2, 0, 0, 0)));
    }

    /** Every trilinear read at u in [bP − ½, (b+1)P − ½) reads voxels floor(u) and floor(u) + 1 inside brick b's box. */
    @Test
    void everyTrilinearReadFallsInsideItsBrick() {
        for (int n : new int[] {1, 2, 13, 14, 15, 100}) {
            BrickLayout layout = new BrickLayout(new int[][] {{n, n, n}}, 14);
            int p = layout.payload(0);
            for (double u = -0.5; u <= n - 0.5; u += 1 / 64.0) {
                int b = layout.brickAt(0, 0, u);
                int first = layout.origin(new BrickKey(0, b, 0, 0))[0];
                int lo = (int) Math.floor(u), hi = lo + 1;
                String at = "n " + n + ", u " + u + ", brick " + b;
                assertEquals(true, lo >= first && hi <= first + p + 1, at);
            }
        }
    }

    @Test
    void keysAndIndicesRoundTrip() {
        for (int i = 0; i < ODD.brickCount(1); i++) assertEquals(i, ODD.index(ODD.key(1, i)));
        assertEquals(new BrickKey(1, 3, 1, 0), ODD.key(1, 7));
    }

    @Test
    void badLayoutsAreRefused() {
        assertThrows(IllegalArgumentException.class, () -> new BrickLayout(new int[][] {{4, 4, 4}}, 0));
        assertThrows(IllegalArgumentException.class, () -> new BrickLayout(new int[][] {}, 14));
        assertThrows(IllegalArgumentException.class, () -> new BrickLayout(new int[][] {{4, 0, 4}}, 14));
    }
}
