package tiger.volume.brick;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import tiger.volume.VolumeException;

/**
 * A {@link BrickFeed} that reads each brick from its {@link BrickSource} when asked, on the caller's thread: for
 * sources in memory, where a read is a copy. Each answer is a new buffer.
 */
public final class SynchronousBrickFeed implements BrickFeed {
    private final BrickSource source;
    private final BrickLayout layout;

    /**
     * A feed of {@code source}'s bricks as {@code layout} cuts them.
     *
     * @param source the levels
     * @param layout their bricks
     */
    public SynchronousBrickFeed(BrickSource source, BrickLayout layout) {
        this.source = source;
        this.layout = layout;
    }

    @Override
    public ByteBuffer poll(BrickKey key) throws VolumeException {
        ByteBuffer box = ByteBuffer.allocateDirect(
                        Math.toIntExact(layout.slotTexels() * source.type().bytes()))
                .order(ByteOrder.LITTLE_ENDIAN);
        source.read(key.level(), layout.origin(key), layout.boxSize(), box);
        return box.flip();
    }
}
