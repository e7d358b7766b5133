package tiger.render;

import java.util.stream.IntStream;
import tiger.volume.ValueRange;
import tiger.volume.Volume;
import tiger.volume.brick.BrickLayout;

/**
 * The value range of every block of voxels, over every voxel a sample inside the block can read: cubes scanned from a
 * volume in memory, the finest edge of {@link #EDGES} whose blocks number at most {@link #BLOCK_BUDGET} ({@link
 * #edgeFor}), or, out of core, blocks that are level 0's bricks, bounded by the ranges of the bricks read so far
 * ({@link #BlockGrid(BrickLayout, float[], float[], int, double, double)}).
 * A sample at voxel coordinate {@code u} in {@code [bB, (b+1)B)} reads voxels {@code floor(u − ½)} and the next,
 * so a margin of one voxel on each side covers the trilinear footprint, with half a voxel to spare for float
 * rounding of which block a sample falls in; the gradient's central differences read one voxel further. Ranges are
 * of stored values, with the rescale that takes them to physical ones, so that {@link Occupancy} normalizes them per
 * value range without the volume. GL-free, computed once per volume and margin, in parallel over slabs of blocks.
 */
public final class BlockGrid {
    /**
     * The edges a block in memory may have, in voxels, finest first. A finer block's range spans fewer voxels, so with
     * a band TF more blocks are empty and a ray takes fewer samples: the peer study's band scenes took 0.67 to 0.74 of
     * their samples with edge 4 against 8, and 0.79 to 0.92 of their frame time (docs/benchmarks.md). The images do
     * not depend on the edge.
     */
    static final int[] EDGES = {2, 4, 8};
    /**
     * The most blocks a volume in memory is cut into, unless even the coarsest edge gives more: what a TF edit costs
     * grows with the blocks, about 10 ns a block for a 1D TF's occupancy and its clearance and 35 ns pre-integrated
     * on the development machine, so 2^18 blocks keep an edit within a few milliseconds.
     */
    static final int BLOCK_BUDGET = 1 << 18;
    /** Margin for samples that read only the value. */
    public static final int VALUE_MARGIN = 1;
    /** Margin for samples that also read the gradient by central differences. */
    public static final int GRADIENT_MARGIN = 2;

    private final int bx, by, bz;
    private final int[] size; // a block's voxels along each axis
    private final float[] min, max; // block index x fastest
    private final double slope, intercept;

    /**
     * Scans every block's range of stored values; GL-free, parallel over slabs.
     * @param volume the volume
     * @param margin voxels read beyond each block's edge, {@link #VALUE_MARGIN} or {@link #GRADIENT_MARGIN}
     */
    public BlockGrid(Volume volume, int margin) {
        this(volume, margin, edgeFor(volume.nx(), volume.ny(), volume.nz()));
    }

    /** The blocks of {@code volume} as cubes of {@code edge} voxels, scanned as the public constructor does. */
    BlockGrid(Volume volume, int margin, int edge) {
        size = new int[] {edge, edge, edge};
        bx = blocks(volume.nx(), edge);
        by = blocks(volume.ny(), edge);
        bz = blocks(volume.nz(), edge);
        slope = volume.slope();
        intercept = volume.intercept();
        min = new float[bx * by * bz];
        max = new float[bx * by * bz];
        IntStream.range(0, bz).parallel().forEach(kb -> scanSlab(volume, kb, margin));
    }

    private static int blocks(int n, int edge) {
        return (n + edge - 1) / edge;
    }

    /**
     * {@return the edge of the blocks of an {@code nx}×{@code ny}×{@code nz} volume in memory: the finest of {@link
     * #EDGES} whose blocks number at most {@link #BLOCK_BUDGET}, else the coarsest}
     */
    static int edgeFor(int nx, int ny, int nz) {
        for (int edge : EDGES) {
            if ((long) blocks(nx, edge) * blocks(ny, edge) * blocks(nz, edge) <= BLOCK_BUDGET) return edge;
        }
        return EDGES[EDGES.length - 1];
    }

