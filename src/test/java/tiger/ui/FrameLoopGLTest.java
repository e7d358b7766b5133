package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.math.Camera;
import tiger.math.Mat4;
import tiger.render.FootprintLevels;
import tiger.render.HeadlessRenderer;
import tiger.render.ImageDifference;
import tiger.render.ImageEvidence;
import tiger.render.OutOfCoreStore;
import tiger.render.RenderSettings;
import tiger.render.Shading;
import tiger.render.TestTransferFunctions;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * The render loop's final frames in bands, with a listener on its own thread (no Swing): a newer request abandons
 * the final frame in flight between two bands, and that frame is never shown, as exact or otherwise; the last
 * request of a drag that waited long for the frame in flight (the input has rested) goes to its final frame at once,
 * without an interactive frame of its own; a drag's first frame after a final one is the budget's first interactive
 * frame. Frames are compared with {@link HeadlessRenderer}'s one-shot image of the
 * same settings, exactly: the same renderer code on the same driver and route. A streamed store refines until no
 * brick is pending, and its final frame is the headless streamed render's.
 */
@Tag("gl")
class FrameLoopGLTest {
    private static final Volume VOLUME = SyntheticVolumes.marschnerLobb();
    /** Slow on llvmpipe (hundreds of milliseconds), so that a request can come while its bands render. */
    private static final RenderSettings SLOW = RenderSettings.builder(256, 256)
            .transferFunction1D(TestTransferFunctions.ramp1D())
            .step(0.1)
            .shading(Shading.DEFAULT)
            .build();

    /** A loop whose frames go into a queue; {@code onShown} runs on the loop's thread before it goes on. */
    private static final class Loop implements AutoCloseable {
        final BlockingQueue<ViewFrame> frames = new LinkedBlockingQueue<>();
        final List<Throwable> errors = new ArrayList<>();
        volatile java.util.function.Consumer<ViewFrame> onShown = f -> {};
        final FrameLoop loop = new FrameLoop(
                new FrameLoop.Listener() {
                    @Override
                    public void shown(ViewFrame frame) {
                        onShown.accept(frame);
                        frames.add(frame);
                    }

                    @Override
                    public void failed(Throwable error) {
                        errors.add(error);
                    }
                },
                true,
                FrameBudget.DEFAULT_MS);

        void post(RenderSettings s) {
            loop.post(new FrameRequest(VOLUME, null, null, Mat4.identity(), s, null, 0));
        }

        /**
         * Holds the frames shown until a drag of five requests 10 ms apart (the input's interval) is posted, and
         * {@code thenMs} more, sleeping after the last request too when {@code sleepAfterLast}; {@return the last
         * request's settings}
         */
        RenderSettings dragWhileTheFirstFrameWaits(long thenMs, boolean sleepAfterLast) throws InterruptedException {
            CountDownLatch released = new CountDownLatch(1);
            onShown = f -> {
                try {
                    released.await(60, TimeUnit.SECONDS);
                    Thread.sleep(thenMs);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            };
            RenderSettings last = null;
            for (int i = 1; i <= 5; i++) {
                last = SLOW.toBuilder()
                        .camera(Camera.defaults().withOrbit(2 * i, i, 2.5))
                        .build();
                post(last);
                if (i < 5 || sleepAfterLast) Thread.sleep(10);
            }
            released.countDown();
            return last;
        }

        ViewFrame next() throws InterruptedException {
            ViewFrame f = frames.poll(120, TimeUnit.SECONDS);
            assertTrue(f != null, "a frame within 2 minutes; errors: " + errors);
            return f;
        }

        /** Renders {@code s} to its final frame and sets the budget to a tenth of that frame's time. */
        double warmUp(RenderSettings s) throws InterruptedException {
            post(s);
            ViewFrame f = next();
            assertEquals(FrameStage.FINAL, f.stage());
            loop.setBudget(f.milliseconds() / 10);
            return f.milliseconds();
        }

        @Override
        public void close() {
            loop.close();
        }
    }

