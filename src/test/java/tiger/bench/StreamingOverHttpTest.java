package tiger.bench;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import tiger.volume.VolumeException;
import tiger.volume.brick.BrickCache;
import tiger.volume.brick.BrickKey;
import tiger.volume.brick.BrickLayout;
import tiger.volume.brick.BrickSource;
import tiger.volume.brick.OmeZarrBrickSource;
import tiger.volume.zarr.HttpStore;
import tiger.volume.zarr.LocalStore;

/**
 * The host side end to end, as the streaming benchmark uses it: a generated store served by {@link StoreServer},
 * read through {@link HttpStore} by an {@link OmeZarrBrickSource} into a {@link BrickCache} with a budget of 6
 * bricks. The wanted bricks (the coarse levels first, then level 0) arrive with the voxels the folder holds, the
 * budget holds (peak 6 bricks) with the rest of the wants pending, and no failure is reported.
 */
@Timeout(value = 120, unit = TimeUnit.SECONDS)
class StreamingOverHttpTest {
    @TempDir
    Path dir;

    @Test
    void bricksStreamOverHttpWithinTheBudget() throws IOException, InterruptedException {
        Path out = dir.resolve("s.ome.zarr");
        SyntheticPyramid.write(out, new int[] {300, 260, 140}, 2);
        BrickSource local = OmeZarrBrickSource.open(new LocalStore(out));
        List<VolumeException> failures = new CopyOnWriteArrayList<>();
        try (StoreServer server = new StoreServer(out, 4)) {
            BrickSource remote = OmeZarrBrickSource.open(new HttpStore(server.uri(), HttpStore.Limits.defaults()));
            long brick = 64L * 64 * 64 * 2;
            BrickLayout layout = BrickLayout.of(remote, BrickLayout.DEFAULT_PAYLOAD);
            try (BrickCache cache = new BrickCache(remote, layout, 6 * brick, 2, failures::add)) {
                List<BrickKey> wants = new ArrayList<>();
                wants.add(new BrickKey(3, 0, 0, 0)); // 38×33×18: one brick
                for (int y = 0; y < 2; y++) for (int x = 0; x < 2; x++) wants.add(new BrickKey(2, x, y, 0));
                for (int x = 0; x < 5; x++) wants.add(new BrickKey(0, x, 2, 1)); // a row through the middle
                cache.want(wants);
                BrickCache.Statistics s;
                do {
                    Thread.sleep(20);
                    s = cache.statistics();
                } while (s.residentBricks() < 6 || s.loadingBricks() > 0);
                assertEquals(6, s.residentBricks());
                assertEquals(4, s.pendingBricks(), "no room for the last 4 wants: every resident brick is wanted");
                assertEquals(6 * brick, s.peakBytes());
                for (BrickKey key : wants.subList(0, 6)) {
                    ByteBuffer expected = ByteBuffer.allocate((int) brick).order(ByteOrder.LITTLE_ENDIAN);
                    local.read(key.level(), layout.origin(key), layout.boxSize(), expected);
                    assertEquals(
                            expected.flip(), cache.resident(key).orElseThrow().data(), key.toString());
                }
                assertTrue(server.bytesServed() > 0);
            }
        }
        assertArrayEquals(new Object[0], failures.toArray());
    }
}
