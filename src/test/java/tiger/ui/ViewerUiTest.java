package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Component;
import java.awt.image.BufferedImage;
import java.io.File;
import javax.imageio.ImageIO;
import javax.swing.AbstractButton;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.render.CompositingMode;
import tiger.render.HeadlessRenderer;
import tiger.render.ImageDifference;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.SyntheticVolumes;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * The viewer as a person uses it, under Xvfb: it opens a volume and shows it, a scheme switch changes the picture,
 * and so does a TF edit; a control toggled and toggled back shows the first picture again, bit for bit (the
 * renderer switches between cached shader variants that share one target, docs/rendering.md section 9: never a
 * stale frame). With {@code -Dtiger.screenshots=DIR} it also saves the window for the README.
 */
@Tag("ui")
class ViewerUiTest {
    /** A viewer window with a watcher on its view's frames. */
    private static final class Viewer implements AutoCloseable {
        final ViewerFrame frame;
        final FrameWatcher watcher;

        Viewer() throws Exception {
            UiTests.assumeDisplay();
            frame = FrameWatcher.onEdt(() -> new ViewerFrame(
                    SyntheticVolumes.marschnerLobb(), "Marschner-Lobb", TransferFunctionPresets.middleBand()));
            watcher = FrameWatcher.on(frame.volumeView());
            SwingUtilities.invokeAndWait(() -> {
                frame.setSize(1000, 560);
                frame.setVisible(true);
            });
        }

        /** Does {@code change} on the EDT and returns the final frame of the settings it leads to. */
        BufferedImage after(Runnable change) throws Exception {
            SwingUtilities.invokeAndWait(change);
            return watcher.awaitFinal().image();
        }

        <T extends Component> T named(Class<T> type, String name) throws Exception {
            return FrameWatcher.onEdt(() -> type.cast(UiTests.findNamed(frame.getContentPane(), name)));
        }

        @Override
        public void close() throws Exception {
            SwingUtilities.invokeAndWait(frame::dispose);
        }
    }

    /**
     * A volume with a suggested window (DICOM's Window Center/Width) opens normalized by it: the frame's value range
     * is the window and its picture the one-shot render's of those settings exactly (same code and driver), unlike
     * the render by the volume's own range; a volume without one, opened next, goes back to its own range.
     */
    @Test
    void theFilesWindowIsTheInitialValueRange() throws Exception {
        UiTests.assumeDisplay();
        Volume plain = SyntheticVolumes.marschnerLobb(17);
        double span = plain.max() - plain.min();
        ValueRange window = new ValueRange(plain.min() + 0.25 * span, plain.min() + 0.75 * span);
        Volume windowed = plain.withWindow(window);
        ViewerFrame frame =
                FrameWatcher.onEdt(() -> new ViewerFrame(windowed, "windowed", TransferFunctionPresets.middleBand()));
        FrameWatcher watcher = FrameWatcher.on(frame.volumeView());
        try {
            SwingUtilities.invokeAndWait(() -> {
                frame.setSize(700, 400);
                frame.setVisible(true);
            });
            ViewFrame shown = watcher.awaitFinal();
            assertEquals(window, shown.settings().valueRange());
            try (HeadlessRenderer oneShot = HeadlessRenderer.open(windowed)) {
                assertEquals(
                        0,
                        ImageDifference.of(oneShot.image(shown.settings()), shown.image())
                                .max());
                BufferedImage ownRange = oneShot.image(
                        shown.settings().toBuilder().valueRange(null).build());
                assertTrue(differ(ownRange, shown.image()), "the window changes the picture");
            }
            SwingUtilities.invokeAndWait(() -> frame.showVolume(plain, "plain"));
            ViewFrame next = watcher.awaitFinal();
            assertEquals(plain, next.volume());
            assertEquals(null, next.settings().valueRange(), "its own range, as before");
        } finally {
            SwingUtilities.invokeAndWait(frame::dispose);
        }
    }