    @Test
    void aNewerRequestAbandonsTheFinalFrameInFlightUnseen() throws Exception {
        try (Loop l = new Loop()) {
            // half SLOW's step: SLOW's final frame took 192 ms on desktop GL here once, too quick to interrupt
            RenderSettings slower = SLOW.toBuilder().step(0.05).build();
            double ms = l.warmUp(slower);
            assumeTrue(ms > 200, "a final frame of " + ms + " ms is too quick to interrupt reliably");
            // a new seed makes new requests of the same cost (no jitter: the same picture), and no interaction
            RenderSettings abandoned = slower.toBuilder().seed(2).build(),
                    newer = slower.toBuilder().seed(3).build();
            l.post(abandoned);
            Thread.sleep((long) (ms / 4)); // into its bands of a tenth of the frame each
            l.post(newer);
            ViewFrame f = l.next();
            assertEquals(newer, f.settings(), "the next frame shown is the newer request's");
            assertEquals(FrameStage.FINAL, f.stage());
            assertTrue(l.frames.isEmpty(), "and nothing else: " + l.frames);
            try (HeadlessRenderer oneShot = HeadlessRenderer.open(VOLUME)) {
                assertEquals(
                        0, ImageDifference.of(oneShot.image(newer), f.image()).max(), "the one-shot render");
            }
        }
    }

    @Test
    void aRestedDragGoesToItsFinalFrameAtOnce() throws Exception {
        try (Loop l = new Loop()) {
            l.warmUp(SLOW);
            // the drag's first frame waits until the drag is over and 100 ms more: the last request waits for it
            RenderSettings last = l.dragWhileTheFirstFrameWaits(100, true);
            ViewFrame first = l.next(), settled = l.next();
            assertEquals(FrameStage.INTERACTIVE, first.stage(), "the drag's first frame is cheap");
            assertTrue(first.pixelFraction() < 1, first.describe());
            assertEquals(last, settled.settings(), "then the last request");
            assertEquals(FrameStage.FINAL, settled.stage(), "rested: its final frame, no interactive one first");
            try (HeadlessRenderer oneShot = HeadlessRenderer.open(VOLUME)) {
                assertEquals(
                        0,
                        ImageDifference.of(oneShot.image(last), settled.image()).max(),
                        "the one-shot render");
            }
        }
    }

    /**
     * The last request of a drag that came just as the frame in flight ended (it had not rested yet) waits out its
     * quiet time instead of showing an interactive frame of its own: nothing newer comes, so its final frame is next.
     */
    @Test
    void aDragsLastRequestWaitsOutItsQuietTimeAndGoesToItsFinalFrame() throws Exception {
        try (Loop l = new Loop()) {
            l.warmUp(SLOW);
            // the drag's first frame ends as its last request comes
            RenderSettings last = l.dragWhileTheFirstFrameWaits(0, false);
            ViewFrame first = l.next(), settled = l.next();
            assertEquals(FrameStage.INTERACTIVE, first.stage(), "the drag's first frame is cheap");
            assertEquals(last, settled.settings(), "then the last request");
            assertEquals(FrameStage.FINAL, settled.stage(), "its final frame, no interactive one first");
        }
    }

    /**
     * A drag's first frame after a final one has the settings of {@link FrameBudget#firstInteractive}, predicted from
     * that final frame's time: the loop's own budget, replayed here from the frame it showed.
     */
    @Test
    void aDragsFirstFrameAfterAFinalOneHasAShareOfTheBudget() throws Exception {
        try (Loop l = new Loop()) {
            l.post(SLOW);
            ViewFrame rest = l.next();
            assertEquals(FrameStage.FINAL, rest.stage());
            RenderSettings moved = SLOW.toBuilder()
                    .camera(Camera.defaults().withOrbit(5, 2, 2.5))
                    .build();
            l.post(moved);
            ViewFrame first = l.next();
            assertEquals(FrameStage.INTERACTIVE, first.stage(), first.describe());
            FrameBudget replayed = new FrameBudget(FrameBudget.DEFAULT_MS);
            replayed.measured(SLOW, rest.milliseconds());
            assertEquals(replayed.firstInteractive(moved), first.rendered(), first.describe());
        }
    }

