package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Component;
import java.awt.image.BufferedImage;
import java.io.File;
import java.util.List;
import javax.imageio.ImageIO;
import javax.swing.AbstractButton;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.render.Classification;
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
     * A scripted toggle ({@link InputScript#setToggle}, as the large study's viewer drags turn shading off) clicks only
     * when the state differs, and a name the viewer lacks is refused.
     */
    @Test
    void aScriptedToggleClicksOnlyToChangeItsState() throws Exception {
        try (Viewer v = new Viewer()) {
            assertNotNull(v.watcher.awaitFinal().settings().shading(), "the viewer starts shaded");
            v.after(() -> InputScript.setToggle(v.frame, "shading", false));
            assertNull(v.watcher.awaitFinal().settings().shading(), "unshaded");
            SwingUtilities.invokeAndWait(() -> InputScript.setToggle(v.frame, "shading", false));
            AbstractButton box = v.named(AbstractButton.class, "shading");
            assertFalse(FrameWatcher.onEdt(box::isSelected), "still off");
            FrameWatcher.onEdt(() -> {
                assertThrows(IllegalStateException.class, () -> InputScript.setToggle(v.frame, "no such", true));
                return null;
            });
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

    /**
     * The classification chooser (issue 13). Shading is on when the viewer opens, so the chooser is disabled and says
     * why; with shading off, pre-integrated shows the one-shot render of its settings exactly (max 0/255, as the other
     * viewer tests: same code and driver), a picture unlike the midpoint rule's, and midpoint shows the first picture
     * again, bit for bit. Shading, jitter, a projection or a 2D TF turns it off with its reason and renders the
     * midpoint rule, never an error; back where it applies, the pick renders again.
     */
    @Test
    void theClassificationChooserPreIntegratesWhereItApplies() throws Exception {
        try (Viewer v = new Viewer()) {
            ClassificationChooser chooser = v.named(ClassificationChooser.class, "classification");
            BufferedImage shadedMidpoint = v.after(() -> {});
            assertDisabled(v, chooser, "Shading");
            AbstractButton shading = v.named(AbstractButton.class, "shading");
            BufferedImage midpoint = v.after(shading::doClick);
            assertTrue(FrameWatcher.onEdt(chooser::isEnabled), "unshaded front-to-back with a 1D TF");
            SwingUtilities.invokeAndWait(() -> chooser.setSelectedItem(Classification.PREINTEGRATED));
            ViewFrame pre = v.watcher.awaitFinal();
            assertEquals(Classification.PREINTEGRATED, pre.settings().classification());
            try (HeadlessRenderer oneShot = HeadlessRenderer.open(pre.volume())) {
                assertEquals(
                        0,
                        ImageDifference.of(oneShot.image(pre.settings()), pre.image())
                                .max(),
                        "the one-shot render of the pre-integrated settings");
            }
            assertTrue(differ(midpoint, pre.image()), "pre-integration changes the picture");
            BufferedImage back = v.after(() -> chooser.setSelectedItem(Classification.MIDPOINT));
            assertEquals(0, ImageDifference.of(midpoint, back).max(), "midpoint, pre-integrated, midpoint");
            v.after(() -> chooser.setSelectedItem(Classification.PREINTEGRATED));
            BufferedImage shaded = v.after(shading::doClick);
            assertDisabled(v, chooser, "Shading");
            assertEquals(0, ImageDifference.of(shadedMidpoint, shaded).max(), "shaded, the midpoint rule's picture");
            assertPick(v, pre.image(), v.after(shading::doClick));
            AbstractButton jitter = v.named(AbstractButton.class, "jitter");
            v.after(jitter::doClick);
            assertDisabled(v, chooser, "Jitter");
            assertPick(v, pre.image(), v.after(jitter::doClick));
            v.after(() -> v.frame.modeChooser().setSelectedItem(CompositingMode.MIP));
            assertDisabled(v, chooser, CompositingMode.MIP.label());
            assertPick(
                    v,
                    pre.image(),
                    v.after(() -> v.frame.modeChooser().setSelectedItem(CompositingMode.FRONT_TO_BACK)));
            v.after(() -> v.frame.editor().getModel().setValue(TransferFunctionPresets.gradientBoundaries()));
            assertDisabled(v, chooser, "gradient");
            assertPick(
                    v,
                    pre.image(),
                    v.after(() -> v.frame.editor().getModel().setValue(TransferFunctionPresets.middleBand())));
            assertEquals(List.of(), v.watcher.errors, "no frame refused");
        }
    }

    /** Back where pre-integration applies, the user's pick renders again: the first pre-integrated picture. */
    private static void assertPick(Viewer v, BufferedImage preIntegrated, BufferedImage shown) throws Exception {
        assertEquals(
                Classification.PREINTEGRATED, v.watcher.awaitFinal().settings().classification());
        assertEquals(0, ImageDifference.of(preIntegrated, shown).max(), "the pick renders again");
    }

    /** The chooser is disabled with a tooltip naming {@code reason}, and the frame on screen is the midpoint rule's. */
    private static void assertDisabled(Viewer v, ClassificationChooser chooser, String reason) throws Exception {
        assertFalse(FrameWatcher.onEdt(chooser::isEnabled), reason + " allows no pre-integration");
        String tip = FrameWatcher.onEdt(chooser::getToolTipText);
        assertTrue(tip.contains(reason), "the tooltip says why: " + tip);
        assertEquals(Classification.MIDPOINT, FrameWatcher.onEdt(chooser::getSelectedItem), "it shows what renders");
        assertEquals(Classification.MIDPOINT, v.watcher.awaitFinal().settings().classification());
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
