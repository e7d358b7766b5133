package tiger.bench;

import com.jogamp.opengl.GL3ES3;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import tiger.render.BrickedVolume;
import tiger.render.ImageDifference;
import tiger.render.OutOfCoreStore;
import tiger.render.RenderSettings;
import tiger.render.RowBands;
import tiger.render.Upsampler;
import tiger.render.VolumeRenderer;
import tiger.ui.FrameBudget;
import tiger.volume.ValueRange;
import tiger.volume.brick.BrickCache;
import tiger.volume.brick.CachedBrickFeed;
import tiger.volume.zarr.HttpStore;

/**
 * One viewing of a store over HTTP as the viewer shows it, on the GL thread: open the store, show the first image
 * (the view's cheap frame, then its final frame in bands, with whatever bricks are resident), orbit with the view's interactive frames
 * ({@link FrameBudget}: fewer pixels, then a longer step, upsampled to the view's size), then rest and render final
 * frames in bands until one had every brick its footprint level of detail asks for (level-of-detail bias 0), the
 * exact image. Bricks stream through a host cache of the given budget into an atlas of the given GPU budget.
 */
final class StreamedViewing {
    /** A store that has not settled by then fails the viewing. */
    private static final long SETTLE_TIMEOUT_NS = 120_000_000_000L;

    /**
     * What one viewing measured.
     *
     * @param openMs from opening the store to its metadata read
     * @param coarsestMs making the coarsest level resident (read and uploaded on the GL thread)
     * @param firstImageMs from opening the store to the first image read back: the view's interactive frame
     *     before any frame was measured ({@link FrameBudget#interactive})
     * @param firstFinalMs from opening the store to the first final frame read back, with the bricks at hand
     * @param orbitFrameMs each interactive frame's time, upsampled and read back
     * @param orbitSides each interactive frame's width in pixels
     * @param orbitSteps each interactive frame's step in voxels
     * @param settleMs from the last orbit frame to the exact image read back
     * @param settleFrames the final frames rendered until then, the exact one included
     * @param finalFrameMs each final frame's time, its bands and readback
     * @param exactIsOneShot whether the exact image equals a frame of the same settings rendered whole
     * @param bricksResident the bricks resident on the GPU at rest
     * @param atlasSlots the GPU atlas's slots
     * @param cache the host cache's statistics at the end
     * @param heapPeakBytes the most JVM heap in use during the viewing
     * @param gpuBytes the atlas's and page tables' bytes
     * @param httpRequests the requests the server answered during the viewing
     * @param httpBytes the body bytes the server sent during the viewing
     */
    record Result(
            double openMs,
            double coarsestMs,
            double firstImageMs,
            double firstFinalMs,
            double[] orbitFrameMs,
            int[] orbitSides,
            double[] orbitSteps,
            double settleMs,
            int settleFrames,
            double[] finalFrameMs,
            boolean exactIsOneShot,
            int bricksResident,
            int atlasSlots,
            BrickCache.Statistics cache,
            long heapPeakBytes,
            long gpuBytes,
            long httpRequests,
            long httpBytes) {

        /** {@return the interactive frames per second over the whole orbit} */
        double orbitFps() {
            double ms = 0;
            for (double f : orbitFrameMs) ms += f;
            return orbitFrameMs.length * 1000 / ms;
        }
    }

    private final StoreServer server;
    private final ValueRange givenRange;
    private final LargeStore budgets;
    private final RenderSettings view;

    /**
     * @param server the store's server
     * @param givenRange the normalization, or null for the store's omero window
     * @param budgets the host and GPU budgets
     * @param view the view's full settings (size, TF); the camera comes from the orbit
     */
    StreamedViewing(StoreServer server, ValueRange givenRange, LargeStore budgets, RenderSettings view) {
        this.server = server;
        this.givenRange = givenRange;
        this.budgets = budgets;
        this.view = view;
    }