    /**
     * A streamed store ({@link StreamedEngine}, a host cache of 4 MiB: 16 of its 97 bricks) at 200×200, where the
     * footprint rule takes level 0 near the eye and level 1 at the back: the loop shows refining frames, each with
     * bricks pending, after a first cheap frame (a store just opened is shown as an interaction is), until one lacks
     * none, the final frame, within 90 s; that image equals {@link
     * HeadlessRenderer#stream} settled at the same bias within the bricked tolerance (RMSE 0.05/255, max 1/255: the
     * atlas slots differ with the order bricks arrived in, and with them the float32 rounding of the atlas's texture
     * coordinates, as in {@code OutOfCoreGLTest}), and differs from the level-0 image. A drag's interactive frame,
     * an eighth of the side, takes coarser levels. Closing the loop ends the two loader threads.
     */
    @Test
    void aStreamedStoreRefinesUntilNoBrickIsPendingAndStopsItsLoadersOnClose(@TempDir Path dir) throws Exception {
        StreamedEngine.awaitNoLoaders();
        OutOfCoreStore store = StreamedEngine.open(dir, 4 << 20);
        Volume coarsest = store.readCoarsestLevel();
        RenderSettings s = RenderSettings.builder(200, 200)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .build();
        int refining = 0;
        ViewFrame settled, moving;
        double seconds;
        try (Loop l = new Loop()) {
            long t0 = System.nanoTime();
            l.loop.post(new FrameRequest(coarsest, store, null, Mat4.identity(), s, null, 0));
            ViewFrame first = l.next();
            assertEquals(FrameStage.INTERACTIVE, first.stage(), "a store just opened shows a cheap frame first");
            assertTrue(first.rendered().width() < s.width(), first.describe());
            ViewFrame f = l.next();
            for (; f.stage() != FrameStage.FINAL; f = l.next(), refining++) {
                assertEquals(FrameStage.REFINING, f.stage(), "until it settles, the frames refine");
                assertTrue(f.streaming().pendingBricks() > 0, "a refining frame lacked bricks: " + f.streaming());
                assertTrue(
                        System.nanoTime() - t0 < 90e9,
                        "settled within 90 s: " + f.streaming().describe());
            }
            settled = f;
            seconds = (System.nanoTime() - t0) / 1e9;
            assertEquals(2, StreamedEngine.loaderThreads(), "the view's loaders run");
            l.loop.setBudget(1e-3); // no frame holds it: the drag's frame is the smallest
            RenderSettings turned =
                    s.toBuilder().camera(Camera.defaults().withOrbit(40, 20, 3)).build();
            l.loop.post(new FrameRequest(coarsest, store, null, Mat4.identity(), turned, null, 0));
            moving = l.next();
        }
        StreamedEngine.awaitNoLoaders();
        StreamState at = settled.streaming();
        System.out.println("streamed view settled after " + refining + " refining frames in " + seconds + " s: "
                + at.describe() + "; the drag's frame: " + moving.describe() + ", "
                + moving.streaming().describe());
        assertTrue(refining > 0, "the first frame had only the coarsest level");
        assertEquals(0, at.pendingBricks());
        assertEquals(StreamedEngine.PYRAMID_BRICKS, at.pyramidBricks());
        assertEquals(new FootprintLevels(0, 1), at.levels(), "level 0 at the front, 1 at the back");
        assertTrue(at.hostBytes() <= 4 << 20 && at.hostBudgetBytes() == 4 << 20, at.describe());
        ImageDifference d = ImageEvidence.assertMatchesReference(
                "streamed view against the headless stream",
                settled.image(),
                StreamedEngine.headless(store, s, StoreStream.BIAS),
                null);
        ImageDifference level0 =
                ImageDifference.of(settled.image(), StreamedEngine.headless(store, s, Double.NEGATIVE_INFINITY));
        System.out.println("against the headless stream at the same bias: " + d + "; at level 0 everywhere: " + level0);
        assertTrue(level0.rmse() > 0, "level 1 at the back is not the level-0 image");
        assertEquals(FrameStage.INTERACTIVE, moving.stage(), moving.describe());
        assertTrue(moving.streaming().levels().finest() > 0, "coarser while moving: " + moving.streaming());
    }
}
