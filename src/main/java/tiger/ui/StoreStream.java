package tiger.ui;

import com.jogamp.opengl.GL3ES3;
import tiger.core.GLResource;
import tiger.math.Mat4;
import tiger.render.BrickedVolume;
import tiger.render.FootprintLevels;
import tiger.render.OutOfCoreStore;
import tiger.render.RenderSettings;
import tiger.volume.brick.BrickCache;
import tiger.volume.brick.CachedBrickFeed;

/**
 * A store streaming on a view's render thread: its out-of-core {@link BrickedVolume} and the {@link CachedBrickFeed}
 * that reads its bricks, both owned here, and what the last frame lacked. Disposing it closes the feed (its loader
 * threads stop) and frees the atlas. Render thread only.
 */
final class StoreStream implements GLResource {
    /**
     * The level-of-detail bias: 0, the footprint rule itself, where a sample takes the coarsest level whose voxel is
     * no larger than its pixel. Level 0 everywhere (negative infinity) would fetch every brick of the store for a
     * view whose pixels cover many voxels.
     */
    static final double BIAS = 0;

    private final BrickedVolume bricks;
    private final CachedBrickFeed feed;
    private int framePending; // the bricks the last frame lacked

    private StoreStream(BrickedVolume bricks, CachedBrickFeed feed) {
        this.bricks = bricks;
        this.feed = feed;
    }

    /** Starts streaming {@code store}: its coarsest level uploaded now, the loaders started; on the GL thread. */
    static StoreStream start(GL3ES3 gl, OutOfCoreStore store) {
        BrickedVolume bricks = store.bricks();
        CachedBrickFeed feed = store.feed(bricks);
        try {
            bricks.stream(gl, feed, OutOfCoreStore.FRAME_BYTES, BIAS);
        } catch (RuntimeException e) {
            feed.close();
            bricks.dispose(gl);
            throw e;
        }
        return new StoreStream(bricks, feed);
    }

    /** {@return the bricks the renderer samples} */
    BrickedVolume bricks() {
        return bricks;
    }

    /**
     * Takes what the frame just begun lacked, after its first draw: once that lacked nothing, the frame's later bands
     * (the same view) upload nothing, and the frame is one picture.
     */
    void frameBegun() {
        framePending = bricks.pending();
    }

    /** {@return whether the last frame lacked no brick: its image is the exact one of its settings} */
    boolean settled() {
        return framePending == 0;
    }

    /** {@return where the bricks stand after the last frame, rendered with {@code rendered} and {@code model}} */
    StreamState state(RenderSettings rendered, Mat4 model) {
        BrickCache.Statistics st = feed.statistics();
        return new StreamState(
                bricks.residentCount(),
                bricks.layout().pyramidBricks(),
                framePending,
                FootprintLevels.of(bricks, rendered, model, BIAS),
                st.bytesFetched(),
                st.residentBytes(),
                st.budgetBytes());
    }

    @Override
    public void dispose(GL3ES3 gl) {
        feed.close();
        bricks.dispose(gl);
    }
}
