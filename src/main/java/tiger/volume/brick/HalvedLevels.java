package tiger.volume.brick;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import tiger.volume.VolumeException;
import tiger.volume.VoxelType;
import tiger.volume.zarr.Halving;

/**
 * A single-resolution source given coarser levels, derived on demand: level L + 1 is level L halved by the rule of
 * {@link Halving} (2×2×2 means, integers rounded half up), down to the first level whose largest side is at most
 * {@code coarsestSide}, so the levels equal those {@code ./tiger convert} writes. A box of level L reads the
 * 2^L-fold box of level 0 beneath it, in slabs of bounded size; nothing is kept between reads (the brick cache keeps the
 * bricks), so a brick of a coarse level of a large file costs the reading of all the level-0 voxels it covers.
 * Thread-safe as its base is.
 */
public final class HalvedLevels implements BrickSource {
    /** The most bytes of a finer level one halving step reads at once, unless one slice of its box is more. */
    public static final long MAX_BLOCK_BYTES = 16 << 20;

    private final BrickSource base;
    private final long blockBytes;
    private final int[][] dims;

    /**
     * Derives the levels of {@code base}'s level 0.
     *
     * @param base a source; only its level 0 is read
     * @param coarsestSide the largest side of the coarsest level (a brick's payload, say), at least 1
     */
    public HalvedLevels(BrickSource base, int coarsestSide) {
        this(base, coarsestSide, MAX_BLOCK_BYTES);
    }

    /** As the public constructor, reading at most {@code blockBytes} of a finer level at once: tests make it tiny. */
    HalvedLevels(BrickSource base, int coarsestSide, long blockBytes) {
        this.base = base;
        this.blockBytes = blockBytes;
        dims = Halving.levelSizes(base.dimensions(0), coarsestSide);
    }

    @Override
    public int levelCount() {
        return dims.length;
    }

    @Override
    public int[] dimensions(int level) {
        return dims[level].clone();
    }

    @Override
    public double[] scale(int level) {
        return Halving.levelScale(dims, level);
    }

    @Override
    public VoxelType type() {
        return base.type();
    }

    @Override
    public String location() {
        return base.location();
    }

    @Override
    public void read(int level, int[] origin, int[] size, ByteBuffer dst) throws VolumeException {
        ClampedBox.read(this, level, origin, size, dst, (lo, n, out) -> {
            if (level == 0) base.read(0, lo, n, out);
            else readHalved(this, level - 1, lo, n, out, blockBytes);
        });
    }

    /**
     * Reads a box of the halving of one level of {@code finer}, in slabs of whole slices of the box: the blocks
     * beneath a slab are read from that level (at most {@link #MAX_BLOCK_BYTES} at once, but always one slice),
     * then averaged by {@link Halving#halve}. Time grows with the finer voxels read, 8 per voxel and level below.
     *
     * @param finer the source of the finer level
     * @param finerLevel the finer level
     * @param lo the box's first voxel in the halved grid, inside it
     * @param size the box's size, inside the halved grid
     * @param dst where the voxels go, little-endian, from its position, which it advances
     * @throws VolumeException when the finer level cannot be read
     */
    public static void readHalved(BrickSource finer, int finerLevel, int[] lo, int[] size, ByteBuffer dst)
            throws VolumeException {
        readHalved(finer, finerLevel, lo, size, dst, MAX_BLOCK_BYTES);
    }

    private static void readHalved(
            BrickSource finer, int finerLevel, int[] lo, int[] size, ByteBuffer dst, long blockBytes) {
        int[] finerDims = finer.dimensions(finerLevel);
        int fz = finerDims[2] == 1 ? 1 : 2;
        int[] from = new int[3], span = new int[3];
        for (int a = 0; a < 2; a++) {
            int f = finerDims[a] == 1 ? 1 : 2;
            from[a] = lo[a] * f;
            span[a] = Math.min(finerDims[a], (lo[a] + size[a]) * f) - from[a];
        }
        VoxelType type = finer.type();
        int voxel = type.bytes();
        long slice = (long) span[0] * span[1] * fz * voxel;
        int slab = (int) Math.max(1, Math.min(size[2], blockBytes / slice));
        ByteBuffer block = ByteBuffer.allocate((int) (slab * slice)).order(ByteOrder.LITTLE_ENDIAN);
        Halving.Grid grid = (x, y, z) ->
                type.stored(block, (((z - from[2]) * span[1] + y - from[1]) * span[0] + x - from[0]) * voxel);
        for (int k = lo[2]; k < lo[2] + size[2]; k += slab) {
            int slices = Math.min(slab, lo[2] + size[2] - k);
            from[2] = k * fz;
            span[2] = Math.min(finerDims[2], (k + slices) * fz) - from[2];
            finer.read(finerLevel, from, span, block.clear());
            Halving.halve(
                    grid, finerDims, new int[] {lo[0], lo[1], k}, new int[] {size[0], size[1], slices}, type, dst);
        }
    }
}
