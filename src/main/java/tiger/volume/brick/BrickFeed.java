package tiger.volume.brick;

import java.nio.ByteBuffer;
import java.util.List;
import tiger.volume.VolumeException;

/**
 * Where a renderer takes brick data from without waiting: each frame it tells the feed the bricks it needs and lacks
 * ({@link #want}, nearest first), then polls them and uploads those at hand. A cache that loads in the background
 * ({@link CachedBrickFeed}) answers null for a brick still on its way; {@link SynchronousBrickFeed} reads every brick
 * at once.
 */
public interface BrickFeed {
    /**
     * Asks for the bricks a frame lacks, replacing the previous frame's request; a feed that reads on the spot has
     * nothing to do.
     *
     * @param keys the bricks, most needed first
     */
    default void want(List<BrickKey> keys) {}

    /**
     * {@return the brick's stored values when they are at hand (its {@link BrickLayout#boxSize} voxels, x fastest,
     * little-endian, positioned at 0), else null}
     *
     * @param key the brick
     * @throws VolumeException when the brick cannot be read, naming its source
     */
    ByteBuffer poll(BrickKey key) throws VolumeException;
}
