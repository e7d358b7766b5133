package tiger.cli;

import com.google.gson.JsonObject;
import java.awt.image.BufferedImage;
import tiger.render.BrickedVolume;
import tiger.render.GradientSource;
import tiger.render.HeadlessRenderer;
import tiger.render.OutOfCoreStore;
import tiger.render.RenderSettings;
import tiger.volume.ValueRange;
import tiger.volume.VolumeException;
import tiger.volume.brick.BrickCache;
import tiger.volume.brick.CachedBrickFeed;

/**
 * {@code ./tiger render --stream}: an OME-Zarr store rendered out of core, with no volume in memory. Its bricks come
 * through a host cache ({@link CachedBrickFeed}) and frames are rendered until no brick the view needs is missing,
 * so the image is the in-core one of the same data and range.
 */
final class StreamedRender {
    /** Bounds on settling: a store that has not delivered every brick by then is refused. */
    private static final int MAX_FRAMES = 10_000;

    private static final long TIMEOUT_S = 300;

    /** What was rendered: the timed frames, the resting image and its samples. */
    record Result(double[] ms, BufferedImage image, long samples) {}

    private StreamedRender() {}

    /** Refuses the settings out of core cannot render, naming the option to use instead. */
    static void check(RenderSettings s, boolean reference) {
        if (reference) throw new UsageException("--stream renders on the GPU; --reference needs the volume in memory");
        if (s.transferFunction2D() != null) {
            throw new UsageException("--stream renders with a 1D transfer function (--tf FILE.png): a 2D one (--tf2d)"
                    + " scales its gradient axis by the largest gradient of every voxel");
        }
        if (s.needsGradient() && s.gradientSource() == GradientSource.PRECOMPUTED) {
            throw new UsageException("--stream takes gradients in the shader (--gradient shader), not precomputed");
        }
    }

    /**
     * Renders {@code volume}'s store out of core into {@code json}'s renderer, range and streaming fields.
     * @param hostBudget the bytes the host cache may hold
     * @param gpuBudget the bytes of the GPU atlas
     */
    static Result render(
            VolumeArgs volume, RenderSettings s, int frames, long hostBudget, long gpuBudget, JsonObject json)
            throws VolumeException {
        OutOfCoreStore store = OutOfCoreStore.open(volume.store(), s.valueRange(), hostBudget, gpuBudget);
        store.rangeWarning()
                .ifPresent(w -> System.err.println("tiger render: warning: " + w + " (give --range LO HI)"));
        ValueRange range = store.valueRange();
        json.add("value_range", RenderCommand.numbers(range.lo(), range.hi()));
        json.addProperty("value_range_from", store.rangeOrigin().label());
        BrickedVolume bricks = store.bricks();
        long brickBytes = store.brickBytes();
        long t0 = System.nanoTime();
        try (CachedBrickFeed feed = store.feed(bricks);
                HeadlessRenderer gpu = HeadlessRenderer.stream(bricks, feed, OutOfCoreStore.FRAME_BYTES)) {
            HeadlessRenderer.Settling settled = gpu.settle(s, MAX_FRAMES, TIMEOUT_S * 1_000_000_000L);
            if (settled.pending() > 0) {
                throw new VolumeException(
                        store.location(),
                        "did not settle: " + settled.pending() + " bricks still missing after " + settled.frames()
                                + " frames and " + Math.round((System.nanoTime() - t0) / 1e9) + " s (at most "
                                + MAX_FRAMES + " frames or " + TIMEOUT_S + " s); a larger --host-budget or"
                                + " --gpu-budget may help",
                        null);
            }
            if (settled.resident() < settled.total()) {
                System.err.println("tiger render: warning: the GPU budget holds " + settled.resident() + " of the "
                        + settled.total() + " bricks of " + store.location() + "; where finer ones did not fit the"
                        + " image shows coarser levels (raise --gpu-budget MIB)");
            }
            BrickCache.Statistics st = feed.statistics();
            Result r = new Result(
                    gpu.time(s, frames), gpu.image(s), gpu.statistics(s).samples());
            json.addProperty("renderer", gpu.info().renderer());
            json.addProperty("gl", gpu.info().version());
            json.addProperty("route", gpu.info().route().name());
            JsonObject streamed = new JsonObject();
            streamed.addProperty("bricks", st.bytesFetched() / brickBytes);
            streamed.addProperty("brick_bytes", brickBytes);
            streamed.addProperty("bytes_fetched", st.bytesFetched());
            streamed.addProperty("peak_host_bytes", st.peakBytes());
            streamed.addProperty("host_budget_bytes", st.budgetBytes());
            streamed.addProperty("frames_to_settle", settled.frames());
            streamed.addProperty("resident_bricks", settled.resident());
            streamed.addProperty("pyramid_bricks", settled.total());
            streamed.addProperty("settle_ms", (System.nanoTime() - t0) / 1e6);
            json.add("streamed", streamed);
            return r;
        }
    }
}