    @Test
    void schemeAndTfChangesShowAtOnce() throws Exception {
        try (Viewer v = new Viewer()) {
            BufferedImage composite = v.after(() -> {});
            assertTrue(nonBlank(composite), "the volume shows");
            BufferedImage mip = v.after(() -> v.frame.modeChooser().setSelectedItem(CompositingMode.MIP));
            assertTrue(differ(composite, mip), "switching to MIP changes the picture");
            v.after(() -> v.frame.modeChooser().setSelectedItem(CompositingMode.FRONT_TO_BACK));
            BufferedImage edited =
                    v.after(() -> v.frame.editor().getModel().setValue(TransferFunctionPresets.highBand()));
            assertTrue(differ(composite, edited), "a TF edit changes the picture");
            String dir = System.getProperty("tiger.screenshots");
            if (dir != null) {
                // the README's picture: the bundled engine CT with the industrial-CT preset
                tiger.volume.Volume engine = tiger.volume.io.Volumes.read(
                        java.nio.file.Path.of("datasets/engine/engine_256x256x128_uint8.raw.gz"),
                        tiger.volume.io.ReadOptions.builder()
                                .raw(
                                        256,
                                        256,
                                        128,
                                        tiger.volume.VoxelType.UINT8,
                                        java.nio.ByteOrder.LITTLE_ENDIAN,
                                        1,
                                        1,
                                        1)
                                .build());
                v.after(() -> {
                    v.frame.showVolume(engine, "engine (bundled)");
                    v.frame.editor().getModel().setValue(TransferFunctionPresets.industrialCt());
                    v.frame.volumeView().setCamera(tiger.math.Camera.defaults().withOrbit(40, 25, 2.3));
                });
                SwingUtilities.invokeAndWait(() -> v.frame
                        .getRootPane()
                        .paintImmediately(v.frame.getRootPane().getBounds()));
                BufferedImage window = new java.awt.Robot().createScreenCapture(v.frame.getBounds());
                ImageIO.write(window, "png", new File(dir, "viewer.png"));
            }
        }
    }

    @Test
    void aControlToggledAndBackShowsTheFirstPictureAgain() throws Exception {
        try (Viewer v = new Viewer()) {
            BufferedImage first = v.after(() -> {});
            for (String name : new String[] {"shading", "jitter", "skipping"}) {
                AbstractButton box = v.named(AbstractButton.class, name);
                BufferedImage toggled = v.after(box::doClick);
                BufferedImage back = v.after(box::doClick);
                assertEquals(
                        0,
                        ImageDifference.of(first, back).max(),
                        name + " on, off and on again: " + ImageDifference.of(first, back));
                // empty-space skipping is exact, so only the shader variant changes; the others change the picture
                if (!name.equals("skipping"))
                    assertNotEquals(0, ImageDifference.of(first, toggled).max(), name + " changes the picture");
            }
            for (CompositingMode m : CompositingMode.values()) {
                if (m == CompositingMode.FRONT_TO_BACK) continue;
                v.after(() -> v.frame.modeChooser().setSelectedItem(m));
                BufferedImage back =
                        v.after(() -> v.frame.modeChooser().setSelectedItem(CompositingMode.FRONT_TO_BACK));
                assertEquals(0, ImageDifference.of(first, back).max(), "front-to-back, " + m + ", front-to-back");
            }
            v.after(() -> v.frame.editor().getModel().setValue(TransferFunctionPresets.highBand()));
            BufferedImage back =
                    v.after(() -> v.frame.editor().getModel().setValue(TransferFunctionPresets.middleBand()));
            assertEquals(0, ImageDifference.of(first, back).max(), "a TF, another, and the first again");
        }
    }

