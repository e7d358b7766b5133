package tiger.volume.brick;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import org.junit.jupiter.api.Test;
import tiger.volume.StoredRange;
import tiger.volume.TestVolumes;
import tiger.volume.Volume;
import tiger.volume.VoxelType;
import tiger.volume.zarr.Halving;

/** A volume in memory read as bricks: boxes are the grid's voxels, clamped at the faces; levels are Halving's. */
class VolumeBrickSourceTest {
    /** 23×9×5 uint16 with voxel (i, j, k) = i + 100 j + 1000 k, every voxel telling where it is. */
    private static Volume coded() {
        Volume.Builder b = Volume.builder(23, 9, 5, VoxelType.UINT16);
        ByteBuffer d = b.allocate();
        for (int k = 0; k < 5; k++)
            for (int j = 0; j < 9; j++) for (int i = 0; i < 23; i++) d.putShort((short) (i + 100 * j + 1000 * k));
        return b.build();
    }

    /**
     * A level's stored range read slab by slab (here 19.7 MB of uint8 in two slabs of 16 MiB) is the volume's; the
     * coarsest level's, of means, lies within it.
     */
    @Test
    void aLevelsStoredRangeIsReadSlabBySlab() throws Exception {
        Volume v = TestVolumes.random(256, 256, 300, VoxelType.UINT8, 1, 0);
        VolumeBrickSource s = new VolumeBrickSource(v, 62, "random");
        StoredRange all = StoredRange.scan(v.data(), v.type(), 0, v.voxelCount());
        StoredRange read = s.storedRange(0);
        assertEquals(all.lo(), read.lo());
        assertEquals(all.hi(), read.hi());
        StoredRange coarsest = s.storedRange(s.levelCount() - 1);
        assertTrue(all.lo() <= coarsest.lo() && coarsest.hi() <= all.hi(), coarsest + " within " + all);
    }

    @Test
    void levelsHalveDownToOneBrick() {
        VolumeBrickSource s = new VolumeBrickSource(coded(), 2, "coded");
        assertEquals(5, s.levelCount()); // 23 → 12 → 6 → 3 → 2 along x; 9 → 5 → 3 → 2 → 1; 5 → 3 → 2 → 1 → 1
        assertArrayEquals(new int[] {12, 5, 3}, s.dimensions(1));
        assertArrayEquals(new int[] {2, 1, 1}, s.dimensions(4));
        assertArrayEquals(new double[] {16, 16, 8}, s.scale(4)); // z stopped halving at size 1
        assertEquals(Halving.halve(Halving.halve(coded())).stored(7), s.level(2).stored(7));
        assertEquals(VoxelType.UINT16, s.type());
    }

    @Test
    void boxesReadTheGridClampedToTheEdge() {
        VolumeBrickSource s = new VolumeBrickSource(coded(), 6, "coded");
        BrickLayout layout = BrickLayout.of(s, 6);
        assertArrayEquals(new int[] {6, 6, 5}, new int[] {layout.payload(0), layout.payload(1), layout.payload(2)});
        for (int i = 0; i < layout.brickCount(0); i++) {
            BrickKey key = layout.key(0, i);
            int[] o = layout.origin(key), size = layout.boxSize();
            ByteBuffer box =
                    ByteBuffer.allocate(size[0] * size[1] * size[2] * 2).order(ByteOrder.LITTLE_ENDIAN);
            s.read(0, o, size, box);
            assertEquals(box.capacity(), box.position(), "the read advances by the box");
            for (int z = 0; z < size[2]; z++)
                for (int y = 0; y < size[1]; y++)
                    for (int x = 0; x < size[0]; x++) {
                        int ci = clamp(o[0] + x, 23), cj = clamp(o[1] + y, 9), ck = clamp(o[2] + z, 5);
                        int at = 2 * (x + size[0] * (y + size[1] * z));
                        assertEquals(ci + 100 * cj + 1000 * ck, box.getShort(at) & 0xFFFF, key + " at " + x + "," + y);
                    }
        }
    }

    @Test
    void aBoxEntirelyOutsideRepeatsTheNearestVoxel() {
        VolumeBrickSource s = new VolumeBrickSource(coded(), 6, "coded");
        ByteBuffer box = ByteBuffer.allocate(2 * 3).order(ByteOrder.LITTLE_ENDIAN);
        s.read(0, new int[] {30, -4, 9}, new int[] {3, 1, 1}, box);
        for (int x = 0; x < 3; x++) assertEquals(22 + 4000, box.getShort(2 * x));
        box.clear();
        s.read(0, new int[] {-7, 3, 2}, new int[] {3, 1, 1}, box);
        for (int x = 0; x < 3; x++) assertEquals(300 + 2000, box.getShort(2 * x));
    }

    private static int clamp(int i, int n) {
        return Math.max(0, Math.min(n - 1, i));
    }
}
