package tiger.render;

import tiger.volume.ValueRange;

/**
 * Per block of a {@link BlockGrid}, how far the samples there can move a maximum (MIP) or minimum (MinIP)
 * intensity projection, for the shader's leaps (skipping.glsl with {@code PROJECTION_LEAPS}): for MIP the block's
 * largest normalized value, for MinIP the negated smallest, each widened by {@link Occupancy#ROUNDING_MARGIN} so
 * that no float32 sample there exceeds it. A ray whose value so far (negated for MinIP) is at least a block's bound
 * leaps over the block: none of its samples could change the value. GL-free.
 */
final class ProjectionLeapBounds {
    private ProjectionLeapBounds() {}

    /**
     * {@return one bound a block, block index x fastest}
     * @param maximum true for MIP, false for MinIP
     */
    static float[] of(BlockGrid grid, ValueRange range, boolean maximum) {
        float[] bounds = new float[grid.blockCount()];
        // the float nearest the widened end is within 6e-8 of it, far inside the margin
        grid.forEachNormalized(
                range,
                (b, vmin, vmax) -> bounds[b] =
                        (float) (maximum ? vmax + Occupancy.ROUNDING_MARGIN : -(vmin - Occupancy.ROUNDING_MARGIN)));
        return bounds;
    }
}