    /**
     * Dragging a crop slider is an interaction (issue 12): while it moves the view shows cheaper frames of the new
     * cut, and once it rests the frame is the one-shot render of its settings, bit for bit (same code and driver).
     */
    @Test
    void aCropDragIsRefinedProgressively() throws Exception {
        try (Viewer v = new Viewer()) {
            // a budget no frame holds, so that the drag's frames are cheaper on any machine, a fast GPU's too
            v.after(() -> v.frame.volumeView().setFrameBudget(1e-3));
            int before = v.watcher.frames.size();
            FloatSlider z0 = v.named(FloatSlider.class, "cropZ0");
            for (int i = 1; i <= 12; i++) {
                double at = 0.03 * i;
                SwingUtilities.invokeAndWait(() -> z0.setValue(at));
            }
            ViewFrame settled = v.watcher.awaitFinal();
            assertEquals(0.36, settled.settings().clipping().cropMin().z(), 1e-12);
            java.util.List<ViewFrame> shown = v.watcher.frames.subList(before, v.watcher.frames.size());
            assertTrue(
                    shown.stream().anyMatch(f -> f.stage() == FrameStage.INTERACTIVE && f.pixelFraction() < 1),
                    "cheaper frames while the crop moves: "
                            + shown.stream().map(ViewFrame::describe).toList());
            for (ViewFrame f : shown)
                assertEquals(f.settings().clipping(), f.rendered().clipping(), "a cheaper frame shows the same cut");
            try (HeadlessRenderer oneShot = HeadlessRenderer.open(settled.volume())) {
                assertEquals(
                        0,
                        ImageDifference.of(oneShot.image(settled.settings()), settled.image())
                                .max(),
                        "the settled frame is the one-shot render of its settings");
            }
        }
    }

    /**
     * The iso scheme's surfaces are thumbs over the histogram: a thumb dragged 30 pixels to the right through the
     * event queue, as a hand's would arrive, moves the rendered iso-value by 30 pixels' worth of the slider's value
     * range (to 1e-12: the same arithmetic), and the picture with it; Add and Remove change how many surfaces render.
     */
    @Test
    void anIsoThumbDraggedMovesTheRenderedSurface() throws Exception {
        try (Viewer v = new Viewer()) {
            BufferedImage before = v.after(() -> v.frame.modeChooser().setSelectedItem(CompositingMode.ISO));
            ViewFrame start = v.watcher.awaitFinal();
            assertEquals(0.5, start.settings().isoSurfaces().get(0).value(), 1e-12);
            IsoValueSlider slider =
                    FrameWatcher.onEdt(() -> v.frame.isoSurfaces().slider());
            assertTrue(FrameWatcher.onEdt(slider::isShowing), "the iso scheme shows its surfaces");
            java.awt.Point from = FrameWatcher.onEdt(() -> slider.thumbPoint(0));
            int travel = FrameWatcher.onEdt(() -> slider.getWidth() - 14); // the slider's insets, 7 pixels each side
            InputScript.drag(slider, from, 3, 0, 10, 60);
            ViewFrame moved = v.watcher.awaitFinal();
            double expected = (from.x + 30 - 7) / (double) travel;
            assertEquals(expected, moved.settings().isoSurfaces().get(0).value(), 1e-12);
            assertTrue(differ(before, moved.image()), "the surface moved in the picture");
            javax.swing.JButton isoAdd = v.named(javax.swing.JButton.class, "isoAdd");
            SwingUtilities.invokeAndWait(isoAdd::doClick);
            assertEquals(2, v.watcher.awaitFinal().settings().isoSurfaces().size(), "a second surface");
            javax.swing.JButton isoRemove = v.named(javax.swing.JButton.class, "isoRemove");
            SwingUtilities.invokeAndWait(isoRemove::doClick);
            assertEquals(1, v.watcher.awaitFinal().settings().isoSurfaces().size(), "and removed again");
        }
    }

    private static boolean nonBlank(BufferedImage img) {
        for (int y = 0; y < img.getHeight(); y += 3) {
            for (int x = 0; x < img.getWidth(); x += 3) {
                if ((img.getRGB(x, y) & 0xFFFFFF) != 0) return true;
            }
        }
        return false;
    }

    private static boolean differ(BufferedImage a, BufferedImage b) {
        return ImageDifference.of(a, b).max() > 0;
    }
}
