package tiger.render;

import java.util.Arrays;
import tiger.tf.TransferFunctionImage;
import tiger.volume.ValueRange;

/**
 * Which blocks of a {@link BlockGrid} can contribute to a composite under a transfer function: a block is empty when
 * the TF's opacity is exactly zero over every (value, gradient magnitude) its samples can take, so skipping its
 * samples changes nothing (a zero-opacity sample adds exactly nothing in either compositing order). For a 1D TF
 * the block's normalized value range picks the TF texels linear filtering can blend; for a 2D TF the gradient
 * magnitude is bounded too: each central difference is at most half the block's value spread, so
 * {@code |g| ≤ √3·(vmax − vmin)/2}, and {@code y = |g|/gmax}. Lookups use prefix sums of the TF's non-zero
 * opacities, so an update costs microseconds per block.
 */
public final class Occupancy {
    private final BlockGrid grid;
    private final byte[] occupied;
    private byte[] clearance; // computed on first use: a frame that runs no leaps never needs it
    private final int occupiedCount;
    private final int[] boundsMin = {Integer.MAX_VALUE, Integer.MAX_VALUE, Integer.MAX_VALUE};
    private final int[] boundsMax = {-1, -1, -1};

    /**
     * Which blocks {@code tf} can make visible: those where some value (and, with a 2D TF, gradient magnitude) a sample
     * can read there maps to a non-zero opacity.
     * @param grid the volume's block ranges
     * @param range the normalization range
     * @param tf the transfer function
     * @param twoD whether {@code tf} is a 2D TF over (value, normalized gradient magnitude)
     * @param gmax the largest gradient magnitude over voxel centres (ignored without a 2D TF)
     */
    public Occupancy(BlockGrid grid, ValueRange range, TransferFunctionImage tf, boolean twoD, double gmax) {
        this(
                grid,
                twoD
                        ? tested(grid, range, transferFunctionTest2D(tf, gmax))
                        : of1D(new TexelSpans(grid, range, tf.width()), tf));
    }

    /**
     * No block: the occupancy of a TF without opacity anywhere ({@link TransferFunctionImage#isTransparent}), or of
     * isosurfaces none of which is visible, made without a pass over the blocks' ranges (which took 7 ms on the
     * bunny's 188,416 blocks for a transparent TF after another, most of it normalizing values for texel spans of
     * the new width).
     * @param grid the volume's block ranges
     * @return the empty occupancy
     */
    public static Occupancy none(BlockGrid grid) {
        return new Occupancy(grid, new byte[grid.blockCount()]);
    }

    /**
     * Which blocks a 1D TF can make visible, the blocks of the public constructor's with {@code twoD} false, from
     * the spans of texels their values blend, which a TF drag keeps.
     * @param spans the texel spans of the grid's blocks under the normalization range, across {@code tf}'s width
     * @param tf the 1D transfer function
     * @return the occupancy
     */
    static Occupancy ofSpans(TexelSpans spans, TransferFunctionImage tf) {
        return new Occupancy(spans.grid(), of1D(spans, tf));
    }

    private static byte[] of1D(TexelSpans spans, TransferFunctionImage tf) {
        if (tf.width() != spans.width()) {
            throw new IllegalArgumentException(
                    "the spans are across " + spans.width() + " texels, the TF has " + tf.width());
        }
        int[] columns = columnsWithOpacity(tf);
        byte[] occupied = new byte[spans.grid().blockCount()];
        for (int b = 0; b < occupied.length; b++) {
            if (anyOpacity(columns, spans.first(b), spans.last(b))) occupied[b] = 1;
        }
        return occupied;
    }

    /** Whether {@code columnsWithOpacity}'s counts have a column with opacity in {@code first..last}. */
    private static boolean anyOpacity(int[] columns, int first, int last) {
        return columns[last + 1] > columns[first];
    }

    /** The first of the texels across {@code w} that linear filtering can blend at values from {@code vmin} on. */
    static int firstTexel(double vmin, int w) {
        return texel(vmin, w);
    }

