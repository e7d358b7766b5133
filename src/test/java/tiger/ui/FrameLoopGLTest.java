package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.math.Camera;
import tiger.math.Mat4;
import tiger.render.HeadlessRenderer;
import tiger.render.ImageDifference;
import tiger.render.RenderSettings;
import tiger.render.Shading;
import tiger.render.TestTransferFunctions;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * The render loop's final frames in bands, with a listener on its own thread (no Swing): a newer request abandons
 * the final frame in flight between two bands, and that frame is never shown, as exact or otherwise; the last
 * request of a drag that waited long for the frame in flight (the input has rested) goes to its final frame at once,
 * without an interactive frame of its own. Frames are compared with {@link HeadlessRenderer}'s one-shot image of the
 * same settings, exactly: the same renderer code on the same driver and route.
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
            double ms = l.warmUp(SLOW);
            assumeTrue(ms > 200, "a final frame of " + ms + " ms is too quick to interrupt reliably");
            // a new seed makes new requests of the same cost (no jitter: the same picture), and no interaction
            RenderSettings abandoned = SLOW.toBuilder().seed(2).build(),
                    newer = SLOW.toBuilder().seed(3).build();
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
            CountDownLatch posted = new CountDownLatch(1);
            // the drag's first frame waits until the drag is over and 100 ms more: the last request waits for it
            l.onShown = f -> {
                try {
                    posted.await(60, TimeUnit.SECONDS);
                    Thread.sleep(100);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            };
            RenderSettings last = null;
            for (int i = 1; i <= 5; i++) { // 10 ms apart: the input's interval
                last = SLOW.toBuilder()
                        .camera(Camera.defaults().withOrbit(2 * i, i, 2.5))
                        .build();
                l.post(last);
                Thread.sleep(10);
            }
            posted.countDown();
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
}
