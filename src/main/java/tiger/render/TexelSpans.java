package tiger.render;

import tiger.volume.ValueRange;

/**
 * For each block of a {@link BlockGrid}, the columns of a 1D TF table of a given width that linear filtering can
 * blend at the block's normalized values: what a 1D TF's occupancy test reads. A TF drag changes neither the grid,
 * the value range nor the table's width, so the renderer keeps the spans and a new TF costs one prefix-sum lookup
 * per block (the bunny's 188 416 blocks: 1.0 ms a TF, against 6.5 ms normalizing their values each time).
 */
final class TexelSpans {
    private final BlockGrid grid;
    private final ValueRange range;
    private final int width;
    private final int[] first, last;

    TexelSpans(BlockGrid grid, ValueRange range, int width) {
        this.grid = grid;
        this.range = range;
        this.width = width;
        first = new int[grid.blockCount()];
        last = new int[grid.blockCount()];
        grid.forEachNormalized(range, (b, vmin, vmax) -> {
            first[b] = Occupancy.firstTexel(vmin, width);
            last[b] = Occupancy.lastTexel(vmax, width);
        });
    }

    /** {@return whether these are the spans of {@code g}'s blocks under {@code r} across {@code w} texels} */
    boolean isFor(BlockGrid g, ValueRange r, int w) {
        return grid == g && width == w && range.equals(r);
    }

    BlockGrid grid() {
        return grid;
    }

    int width() {
        return width;
    }

    /** {@return the first texel block {@code b}'s values can blend} */
    int first(int b) {
        return first[b];
    }

    /** {@return the last texel block {@code b}'s values can blend} */
    int last(int b) {
        return last[b];
    }
}
