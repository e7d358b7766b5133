package tiger.volume.brick;

import java.nio.ByteBuffer;
import tiger.volume.VolumeException;

/**
 * Where a renderer takes brick data from without waiting: each frame it asks for the bricks it needs, nearest first,
 * and uploads those that are at hand. A cache that loads in the background answers null for a brick still on its
 * way (and loads it); {@link SynchronousBrickFeed} reads every brick at once.
 */
public interface BrickFeed {
    /**
     * {@return the brick's stored values when they are at hand (its {@link BrickLayout#boxSize} voxels, x fastest,
     * little-endian, positioned at 0), else null after asking for them}
     *
     * @param key the brick
     * @throws VolumeException when the brick cannot be read, naming its source
     */
    ByteBuffer poll(BrickKey key) throws VolumeException;
}
