package tiger.render;

import tiger.core.Effect;

/**
 * What one {@link VolumeRenderer#render} did, so that tests and the benchmark can see the skipping work: which
 * passes ran or were skipped, whether the transfer function was uploaded and the occupancy grid (for MIP and MinIP,
 * the block bounds of their leaps) recomputed, and whether the frame's shader leaps over empty space (and how much
 * of the volume is occupied).
 */
public record FrameAccount(
        Effect.FrameReport passes,
        int tfUploads,
        int occupancyUpdates,
        boolean emptySpaceSkipping,
        double occupiedFraction) {
    /** {@return how many passes ran} */
    public int passesRun() {
        return passes.passesRun();
    }

    /** {@return how many passes were skipped because their inputs had not changed} */
    public int passesSkipped() {
        return passes.passesSkipped();
    }
}
