package tiger.ui;

import java.util.Locale;
import tiger.render.FootprintLevels;

/**
 * Where a streamed view's bricks stood when a frame was rendered, taken on the render thread with the frame and shown
 * with it on the EDT (so the EDT reads no GL state): the GPU's bricks, the requests the frame left open, the levels
 * it asked for and the host cache's traffic and memory.
 *
 * @param residentBricks the bricks on the GPU
 * @param pyramidBricks the bricks of every level; more than fit the GPU budget means distant parts show coarser
 * @param pendingBricks the bricks the frame needed and lacked (still loading, or over the frame's upload budget):
 *     where they are, samples took a coarser level; 0 once the frame is the exact image of its settings
 * @param levels the levels the frame's samples take by the footprint rule once nothing is pending
 * @param bytesFetched the bytes of every brick read from the store so far
 * @param hostBytes the bytes the host cache holds now
 * @param hostBudgetBytes its budget
 */
public record StreamState(
        int residentBricks,
        long pyramidBricks,
        int pendingBricks,
        FootprintLevels levels,
        long bytesFetched,
        long hostBytes,
        long hostBudgetBytes) {
    /** {@return whether nothing the frame needed was missing: its image is the exact one of its settings} */
    public boolean settled() {
        return pendingBricks == 0;
    }

    /** {@return the state in a few words, for a status line} */
    public String describe() {
        String levelWords = levels.finest() == levels.coarsest()
                ? "level " + levels.finest()
                : "levels " + levels.finest() + "-" + levels.coarsest();
        return String.format(
                Locale.ROOT,
                "bricks %d/%d resident, %d pending, %s, %.1f MB fetched, host cache %.1f of %.1f MiB",
                residentBricks,
                pyramidBricks,
                pendingBricks,
                levelWords,
                bytesFetched / 1e6,
                hostBytes / 1048576.0,
                hostBudgetBytes / 1048576.0);
    }
}
