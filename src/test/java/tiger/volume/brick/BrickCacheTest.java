package tiger.volume.brick;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import tiger.volume.VolumeException;

/**
 * The host brick cache against fake sources that sleep, block or fail: the byte budget holds under concurrent
 * loads (sampled throughout, and as the peak), bricks hold the source's voxels and their true min/max, newer wants
 * replace older pending ones and load in their order, eviction is least recently used among unwanted bricks, a
 * failing source is reported once, and close stops loaders blocked in a read. A layout of payload 6 (8³ uint16
 * bricks of 1024 bytes) over a 48³ grid: 8×8×8 bricks; over a 48×20×1 grid, slots of 8×8×3.
 */
@Timeout(value = 60, unit = TimeUnit.SECONDS)
class BrickCacheTest {
    private static final int P = 6, BRICK = 8 * 8 * 8 * 2;
    private static final int[] DIMS = {48, 48, 48};

    @Test
    void theBudgetHoldsUnderConcurrentLoadsAndBricksHoldTheirVoxels() throws InterruptedException {
        FakeSource source = new FakeSource(DIMS, origin -> Thread.sleep(1));
        List<VolumeException> failures = new CopyOnWriteArrayList<>();
        long budget = 10L * BRICK;
        BrickLayout layout = BrickLayout.of(source, P);
        try (BrickCache cache = new BrickCache(source, layout, budget, 4, failures::add)) {
            Random random = new Random(18);
            for (int frame = 0; frame < 60; frame++) {
                List<BrickKey> keys = new ArrayList<>();
                for (int n = 0; n < 30; n++)
                    keys.add(new BrickKey(0, random.nextInt(8), random.nextInt(8), random.nextInt(8)));
                cache.want(keys);
                for (int sample = 0; sample < 20; sample++) {
                    BrickCache.Statistics s = cache.statistics();
                    assertTrue(s.residentBytes() + s.loadingBricks() * cache.brickBytes() <= budget, s.toString());
                    Thread.sleep(0, 200_000);
                }
            }
            idle(cache);
            BrickCache.Statistics s = cache.statistics();
            assertEquals(budget, s.peakBytes(), "the cache filled its budget and never went past it");
            assertEquals(10, s.residentBricks());
            assertTrue(s.bytesFetched() >= 60L * BRICK, "bricks were evicted and loaded again: " + s);
            assertEquals(source.reads.size() * (long) BRICK, s.bytesFetched());
            int checked = 0;
            for (int z = 0; z < 8; z++) {
                for (int y = 0; y < 8; y++) {
                    for (int x = 0; x < 8; x++) {
                        var brick = cache.resident(new BrickKey(0, x, y, z));
                        if (brick.isEmpty()) continue;
                        checked++;
                        assertBrickHoldsItsBox(brick.get(), layout, DIMS);
                    }
                }
            }
            assertEquals(10, checked);
        }
        assertTrue(failures.isEmpty());
    }

    @Test
    void aThinVolumesBricksAreItsLayoutsSlots() throws InterruptedException {
        int[] dims = {48, 20, 1}; // slots of 8×8×3: the layout's payload along z is the axis's one voxel
        FakeSource source = new FakeSource(dims, origin -> {});
        BrickLayout layout = BrickLayout.of(source, P);
        try (BrickCache cache = new BrickCache(source, layout, 3L * 8 * 8 * 3 * 2, 1, e -> {})) {
            assertEquals(8 * 8 * 3 * 2, cache.brickBytes());
            cache.want(List.of(new BrickKey(0, 7, 3, 0), new BrickKey(0, 0, 0, 0), new BrickKey(0, 3, 1, 0)));
            idle(cache);
            assertEquals(3, cache.statistics().residentBricks(), "three slots fill the budget");
            for (BrickKey k : List.of(new BrickKey(0, 7, 3, 0), new BrickKey(0, 0, 0, 0), new BrickKey(0, 3, 1, 0))) {
                assertBrickHoldsItsBox(cache.resident(k).orElseThrow(), layout, dims);
            }
        }
    }

    @Test
    void newerWantsReplaceOlderPendingOnesAndLoadInTheirOrder() throws InterruptedException {
        CountDownLatch started = new CountDownLatch(1), release = new CountDownLatch(1);
        FakeSource source = new FakeSource(DIMS, origin -> {
            started.countDown();
            release.await();
        });
        try (BrickCache cache = new BrickCache(source, BrickLayout.of(source, P), 100L * BRICK, 1, e -> {})) {
            cache.want(List.of(key(0), key(1), key(2), key(3)));
            assertTrue(started.await(10, TimeUnit.SECONDS));
            cache.want(List.of(key(5), key(4), key(0)));
            assertEquals(2, cache.statistics().pendingBricks(), "brick 0 is loading, 1 to 3 dropped");
            release.countDown();
            idle(cache);
            List<Integer> order = new ArrayList<>();
            for (int[] origin : source.reads) order.add((origin[0] + 1) / P);
            assertEquals(List.of(0, 5, 4), order);
            assertTrue(cache.resident(key(0)).isPresent());
            assertFalse(cache.resident(key(1)).isPresent());
        }
    }