    /**
     * The blocks of a volume not in memory: one a brick of level 0, whose range is the union of the ranges of the
     * bricks its samples can read, the block's plus those within {@code margin} voxels. A brick's range covers its
     * apron, so this is a superset of the block's; a brick not read yet has the range {@code (−∞, +∞)}, so its
     * blocks count as occupied until its values are known. (Coarser levels hold means, which bound no finer value.)
     * @param layout the bricks
     * @param brickMin the smallest stored value of each brick of level 0, by {@link BrickLayout#index}; −∞ when unknown
     * @param brickMax the largest, +∞ when unknown
     * @param margin voxels read beyond each block's edge
     * @param slope the rescale's slope, stored to physical value
     * @param intercept the rescale's intercept
     */
    public BlockGrid(
            BrickLayout layout, float[] brickMin, float[] brickMax, int margin, double slope, double intercept) {
        size = new int[] {layout.payload(0), layout.payload(1), layout.payload(2)};
        bx = layout.bricks(0, 0);
        by = layout.bricks(0, 1);
        bz = layout.bricks(0, 2);
        this.slope = slope;
        this.intercept = intercept;
        min = brickMin.clone();
        max = brickMax.clone();
        int[] count = {bx, by, bz};
        // the bricks a block's reads reach form a box, one interval an axis, so its union is taken an axis at a
        // time: (2r + 1) bricks a pass and axis, not (2r + 1)³ (r = 3 at the coarsest margin of a 7-level store)
        for (int axis = 0, stride = 1; axis < 3; stride *= count[axis], axis++) {
            int[] first = new int[count[axis]], last = new int[count[axis]];
            for (int b = 0; b < count[axis]; b++) {
                first[b] = layout.brickAt(0, axis, (double) b * size[axis] - margin);
                last[b] = layout.brickAt(0, axis, (b + 1.0) * size[axis] - 1 + margin);
            }
            unionAlong(stride, count[axis], first, last);
        }
    }

    /**
     * Replaces each block's range by the union of the ranges of blocks {@code first[b]..last[b]} on its line along
     * one axis, whose blocks lie {@code stride} apart and number {@code count}.
     */
    private void unionAlong(int stride, int count, int[] first, int[] last) {
        float[] lineMin = new float[count], lineMax = new float[count];
        for (int outer = 0; outer < min.length; outer += stride * count) {
            for (int inner = 0; inner < stride; inner++) {
                int start = outer + inner;
                for (int b = 0; b < count; b++) {
                    lineMin[b] = min[start + b * stride];
                    lineMax[b] = max[start + b * stride];
                }
                for (int b = 0; b < count; b++) {
                    float lo = Float.POSITIVE_INFINITY, hi = Float.NEGATIVE_INFINITY;
                    for (int x = first[b]; x <= last[b]; x++) {
                        lo = Math.min(lo, lineMin[x]);
                        hi = Math.max(hi, lineMax[x]);
                    }
                    min[start + b * stride] = lo;
                    max[start + b * stride] = hi;
                }
            }
        }
    }

    /** Ranges of the blocks of slab {@code kb}, reading each block's voxels plus the margin, rows at a time. */
    private void scanSlab(Volume volume, int kb, int margin) {
        int nx = volume.nx(), ny = volume.ny(), nz = volume.nz();
        float[] row = new float[nx];
        int e = size[0];
        int k0 = Math.max(0, kb * e - margin), k1 = Math.min(nz - 1, (kb + 1) * e - 1 + margin);
        for (int jb = 0; jb < by; jb++) {
            int j0 = Math.max(0, jb * e - margin), j1 = Math.min(ny - 1, (jb + 1) * e - 1 + margin);
            int base = (kb * by + jb) * bx;
            for (int ib = 0; ib < bx; ib++) {
                min[base + ib] = Float.POSITIVE_INFINITY;
                max[base + ib] = Float.NEGATIVE_INFINITY;
            }
            for (int k = k0; k <= k1; k++) {
                for (int j = j0; j <= j1; j++) {
                    volume.storedValues(volume.index(0, j, k), row, nx);
                    for (int ib = 0; ib < bx; ib++) {
                        int i0 = Math.max(0, ib * e - margin), i1 = Math.min(nx - 1, (ib + 1) * e - 1 + margin);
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
    void forEachNormalized(ValueRange range, NormalizedRange to) {
        for (int b = 0; b < min.length; b++) {
            double a = range.normalize(slope * min[b] + intercept);
            double c = range.normalize(slope * max[b] + intercept);
            to.block(b, Math.min(a, c), Math.max(a, c));
        }
    }

    /**
     * {@return a block's voxels along {@code axis}}
     * @param axis 0, 1 or 2 for x, y or z
     */
    public int blockSize(int axis) {
        return size[axis];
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
