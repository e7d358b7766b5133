package tiger.render;

import tiger.volume.Volume;

import java.util.stream.IntStream;

/**
 * The value range of every block of {@value #BLOCK}³ voxels, widened so that it covers every voxel a sample inside
 * the block can read: the trilinear footprint reaches one voxel past the block, the gradient's central differences
 * one more, and float rounding of the block a sample falls in one more again. Rather than tracking those voxel
 * margins, each block's range is the union with its 26 neighbours' own ranges, which covers a margin of a whole
 * block. Ranges are of stored values; {@link Occupancy} normalizes them per value range. GL-free, computed once per
 * volume in parallel over slabs of blocks.
 */
public final class BlockGrid {
    /** Edge of a block in voxels. */
    public static final int BLOCK = 8;

    private final int bx, by, bz;
    private final float[] min, max; // widened ranges, block index x fastest

    public BlockGrid(Volume volume) {
        bx = blocks(volume.nx());
        by = blocks(volume.ny());
        bz = blocks(volume.nz());
        float[] ownMin = new float[bx * by * bz], ownMax = new float[bx * by * bz];
        java.util.Arrays.fill(ownMin, Float.POSITIVE_INFINITY);
        java.util.Arrays.fill(ownMax, Float.NEGATIVE_INFINITY);
        IntStream.range(0, bz).parallel().forEach(kb -> scanSlab(volume, kb, ownMin, ownMax));
        min = new float[ownMin.length];
        max = new float[ownMax.length];
        IntStream.range(0, bz).parallel().forEach(kb -> widen(kb, ownMin, ownMax));
    }

    private static int blocks(int n) { return (n + BLOCK - 1) / BLOCK; }

    /** Own (unwidened) ranges of the blocks of slab {@code kb}; each slab writes only its own blocks. */
    private void scanSlab(Volume volume, int kb, float[] ownMin, float[] ownMax) {
        int nx = volume.nx(), ny = volume.ny();
        float[] row = new float[nx];
        for (int k = kb * BLOCK; k < Math.min(volume.nz(), (kb + 1) * BLOCK); k++) {
            for (int j = 0; j < ny; j++) {
                volume.storedValues(volume.index(0, j, k), row, nx);
                int base = (kb * by + j / BLOCK) * bx;
                for (int i = 0; i < nx; i++) {
                    int b = base + i / BLOCK;
                    float s = row[i];
                    if (s < ownMin[b]) ownMin[b] = s;
                    if (s > ownMax[b]) ownMax[b] = s;
                }
            }
        }
    }

    private void widen(int kb, float[] ownMin, float[] ownMax) {
        for (int jb = 0; jb < by; jb++) {
            for (int ib = 0; ib < bx; ib++) {
                float lo = Float.POSITIVE_INFINITY, hi = Float.NEGATIVE_INFINITY;
                for (int k = Math.max(0, kb - 1); k <= Math.min(bz - 1, kb + 1); k++) {
                    for (int j = Math.max(0, jb - 1); j <= Math.min(by - 1, jb + 1); j++) {
                        for (int i = Math.max(0, ib - 1); i <= Math.min(bx - 1, ib + 1); i++) {
                            int n = (k * by + j) * bx + i;
                            lo = Math.min(lo, ownMin[n]);
                            hi = Math.max(hi, ownMax[n]);
                        }
                    }
                }
                int b = (kb * by + jb) * bx + ib;
                min[b] = lo;
                max[b] = hi;
            }
        }
    }

    public int blocksX() { return bx; }

    public int blocksY() { return by; }

    public int blocksZ() { return bz; }

    public int blockCount() { return min.length; }

    /** Smallest stored value any sample in block {@code b} can read. */
    public float min(int b) { return min[b]; }

    /** Largest stored value any sample in block {@code b} can read. */
    public float max(int b) { return max[b]; }
}
