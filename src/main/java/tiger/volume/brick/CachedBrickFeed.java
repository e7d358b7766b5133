package tiger.volume.brick;

import java.nio.ByteBuffer;
import java.util.List;
import tiger.volume.VolumeException;

/**
 * A {@link BrickFeed} over a {@link BrickCache}: a frame's {@link #want} becomes the cache's, which its loaders read
 * in the background, and {@link #poll} answers from the resident bricks without waiting. The renderer asks only for
 * the bricks its GPU atlas lacks, so the host budget is spent on those, not on copies of bricks already uploaded.
 * Thread-safe; close it to stop the loaders.
 */
public final class CachedBrickFeed implements BrickFeed, AutoCloseable {
    private final BrickCache cache;
    private volatile VolumeException failure;

    /**
     * A feed of {@code source}'s bricks through a new cache of {@code budgetBytes} read by {@code threads} loaders.
     *
     * @param source where bricks are read
     * @param layout how the source's levels are cut into bricks (the renderer's)
     * @param budgetBytes the host memory the cache's bricks (resident and being read) may take
     * @param threads the loader threads, at least 1
     * @throws IllegalArgumentException when the layout is not the source's, or the budget holds no brick
     */
    public CachedBrickFeed(BrickSource source, BrickLayout layout, long budgetBytes, int threads) {
        cache = new BrickCache(source, layout, budgetBytes, threads, e -> failure = e);
    }

    @Override
    public void want(List<BrickKey> keys) {
        cache.want(keys);
    }

    /**
     * {@inheritDoc}
     *
     * @throws VolumeException the first failed read of any brick, once one has failed: the frame could not become
     *     exact, and the source's message names what is wrong
     */
    @Override
    public ByteBuffer poll(BrickKey key) throws VolumeException {
        VolumeException failed = failure;
        if (failed != null) throw failed;
        return cache.resident(key).map(BrickCache.Brick::data).orElse(null);
    }

    /** {@return what the cache holds and does now: resident bricks, pending requests, bytes fetched} */
    public BrickCache.Statistics statistics() {
        return cache.statistics();
    }

    /** Stops the cache's loaders ({@link BrickCache#close}). */
    @Override
    public void close() {
        cache.close();
    }
}
