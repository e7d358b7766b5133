package tiger.render;

import java.util.stream.IntStream;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * The value range of every block of {@value #BLOCK}³ voxels, over every voxel a sample inside the block can read.
 * A sample at voxel coordinate {@code u} in {@code [bB, (b+1)B)} reads voxels {@code floor(u − ½)} and the next,
 * so a margin of one voxel on each side covers the trilinear footprint, with half a voxel to spare for float
 * rounding of which block a sample falls in; the gradient's central differences read one voxel further. Ranges are
 * of stored values ({@link Occupancy} normalizes them per value range). GL-free, computed once per volume and
 * margin, in parallel over slabs of blocks.
 */
public final class BlockGrid {
    /** Edge of a block in voxels. */
    public static final int BLOCK = 8;
    /** Margin for samples that read only the value. */
    public static final int VALUE_MARGIN = 1;
    /** Margin for samples that also read the gradient by central differences. */
    public static final int GRADIENT_MARGIN = 2;

    private final int bx, by, bz;
    private final float[] min, max; // block index x fastest

    /**
     * Scans every block's range of stored values; GL-free, parallel over slabs.
     * @param volume the volume
     * @param margin voxels read beyond each block's edge, {@link #VALUE_MARGIN} or {@link #GRADIENT_MARGIN}
     */
    public BlockGrid(Volume volume, int margin) {
        bx = blocks(volume.nx());
        by = blocks(volume.ny());
        bz = blocks(volume.nz());
        min = new float[bx * by * bz];
        max = new float[bx * by * bz];
        IntStream.range(0, bz).parallel().forEach(kb -> scanSlab(volume, kb, margin));
    }

    private static int blocks(int n) {
        return (n + BLOCK - 1) / BLOCK;
    }

    /** Ranges of the blocks of slab {@code kb}, reading each block's voxels plus the margin, rows at a time. */
    private void scanSlab(Volume volume, int kb, int margin) {
        int nx = volume.nx(), ny = volume.ny(), nz = volume.nz();
        float[] row = new float[nx];
        int k0 = Math.max(0, kb * BLOCK - margin), k1 = Math.min(nz - 1, (kb + 1) * BLOCK - 1 + margin);
        for (int jb = 0; jb < by; jb++) {
            int j0 = Math.max(0, jb * BLOCK - margin), j1 = Math.min(ny - 1, (jb + 1) * BLOCK - 1 + margin);
            int base = (kb * by + jb) * bx;
            for (int ib = 0; ib < bx; ib++) {
                min[base + ib] = Float.POSITIVE_INFINITY;
                max[base + ib] = Float.NEGATIVE_INFINITY;
            }
            for (int k = k0; k <= k1; k++) {
                for (int j = j0; j <= j1; j++) {
                    volume.storedValues(volume.index(0, j, k), row, nx);
                    for (int ib = 0; ib < bx; ib++) {
                        int i0 = Math.max(0, ib * BLOCK - margin), i1 = Math.min(nx - 1, (ib + 1) * BLOCK - 1 + margin);
                        float lo = min[base + ib], hi = max[base + ib];
                        for (int i = i0; i <= i1; i++) {
                            float s = row[i];
                            if (s < lo) lo = s;
                            if (s > hi) hi = s;
                        }
                        min[base + ib] = lo;
                        max[base + ib] = hi;
                    }
                }
            }
        }
    }

    /** Takes one block's range of normalized values. */
    interface NormalizedRange {
        void block(int b, double vmin, double vmax);
    }

    /**
     * Hands every block's range to {@code to}, in block order, as normalized values: the file's rescale, then
     * {@code range} (a negative slope swaps the ends).
     */
    void forEachNormalized(Volume volume, ValueRange range, NormalizedRange to) {
        for (int b = 0; b < min.length; b++) {
            double a = range.normalize(volume.slope() * min[b] + volume.intercept());
            double c = range.normalize(volume.slope() * max[b] + volume.intercept());
            to.block(b, Math.min(a, c), Math.max(a, c));
        }
    }

    /** {@return the number of blocks along x} */
    public int blocksX() {
        return bx;
    }

    /** {@return the number of blocks along y} */
    public int blocksY() {
        return by;
    }

    /** {@return the number of blocks along z} */
    public int blocksZ() {
        return bz;
    }

    /** {@return the number of blocks in all} */
    public int blockCount() {
        return min.length;
    }

    /**
     * {@return the smallest stored value any sample in block {@code b} can read}
     * @param b the block index, x fastest
     */
    public float min(int b) {
        return min[b];
    }

    /**
     * {@return the largest stored value any sample in block {@code b} can read}
     * @param b the block index, x fastest
     */
    public float max(int b) {
        return max[b];
    }
}