    @Test
    void evictionTakesTheLeastRecentlyUsedUnwantedBrick() throws InterruptedException {
        FakeSource source = new FakeSource(DIMS, origin -> {});
        try (BrickCache cache = new BrickCache(source, BrickLayout.of(source, P), 3L * BRICK, 1, e -> {})) {
            cache.want(List.of(key(0), key(1), key(2)));
            idle(cache);
            cache.resident(key(0)); // used: 1 is now the least recent
            cache.want(List.of(key(3)));
            idle(cache);
            assertResident(cache, 2, 3, 0); // 1 evicted; these lookups leave 2 the least recent
            cache.want(List.of(key(4)));
            idle(cache);
            assertResident(cache, 3, 0, 4);
            // all three wanted: brick 5 finds no room and stays pending, nothing is evicted
            cache.want(List.of(key(0), key(3), key(4), key(5)));
            idle(cache);
            assertEquals(1, cache.statistics().pendingBricks());
            assertResident(cache, 4, 3, 0); // the order that want used them in: the first most recently
            cache.want(List.of(key(5)));
            idle(cache);
            assertResident(cache, 3, 0, 5);
            assertEquals(3L * BRICK, cache.statistics().peakBytes());
        }
    }

    @Test
    void aFailingSourceIsReportedOnceAndTheLoadersCarryOn() throws InterruptedException {
        FakeSource source = new FakeSource(DIMS, origin -> {
            if (origin[1] == -1) throw new VolumeException("http://127.0.0.1/s", "chunk '0/0.0.0' HTTP 403", null);
        });
        List<VolumeException> failures = new CopyOnWriteArrayList<>();
        try (BrickCache cache = new BrickCache(source, BrickLayout.of(source, P), 100L * BRICK, 2, failures::add)) {
            List<BrickKey> keys = new ArrayList<>();
            for (int x = 0; x < 8; x++) {
                keys.add(new BrickKey(0, x, 0, 0)); // fails: y origin −1
                keys.add(new BrickKey(0, x, 1, 0));
            }
            cache.want(keys);
            idle(cache);
            cache.want(keys); // the failed bricks are not asked for again
            idle(cache);
            BrickCache.Statistics s = cache.statistics();
            assertEquals(8, s.failedBricks());
            assertEquals(8, s.residentBricks());
            assertEquals(16, source.reads.size());
            assertEquals(1, failures.size());
            assertEquals(
                    "http://127.0.0.1/s: chunk '0/0.0.0' HTTP 403",
                    failures.get(0).getMessage());
        }
    }

    @Test
    void closeStopsLoadersBlockedInARead() throws InterruptedException {
        CountDownLatch blocked = new CountDownLatch(2);
        FakeSource source = new FakeSource(DIMS, origin -> {
            blocked.countDown();
            Thread.sleep(600_000);
        });
        BrickCache cache = new BrickCache(source, BrickLayout.of(source, P), 100L * BRICK, 2, e -> {});
        cache.want(List.of(key(0), key(1), key(2)));
        assertTrue(blocked.await(10, TimeUnit.SECONDS));
        long start = System.nanoTime();
        cache.close();
        long ms = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - start);
        assertTrue(ms < 2000, "close took " + ms + " ms");
        for (Thread t : Thread.getAllStackTraces().keySet()) {
            assertFalse(t.getName().startsWith("tiger-brick-loader-") && t.isAlive(), t + " still runs");
        }
        cache.close(); // a second close is harmless
    }

    private static BrickKey key(int x) {
        return new BrickKey(0, x, 0, 0);
    }

    /** Checks that exactly the bricks {@code xs} are resident, looking them up (so using them) in that order. */
    private static void assertResident(BrickCache cache, int... xs) {
        assertEquals(xs.length, cache.statistics().residentBricks());
        for (int x : xs) assertTrue(cache.resident(key(x)).isPresent(), "brick " + x + " is resident");
    }

    /** The brick's voxels are those of its layout's box, clamped, and its min/max theirs. */
    private static void assertBrickHoldsItsBox(BrickCache.Brick brick, BrickLayout layout, int[] dims) {
        BrickKey k = brick.key();
        int[] o = layout.origin(k), size = layout.boxSize();
        assertEquals(size[0] * size[1] * size[2] * 2, brick.data().remaining());
        int min = Integer.MAX_VALUE, max = Integer.MIN_VALUE, at = 0;
        for (int z = 0; z < size[2]; z++) {
            for (int y = 0; y < size[1]; y++) {
                for (int x = 0; x < size[0]; x++) {
                    int v = FakeSource.value(
                            clamp(o[0] + x, dims[0]), clamp(o[1] + y, dims[1]), clamp(o[2] + z, dims[2]));
                    assertEquals(v, brick.data().getShort(at) & 0xFFFF, k + " voxel " + x + "," + y + "," + z);
                    at += 2;
                    min = Math.min(min, v);
                    max = Math.max(max, v);
                }
            }
        }
        assertEquals(min, brick.min(), k.toString());
        assertEquals(max, brick.max(), k.toString());
    }

    private static int clamp(int v, int n) {
        return Math.max(0, Math.min(n - 1, v));
    }

    /** Waits until nothing loads and nothing changes for 100 ms (every loader waits for work or for room). */
    private static void idle(BrickCache cache) throws InterruptedException {
        BrickCache.Statistics last = null;
        for (int quiet = 0; quiet < 10; ) {
            BrickCache.Statistics s = cache.statistics();
            quiet = s.loadingBricks() == 0 && s.equals(last) ? quiet + 1 : 0;
            last = s;
            Thread.sleep(10);
        }
    }
}