    /** The last of the texels across {@code w} that linear filtering can blend at values up to {@code vmax}. */
    static int lastTexel(double vmax, int w) {
        return Math.min(w - 1, texel(vmax, w) + 1);
    }

    /**
     * Prefix counts over a 1D TF's columns of those with a non-zero opacity in the middle row or the one linear
     * filtering blends with it: entry {@code c} counts columns {@code 0..c-1}.
     */
    private static int[] columnsWithOpacity(TransferFunctionImage tf) {
        int w = tf.width(), h = tf.height();
        int r0 = texel(0.5, h), r1 = Math.min(r0 + 1, h - 1);
        float[] rgba = tf.texels();
        int[] columns = new int[w + 1];
        for (int c = 0; c < w; c++) {
            boolean any = rgba[4 * (r0 * w + c) + 3] > 0 || rgba[4 * (r1 * w + c) + 3] > 0;
            columns[c + 1] = columns[c] + (any ? 1 : 0);
        }
        return columns;
    }

    /**
     * Which blocks an isosurface can cross: those whose normalized value range holds one of {@code values}. A sample
     * pair crosses {@code τ} only where the values on either side of it differ, so every block whose range lies
     * below {@code τ} or above it holds no hit; {@link #ROUNDING_MARGIN} covers float32's rounding of the values.
     * @param grid the volume's block ranges
     * @param range the normalization range
     * @param values the iso-values {@code τ}, normalized
     * @return the occupancy
     */
    public static Occupancy ofIsoValues(BlockGrid grid, ValueRange range, double[] values) {
        return new Occupancy(grid, tested(grid, range, (vmin, vmax) -> {
            for (double tau : values) {
                if (vmin - ROUNDING_MARGIN <= tau && tau <= vmax + ROUNDING_MARGIN) return true;
            }
            return false;
        }));
    }

    /**
     * Which blocks pre-integrated pieces can make visible under {@code tf}: a piece between two samples of one block
     * reads the table at values in the block's range, which blends the entries of the nodes around that range, each
     * integrated over the TF between its two nodes; so the block's range widens to those nodes (and by
     * {@link #ROUNDING_MARGIN} for float32's values) before the TF's texels are tested.
     * @param grid the volume's block ranges
     * @param range the normalization range
     * @param tf the 1D transfer function
     * @param table the table integrated for {@code tf}
     * @return the occupancy
     */
    public static Occupancy ofPreIntegrated(
            BlockGrid grid, ValueRange range, TransferFunctionImage tf, PreIntegrationTable table) {
        int w = tf.width();
        int[] columns = columnsWithOpacity(tf);
        return new Occupancy(
                grid,
                tested(
                        grid,
                        range,
                        (vmin, vmax) -> anyOpacity(
                                columns,
                                firstTexel(table.nodeBelow(vmin - ROUNDING_MARGIN), w),
                                lastTexel(table.nodeAbove(vmax + ROUNDING_MARGIN), w))));
    }

    /**
     * How far outside a block's normalized range a sample's value may fall in the shader, far above float32's
     * rounding of v: an iso-value this close still marks the block, and a projection's leap keeps this much clear.
     */
    static final double ROUNDING_MARGIN = 1e-5;

    /** Whether a block whose samples take normalized values in {@code [vmin, vmax]} can contribute. */
    private interface BlockTest {
        boolean occupied(double vmin, double vmax);
    }

    /** One byte a block, 1 where {@code test} holds of its normalized range. */
    private static byte[] tested(BlockGrid grid, ValueRange range, BlockTest test) {
        byte[] occupied = new byte[grid.blockCount()];
        grid.forEachNormalized(range, (b, vmin, vmax) -> {
            if (test.occupied(vmin, vmax)) occupied[b] = 1;
        });
        return occupied;
    }

    private Occupancy(BlockGrid grid, byte[] occupied) {
        this.occupied = occupied;
        int count = 0;
        for (int z = 0, b = 0; z < grid.blocksZ(); z++) {
            for (int y = 0; y < grid.blocksY(); y++) {
                for (int x = 0; x < grid.blocksX(); x++, b++) {
                    if (occupied[b] == 0) continue;
                    count++;
                    include(0, x);
                    include(1, y);
                    include(2, z);
                }
            }
        }
        occupiedCount = count;
        this.grid = grid;
    }

