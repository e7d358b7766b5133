package tiger.volume.brick;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.ByteBuffer;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import tiger.volume.VolumeException;

/**
 * The feed over the host cache, against {@link FakeSource}: nothing is at hand before it is wanted, a wanted brick
 * arrives with the voxels a synchronous read gives, and once a read has failed every poll reports it with the
 * source's message.
 */
@Timeout(30)
class CachedBrickFeedTest {
    private static final int[] DIMS = {24, 24, 24};

    @Test
    void aWantedBrickArrivesWithTheSourcesVoxels() throws InterruptedException {
        FakeSource source = new FakeSource(DIMS, origin -> Thread.sleep(5));
        BrickLayout layout = BrickLayout.of(source, 6);
        BrickKey near = new BrickKey(0, 1, 2, 3), far = new BrickKey(0, 3, 3, 3);
        try (CachedBrickFeed feed = new CachedBrickFeed(source, layout, 4 * layout.slotTexels() * 2, 1)) {
            assertNull(feed.poll(near), "nothing is read before it is wanted");
            assertEquals(0, source.reads.size());
            feed.want(List.of(near, far));
            ByteBuffer data = awaitBrick(feed, near);
            assertEquals(new SynchronousBrickFeed(source, layout).poll(near), data);
            awaitBrick(feed, far);
            assertEquals(2 * layout.slotTexels() * 2, feed.statistics().bytesFetched());
        }
    }

    @Test
    void aFailedReadIsReportedByEveryPoll() throws InterruptedException {
        FakeSource source = new FakeSource(DIMS, origin -> {
            if (origin[0] == -1) throw new VolumeException("http://127.0.0.1/s", "chunk '0/0.0.0' HTTP 403", null);
        });
        BrickLayout layout = BrickLayout.of(source, 6);
        try (CachedBrickFeed feed = new CachedBrickFeed(source, layout, 8 * layout.slotTexels() * 2, 1)) {
            BrickKey good = new BrickKey(0, 1, 0, 0);
            // the good brick first on its own: once a read has failed, every poll reports it
            feed.want(List.of(good));
            awaitBrick(feed, good);
            feed.want(List.of(good, new BrickKey(0, 0, 0, 0)));
            while (feed.statistics().failedBricks() == 0) Thread.sleep(1);
            VolumeException e = assertThrows(VolumeException.class, () -> feed.poll(good));
            assertEquals("http://127.0.0.1/s: chunk '0/0.0.0' HTTP 403", e.getMessage());
        }
    }

    /** Polls until the brick is at hand (the class's timeout bounds the wait). */
    private static ByteBuffer awaitBrick(CachedBrickFeed feed, BrickKey key) throws InterruptedException {
        ByteBuffer data;
        while ((data = feed.poll(key)) == null) Thread.sleep(1);
        return data;
    }
}
