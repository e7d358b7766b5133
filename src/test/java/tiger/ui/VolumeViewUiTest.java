package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.jogamp.opengl.GL3ES3;
import java.awt.Dimension;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.examples.ColourCubeMesh;
import tiger.math.Camera;
import tiger.math.Vec3;
import tiger.render.GeometryFrame;
import tiger.render.GeometryPainter;
import tiger.render.GradientSource;
import tiger.render.HeadlessRenderer;
import tiger.render.ImageDifference;
import tiger.render.RenderSettings;
import tiger.render.Shading;
import tiger.render.TestTransferFunctions;
import tiger.volume.SyntheticVolumes;
import tiger.volume.Volume;

/**
 * The volume view's threading, errors and volume swap, under Xvfb: frames render on the view's own thread while the EDT
 * stays responsive, the host's meshes are painted there too, a failing frame reaches the error listener and the screen,
 * and a new volume renders in the same view. Pictures are compared with {@link HeadlessRenderer}'s one-shot image of
 * the same settings, exactly: the same renderer code on the same driver and route.
 */
@Tag("ui")
class VolumeViewUiTest {
    private static final int SIZE = 320;

    /** A view alone in a window of its own, with a watcher on its frames. */
    private static final class ViewWindow implements AutoCloseable {
        final JFrame frame;
        final VolumeView view;
        final FrameWatcher watcher;

        ViewWindow(Volume volume, RenderSettings settings) throws Exception {
            UiTests.assumeDisplay();
            view = FrameWatcher.onEdt(() -> new VolumeView(volume, settings));
            watcher = FrameWatcher.on(view);
            frame = FrameWatcher.onEdt(() -> {
                JFrame f = new JFrame("view");
                view.setPreferredSize(new Dimension(SIZE, SIZE));
                f.add(view);
                f.pack();
                f.setVisible(true);
                return f;
            });
        }

        void edt(Runnable r) throws Exception {
            SwingUtilities.invokeAndWait(r);
        }

        @Override
        public void close() throws Exception {
            edt(frame::dispose);
        }
    }

    private static RenderSettings ramp() {
        return RenderSettings.builder(1, 1)
                .transferFunction1D(TestTransferFunctions.ramp1D())
                .build();
    }

    /**
     * The host's meshes: {@link VolumeView#setGeometry} paints them on the render thread, never the EDT, into a frame
     * that shows them, and {@link VolumeView#geometryChanged} paints them again in a new frame.
     */
    @Test
    void theHostsMeshesArePaintedOnTheRenderThread() throws Exception {
        ColourCubeMesh cube = new ColourCubeMesh(new Vec3(0.05, 0, 0.1), new Vec3(0.2, 0.15, 0.1));
        List<Boolean> onEdt = new CopyOnWriteArrayList<>();
        GeometryPainter painter = new GeometryPainter() {
            @Override
            public void paint(GL3ES3 gl, GeometryFrame frame) {
                onEdt.add(SwingUtilities.isEventDispatchThread());
                cube.paint(gl, frame);
            }

            @Override
            public void dispose(GL3ES3 gl) {
                cube.dispose(gl);
            }
        };
        try (ViewWindow w = new ViewWindow(SyntheticVolumes.marschnerLobb(), ramp())) {
            w.edt(() -> w.view.setProgressive(false));
            ViewFrame plain = w.watcher.awaitFinal();
            w.edt(() -> w.view.setGeometry(painter));
            ViewFrame cut = w.watcher.await(f -> f != plain, "a frame with the cube");
            assertTrue(ImageDifference.of(plain.image(), cut.image()).max() > 20, "the cube shows");
            int paints = onEdt.size();
            w.edt(w.view::geometryChanged);
            w.watcher.await(f -> f != cut, "a frame after the meshes changed");
            assertTrue(onEdt.size() > paints, "painted again: " + onEdt.size() + " paints");
            assertTrue(!onEdt.contains(true), "never painted on the EDT");
        }
    }