    /** Opens the store, shows it, orbits along {@code orbit} and rests at its last camera; GL thread. */
    Result run(GL3ES3 gl, Orbit orbit) throws Exception {
        long requests0 = server.requests(), bytes0 = server.bytesServed();
        try (HeapPeak heap = new HeapPeak()) {
            long t0 = System.nanoTime();
            OutOfCoreStore store = OutOfCoreStore.open(
                    new HttpStore(server.uri(), HttpStore.Limits.defaults()),
                    givenRange,
                    budgets.hostBudgetBytes(),
                    budgets.gpuBudgetBytes());
            BrickedVolume bricks = store.bricks();
            double openMs = (System.nanoTime() - t0) / 1e6;
            try (CachedBrickFeed feed = store.feed(bricks)) {
                VolumeRenderer renderer = null;
                Upsampler upsampler = null;
                try {
                    bricks.stream(gl, feed, OutOfCoreStore.FRAME_BYTES, 0);
                    double coarsestMs = (System.nanoTime() - t0) / 1e6 - openMs;
                    renderer = new VolumeRenderer(gl, bricks);
                    upsampler = new Upsampler(gl, renderer.target());
                    FrameBudget budget = new FrameBudget(FrameBudget.DEFAULT_MS);
                    RenderSettings first = at(orbit, 0);
                    interactiveFrame(gl, renderer, upsampler, budget, first, false);
                    double firstImageMs = (System.nanoTime() - t0) / 1e6;
                    finalFrame(gl, renderer, bricks, budget, first);
                    double firstFinalMs = (System.nanoTime() - t0) / 1e6;

                    int frames = orbit.size();
                    double[] orbitMs = new double[frames], steps = new double[frames];
                    int[] sides = new int[frames];
                    for (int k = 0; k < frames; k++) {
                        long f0 = System.nanoTime();
                        // the first after a final frame, as in the view
                        RenderSettings cheap = interactiveFrame(gl, renderer, upsampler, budget, at(orbit, k), k == 0);
                        orbitMs[k] = (System.nanoTime() - f0) / 1e6;
                        sides[k] = cheap.width();
                        steps[k] = cheap.step();
                    }

                    RenderSettings rest = at(orbit, frames - 1);
                    long r0 = System.nanoTime();
                    List<Double> finals = new ArrayList<>();
                    Frame exact;
                    do {
                        long f0 = System.nanoTime();
                        exact = finalFrame(gl, renderer, bricks, budget, rest);
                        finals.add((System.nanoTime() - f0) / 1e6);
                        if (!exact.complete() && System.nanoTime() - r0 > SETTLE_TIMEOUT_NS) {
                            throw new IllegalStateException(store.location() + " did not settle: "
                                    + bricks.pending() + " bricks still missing after " + finals.size()
                                    + " final frames and " + SETTLE_TIMEOUT_NS / 1_000_000_000L + " s");
                        }
                    } while (!exact.complete());
                    double settleMs = (System.nanoTime() - r0) / 1e6;
                    renderer.render(gl, rest);
                    boolean oneShot = ImageDifference.of(exact.image(), renderer.image(gl))
                                    .max()
                            == 0;
                    return new Result(
                            openMs,
                            coarsestMs,
                            firstImageMs,
                            firstFinalMs,
                            orbitMs,
                            sides,
                            steps,
                            settleMs,
                            finals.size(),
                            finals.stream().mapToDouble(Double::doubleValue).toArray(),
                            oneShot,
                            bricks.residentCount(),
                            bricks.slots(),
                            feed.statistics(),
                            heap.bytes(),
                            bricks.byteSize(),
                            server.requests() - requests0,
                            server.bytesServed() - bytes0);
                } finally {
                    if (upsampler != null) upsampler.dispose(gl);
                    if (renderer != null) renderer.dispose(gl);
                    bricks.dispose(gl);
                }
            }
        }
    }

    private RenderSettings at(Orbit orbit, int k) {
        return view.toBuilder().camera(orbit.camera(k)).build();
    }

    /**
     * The view's interactive frame of {@code full}: the cheaper settings {@code budget} gives ({@link
     * FrameBudget#firstInteractive} when {@code afterFinal}), rendered, upsampled to the view's size and read back, its
     * time into {@code budget}. {@return the settings rendered}
     */
    private static RenderSettings interactiveFrame(
            GL3ES3 gl,
            VolumeRenderer renderer,
            Upsampler upsampler,
            FrameBudget budget,
            RenderSettings full,
            boolean afterFinal) {
        RenderSettings cheap = afterFinal ? budget.firstInteractive(full) : budget.interactive(full);
        long t0 = System.nanoTime();
        renderer.render(gl, cheap);
        upsampler.image(gl, full.width(), full.height());
        budget.measured(cheap, (System.nanoTime() - t0) / 1e6);
        return cheap;
    }

    /** A final frame: its image, and whether it had every brick it needed from its first band on. */
    private record Frame(BufferedImage image, boolean complete) {}

    /**
     * The view's final frame of {@code s}: bands of {@link FrameBudget#tileRows} rows from the top, each waited for,
     * their time into {@code budget}. Bricks arrive before each band; the frame is exact when none was missing at
     * the first, since none is uploaded after that.
     */
    private static Frame finalFrame(
            GL3ES3 gl, VolumeRenderer renderer, BrickedVolume bricks, FrameBudget budget, RenderSettings s) {
        int rows = budget.tileRows(s);
        boolean[] complete = {false};
        long t0 = System.nanoTime();
        RowBands.render(gl, renderer, s, rows, done -> {
            if (done <= rows) complete[0] = bricks.pending() == 0; // after the first band
            return true;
        });
        budget.measuredBands(s, s.height(), (System.nanoTime() - t0) / 1e6);
        return new Frame(renderer.image(gl), complete[0]);
    }
}