    /** The largest clearance a block records: a byte's. */
    static final int MAX_CLEARANCE = 255;

    /**
     * Each block's chessboard distance to the nearest block that may contribute, 0 for such a block itself, capped at
     * {@link #MAX_CLEARANCE} (which it also is where none does): two raster passes over the 26 neighbours, forwards
     * and backwards, give this distance exactly (Rosenfeld and Pfaltz 1966). The passes run over the grid with a
     * border of one block that stays at the cap, so that no neighbour needs a bounds test. A TF edit that leaves the
     * scene sparse recomputes this (every frame of a TF drag).
     */
    private static byte[] clearance(BlockGrid grid, byte[] occupied, int occupiedCount) {
        byte[] out = new byte[occupied.length];
        if (occupiedCount == 0) {
            Arrays.fill(out, (byte) MAX_CLEARANCE);
            return out;
        }
        if (occupiedCount == occupied.length) return out;
        int nx = grid.blocksX(), ny = grid.blocksY(), nz = grid.blocksZ();
        int px = nx + 2, plane = px * (ny + 2);
        int[] d = new int[plane * (nz + 2)];
        Arrays.fill(d, MAX_CLEARANCE);
        for (int z = 0, b = 0; z < nz; z++) {
            for (int y = 0; y < ny; y++) {
                int row = (z + 1) * plane + (y + 1) * px + 1;
                for (int x = 0; x < nx; x++, b++) if (occupied[b] != 0) d[row + x] = 0;
            }
        }
        sweep(d, 1, nx, ny, nz);
        sweep(d, -1, nx, ny, nz);
        for (int z = 0, b = 0; z < nz; z++) {
            for (int y = 0; y < ny; y++) {
                int row = (z + 1) * plane + (y + 1) * px + 1;
                for (int x = 0; x < nx; x++, b++) out[b] = (byte) d[row + x];
            }
        }
        return out;
    }

    /**
     * One raster pass of {@link #clearance} over the bordered grid {@code d} ({@code nx}×{@code ny}×{@code nz} inside
     * a border of one block): forwards ({@code sign} 1) or backwards (−1), each block takes the least of its own
     * distance and one more than each of the 13 neighbours the pass has visited before it: the 3×3 of the plane it
     * left last, the 3 of the row it left last and the block just before. The least of the 3×3 and of the 3 are taken
     * once per plane and per row, which share them among their blocks, instead of once per block (the same minima,
     * so the same distances, in about half the time).
     */
    private static void sweep(int[] d, int sign, int nx, int ny, int nz) {
        int px = nx + 2, plane = px * (ny + 2);
        int[] square = new int[plane]; // at (x, y): the least over the 3×3 around it in the plane left last
        int[] across = new int[plane]; // at (x, y): the least of (x - 1, x, x + 1), for the rows passed in this plane
        Arrays.fill(square, MAX_CLEARANCE); // before the first plane: the border
        Arrays.fill(across, MAX_CLEARANCE); // its border rows, y = 0 and ny + 1, are never written
        for (int zz = 1; zz <= nz; zz++) {
            int z = sign > 0 ? zz : nz + 1 - zz;
            for (int yy = 1; yy <= ny; yy++) {
                int y = sign > 0 ? yy : ny + 1 - yy;
                // the row left last: this plane's, or at the plane's first row the border
                int at = z * plane + y * px, in = y * px, last = in - sign * px;
                for (int xx = 1; xx <= nx; xx++) {
                    int x = sign > 0 ? xx : nx + 1 - xx, i = at + x;
                    if (d[i] == 0) continue;
                    d[i] = Math.min(d[i], Math.min(Math.min(square[in + x], across[last + x]), d[i - sign]) + 1);
                }
                for (int x = 1; x <= nx; x++) {
                    across[in + x] = Math.min(Math.min(d[at + x - 1], d[at + x]), d[at + x + 1]);
                }
            }
            for (int j = px + 1; j < plane - px; j++) {
                square[j] = Math.min(Math.min(across[j - px], across[j]), across[j + px]);
            }
        }
    }

