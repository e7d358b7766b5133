package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import tiger.render.BrickedVolume;
import tiger.render.HeadlessRenderer;
import tiger.render.OutOfCoreStore;
import tiger.render.RenderSettings;
import tiger.volume.brick.CachedBrickFeed;
import tiger.volume.io.BundledDatasets;
import tiger.volume.zarr.LocalStore;
import tiger.volume.zarr.OmeZarrWriter;

/**
 * What the tests of a streaming view share: the engine (256×256×128 uint8) written by {@link OmeZarrWriter} as a
 * pyramid of 3 levels, 97 bricks of 62³ (75 at level 0), opened to stream; its one-shot streamed render; and the host
 * cache's loader threads, which a closed view must have stopped.
 */
final class StreamedEngine {
    /** The bricks of the engine's pyramid: 5×5×3, 3×3×2 and 2×2×1. */
    static final int PYRAMID_BRICKS = 97;

    private StreamedEngine() {}

    /** {@return the store's folder under {@code dir}} */
    static Path folder(Path dir) {
        return dir.resolve("engine.ome.zarr");
    }

    /** The engine written under {@code dir} and opened to stream through a host cache of {@code hostBudget} bytes. */
    static OutOfCoreStore open(Path dir, long hostBudget) throws Exception {
        Path folder = folder(dir);
        OmeZarrWriter.write(BundledDatasets.engine(), folder);
        return OutOfCoreStore.open(new LocalStore(folder), null, hostBudget, BrickedVolume.DEFAULT_GPU_BUDGET_BYTES);
    }

    /**
     * {@return the image {@link HeadlessRenderer#stream} settles on for {@code s} at level-of-detail {@code bias},
     * through a feed of its own}
     */
    static BufferedImage headless(OutOfCoreStore store, RenderSettings s, double bias) {
        BrickedVolume bricks = store.bricks();
        try (CachedBrickFeed feed = store.feed(bricks);
                HeadlessRenderer gpu = HeadlessRenderer.stream(bricks, feed, OutOfCoreStore.FRAME_BYTES, bias)) {
            HeadlessRenderer.Settling settled = gpu.settle(s, 10_000, 120_000_000_000L);
            assertEquals(0, settled.pending(), "the headless stream settles: " + settled);
            return gpu.image(s);
        }
    }

    /** {@return the host caches' loader threads alive now} */
    static long loaderThreads() {
        return Thread.getAllStackTraces().keySet().stream()
                .filter(t -> t.isAlive() && t.getName().startsWith("tiger-brick-loader-"))
                .count();
    }

    /** Waits up to 10 s for every loader thread to end, failing if one is left. */
    static void awaitNoLoaders() throws InterruptedException {
        long end = System.currentTimeMillis() + 10_000;
        while (loaderThreads() > 0 && System.currentTimeMillis() < end) Thread.sleep(20);
        assertEquals(0, loaderThreads(), "the loader threads end when the view closes");
    }
}
