package tiger.cli;

import com.google.gson.JsonObject;
import java.awt.image.BufferedImage;
import java.util.Locale;
import java.util.Optional;
import tiger.render.BrickedVolume;
import tiger.render.GradientSource;
import tiger.render.HeadlessRenderer;
import tiger.render.RenderSettings;
import tiger.volume.StoredRange;
import tiger.volume.ValueRange;
import tiger.volume.VolumeException;
import tiger.volume.brick.BrickCache;
import tiger.volume.brick.BrickLayout;
import tiger.volume.brick.CachedBrickFeed;
import tiger.volume.brick.OmeZarrBrickSource;

/**
 * {@code ./tiger render --stream}: an OME-Zarr store rendered out of core, with no volume in memory. Its bricks come
 * through a host cache ({@link CachedBrickFeed}) and frames are rendered until no brick the view needs is missing,
 * so the image is the in-core one of the same data and range.
 */
final class StreamedRender {
    /** The host cache's budget unless {@code --host-budget} gives one. */
    static final double DEFAULT_HOST_BUDGET_MIB = 1024;

    /** Bounds on settling: a store that has not delivered every brick by then is refused. */
    private static final int MAX_FRAMES = 10_000;

    private static final long TIMEOUT_S = 300;
    /** The host cache's loader threads. */
    private static final int LOADERS = 2;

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
        OmeZarrBrickSource source = OmeZarrBrickSource.open(volume.store());
        ValueRange range = valueRange(source, s, json);
        BrickedVolume bricks = BrickedVolume.of(source, range, BrickLayout.DEFAULT_PAYLOAD, gpuBudget);
        long brickBytes = bricks.layout().slotTexels() * source.type().bytes();
        if (hostBudget < brickBytes) {
            throw new UsageException(String.format(
                    Locale.ROOT,
                    "%s: a host budget of %.2f MiB holds no brick of %.2f MiB; raise --host-budget MIB",
                    source.location(),
                    hostBudget / 1048576.0,
                    brickBytes / 1048576.0));
        }
        long t0 = System.nanoTime();
        try (CachedBrickFeed feed = new CachedBrickFeed(source, bricks.layout(), hostBudget, LOADERS);
                HeadlessRenderer gpu = HeadlessRenderer.stream(bricks, feed, BrickedVolume.DEFAULT_FRAME_BYTES)) {
            HeadlessRenderer.Settling settled = gpu.settle(s, MAX_FRAMES, TIMEOUT_S * 1_000_000_000L);
            if (settled.pending() > 0) {
                throw new VolumeException(
                        source.location(),
                        "did not settle: " + settled.pending() + " bricks still missing after " + settled.frames()
                                + " frames and " + Math.round((System.nanoTime() - t0) / 1e9) + " s (at most "
                                + MAX_FRAMES + " frames or " + TIMEOUT_S + " s); a larger --host-budget or"
                                + " --gpu-budget may help",
                        null);
            }
            if (settled.resident() < settled.total()) {
                System.err.println("tiger render: warning: the GPU budget holds " + settled.resident() + " of the "
                        + settled.total() + " bricks of " + source.location() + "; where finer ones did not fit the"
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

    /**
     * The normalization: {@code --range}, else the store's omero window, else the coarsest level's range, an estimate
     * (a level of means is narrower than the data), said in a warning; which one goes into {@code json}.
     */
    private static ValueRange valueRange(OmeZarrBrickSource source, RenderSettings s, JsonObject json)
            throws VolumeException {
        Optional<ValueRange> window = source.image().valueRange();
        ValueRange range;
        String from;
        if (s.valueRange() != null) {
            range = s.valueRange();
            from = "--range";
        } else if (window.isPresent()) {
            range = window.get();
            from = "omero window";
        } else {
            int last = source.levelCount() - 1;
            StoredRange stored = source.storedRange(last);
            double slope = source.image().slope(), intercept = source.image().intercept();
            double a = slope * stored.lo() + intercept, b = slope * stored.hi() + intercept;
            range = new ValueRange(Math.min(a, b), Math.max(a, b));
            from = "coarsest level (an estimate)";
            System.err.println("tiger render: warning: " + source.location() + " states no omero window; the range "
                    + range.lo() + " .. " + range.hi() + " is level " + last + "'s, narrower than the data's, whose"
                    + " values beyond it clamp (give --range LO HI)");
        }
        json.add("value_range", RenderCommand.numbers(range.lo(), range.hi()));
        json.addProperty("value_range_from", from);
        return range;
    }
}