    /** Whether a 2D TF has any opacity over the texels a block's values and gradient magnitudes can blend. */
    private static BlockTest transferFunctionTest2D(TransferFunctionImage tf, double gmax) {
        int w = tf.width(), h = tf.height();
        int[] nonZero = summedNonZeroOpacity(tf);
        return (vmin, vmax) -> {
            double ymax = gmax > 0 ? Math.sqrt(3) * (vmax - vmin) / 2 / gmax : 0;
            return count(nonZero, w, h, texel(vmin, w), texel(vmax, w) + 1, 0, texel(ymax, h) + 1) > 0;
        };
    }

    /** The lower of the two texels linear filtering blends at coordinate {@code x} across {@code n} texels. */
    private static int texel(double x, int n) {
        int k = (int) Math.floor(x * n - 0.5);
        return Math.max(0, Math.min(n - 1, k));
    }

    /** Summed-area table of "opacity is not zero", (w+1)×(h+1), rows bottom first as the TF table. */
    private static int[] summedNonZeroOpacity(TransferFunctionImage tf) {
        int w = tf.width(), h = tf.height();
        float[] rgba = tf.texels();
        int[] s = new int[(w + 1) * (h + 1)];
        for (int r = 0; r < h; r++) {
            for (int c = 0; c < w; c++) {
                int one = rgba[4 * (r * w + c) + 3] > 0 ? 1 : 0;
                s[(r + 1) * (w + 1) + c + 1] =
                        one + s[r * (w + 1) + c + 1] + s[(r + 1) * (w + 1) + c] - s[r * (w + 1) + c];
            }
        }
        return s;
    }

    /** Non-zero opacities in columns c0..c1 and rows r0..r1, both inclusive and clamped. */
    private static int count(int[] s, int w, int h, int c0, int c1, int r0, int r1) {
        c1 = Math.min(c1, w - 1);
        r1 = Math.min(r1, h - 1);
        int x0 = c0, x1 = c1 + 1, y0 = r0, y1 = r1 + 1;
        return s[y1 * (w + 1) + x1] - s[y0 * (w + 1) + x1] - s[y1 * (w + 1) + x0] + s[y0 * (w + 1) + x0];
    }

    private void include(int axis, int b) {
        boundsMin[axis] = Math.min(boundsMin[axis], b);
        boundsMax[axis] = Math.max(boundsMax[axis], b);
    }

    /** {@return one byte a block, 1 where it may contribute, block index x fastest} */
    public byte[] occupied() {
        return occupied;
    }

    /**
     * {@return one byte a block, block index x fastest, read unsigned: 0 where the block may contribute, else c ≥ 1
     * such that no block within chessboard distance c − 1 of it may (at most {@link #MAX_CLEARANCE}), so that a ray
     * can leap out of that whole cube of blocks at once; computed on the first call}
     */
    public synchronized byte[] clearance() {
        if (clearance == null) clearance = clearance(grid, occupied, occupiedCount);
        return clearance;
    }

    /** {@return how many blocks may contribute} */
    public int occupiedCount() {
        return occupiedCount;
    }

    /** {@return the fraction of blocks that may contribute} */
    public double fraction() {
        return occupied.length == 0 ? 0 : (double) occupiedCount / occupied.length;
    }

    /** {@return whether no block contributes (the composite is the background everywhere)} */
    public boolean isEmpty() {
        return occupiedCount == 0;
    }

    /**
     * {@return the lowest occupied block index along {@code axis} (undefined when {@link #isEmpty})}
     * @param axis 0, 1 or 2 for x, y or z
     */
    public int boundsMin(int axis) {
        return boundsMin[axis];
    }

    /**
     * {@return the highest occupied block index along {@code axis} (undefined when {@link #isEmpty})}
     * @param axis 0, 1 or 2 for x, y or z
     */
    public int boundsMax(int axis) {
        return boundsMax[axis];
    }
}