    @Test
    void framesRenderOffTheEventThread() throws Exception {
        // shaded at a fine step: a frame of this small volume takes hundreds of milliseconds on llvmpipe
        RenderSettings slow =
                ramp().toBuilder().step(0.2).shading(Shading.DEFAULT).build();
        try (ViewWindow w = new ViewWindow(SyntheticVolumes.marschnerLobb(), slow)) {
            w.edt(() -> w.view.setProgressive(false));
            w.watcher.awaitFinal();
            int before = w.watcher.frames.size(); // the first frame also compiled shaders and uploaded the volume
            try (EdtProbe probe = new EdtProbe()) {
                for (int i = 1; i <= 4; i++) {
                    Camera c = Camera.defaults().withOrbit(20 * i, 10, 2.5);
                    w.edt(() -> w.view.setCamera(c));
                    w.watcher.awaitFinal();
                }
                probe.close();
                double slowest = w.watcher.frames.subList(before, w.watcher.frames.size()).stream()
                        .mapToDouble(ViewFrame::milliseconds)
                        .max()
                        .orElseThrow();
                // the EDT waited for no frame: its longest stall is a fraction of one frame (scheduling on 2 shared
                // cores, which llvmpipe's threads keep busy, accounts for tens of milliseconds)
                assertTrue(slowest > 150, "frames slow enough to show a blocked EDT: " + slowest + " ms");
                assertTrue(
                        probe.maxStallMs() < slowest / 3,
                        "EDT stall " + probe.maxStallMs() + " ms, slowest frame " + slowest + " ms");
                assertTrue(probe.probes() > 10, "the probe ran: " + probe.probes());
            }
        }
    }

    @Test
    void progressiveFramesSettleOnTheOneShotImage() throws Exception {
        Volume volume = SyntheticVolumes.marschnerLobb();
        RenderSettings slow =
                ramp().toBuilder().step(0.2).shading(Shading.DEFAULT).build();
        try (ViewWindow w = new ViewWindow(volume, slow)) {
            w.watcher.awaitFinal();
            int before = w.watcher.frames.size();
            for (int i = 1;
                    i <= 12;
                    i++) { // a drag: the first changes start cheap frames, later ones replace each other
                Camera c = Camera.defaults().withOrbit(3 * i, 2 * i, 2.5);
                w.edt(() -> w.view.setCamera(c));
            }
            ViewFrame settled = w.watcher.awaitFinal();
            List<ViewFrame> shown = w.watcher.frames.subList(before, w.watcher.frames.size());
            assertTrue(
                    shown.stream().anyMatch(f -> f.stage() == FrameStage.INTERACTIVE && f.pixelFraction() < 1),
                    "cheaper frames while the camera moves: "
                            + shown.stream().map(ViewFrame::describe).toList());
            for (ViewFrame f : shown) {
                assertEquals(
                        f.settings().toBuilder()
                                .size(f.rendered().width(), f.rendered().height())
                                .step(f.rendered().step())
                                .build(),
                        f.rendered(),
                        "a cheaper frame differs from its settings in size and step only");
            }
            try (HeadlessRenderer oneShot = HeadlessRenderer.open(volume)) {
                assertEquals(
                        0,
                        ImageDifference.of(oneShot.image(settled.settings()), settled.image())
                                .max(),
                        "the settled frame is the one-shot render of its settings");
            }
        }
    }

    @Test
    void anErrorReachesTheListenerAndTheView() throws Exception {
        try (ViewWindow w = new ViewWindow(SyntheticVolumes.marschnerLobb(17), ramp())) {
            w.watcher.awaitFinal();
            // precomputed gradients that were never given: the frame fails on the render thread
            RenderSettings bad = ramp().toBuilder()
                    .transferFunction2D(TestTransferFunctions.boundaries2D())
                    .gradientSource(GradientSource.PRECOMPUTED)
                    .build();
            w.edt(() -> w.view.setSettings(bad));
            Throwable error = w.watcher.awaitError();
            assertTrue(error.getMessage().contains("precomputed gradients"), error.getMessage());
            assertEquals(
                    error.getMessage(),
                    FrameWatcher.onEdt(() -> w.view.framePanel().error()),
                    "the view shows the message");
            // the same failure again is not reported again, and a good frame clears the message
            w.edt(() -> w.view.setCamera(Camera.defaults().withOrbit(30, 0, 2.5)));
            w.edt(() -> w.view.setSettings(
                    ramp().toBuilder().camera(w.view.camera()).build()));
            w.watcher.awaitFinal();
            assertEquals(1, w.watcher.errors.size(), "errors reported: " + w.watcher.errors);
            assertEquals(null, FrameWatcher.onEdt(() -> w.view.framePanel().error()), "the message is gone");
        }
    }

    @Test
    void aNewVolumeRendersInTheSameView() throws Exception {
        Volume first = SyntheticVolumes.marschnerLobb(17), second = SyntheticVolumes.sphere(24, 0.4);
        try (ViewWindow w = new ViewWindow(first, ramp())) {
            w.watcher.awaitFinal();
            w.edt(() -> w.view.setVolume(second));
            ViewFrame f = w.watcher.awaitFinal();
            assertEquals(second, f.volume());
            try (HeadlessRenderer oneShot = HeadlessRenderer.open(second)) {
                assertEquals(
                        0,
                        ImageDifference.of(oneShot.image(f.settings()), f.image())
                                .max(),
                        "the view shows the new volume as the one-shot render does");
            }
            assertNotNull(f.image());
        }
    }
}
