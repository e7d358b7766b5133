package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.Point;
import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.util.List;
import javax.swing.JComponent;
import javax.swing.JLayer;
import javax.swing.JTabbedPane;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.core.SwingGLView;
import tiger.math.Camera;
import tiger.math.Mat4;
import tiger.render.OrientationCube;
import tiger.render.OrientationLabels;
import tiger.render.SliceAxis;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.SyntheticVolumes;
import tiger.volume.TestVolumes;
import tiger.volume.ValueRange;
import tiger.volume.Volume;

/**
 * The viewer knows the patient, under Xvfb: the 3D view of a volume with an affine is labelled with the patient
 * directions of the camera of the frame shown and carries the orientation cube, the slice views name their planes
 * and edges, and without an affine nothing of it shows (the overlay paints the view's own pixels, exactly). The
 * slices are normalized by the volume's window.
 */
@Tag("ui")
class OrientationUiTest {
    /** avg152T1's affine: RAS, 2 mm voxels. */
    private static final Mat4 RAS = Mat4.ofRows(2, 0, 0, -90, 0, 2, 0, -126, 0, 0, 2, -72, 0, 0, 0, 1);

    private static ViewerFrame open(Volume v) throws Exception {
        ViewerFrame frame =
                FrameWatcher.onEdt(() -> new ViewerFrame(v, "oriented", TransferFunctionPresets.middleBand()));
        SwingUtilities.invokeAndWait(() -> {
            frame.setSize(900, 520);
            frame.setVisible(true);
        });
        return frame;
    }

    @Test
    void theViewsEdgesAndCubeFollowTheCamera() throws Exception {
        UiTests.assumeDisplay();
        ViewerFrame frame = open(SyntheticVolumes.marschnerLobb(17).withAffine(RAS));
        try {
            FrameWatcher watcher = FrameWatcher.on(frame.volumeView());
            ViewFrame first = watcher.awaitFinal();
            assertEquals(
                    OrientationLabels.ofView(first.settings().camera()),
                    FrameWatcher.onEdt(() -> frame.orientation().labels()));
            assertEquals(new OrientationLabels("R", "L", "S", "I"), turnedTo(frame, watcher, 0), "the anterior view");
            assertEquals(
                    List.of("A"),
                    FrameWatcher.onEdt(() -> frame.orientation().cube().stream()
                            .map(OrientationCube.Face::label)
                            .toList()));
            assertEquals(new OrientationLabels("L", "R", "S", "I"), turnedTo(frame, watcher, 180), "from the back");
            assertTrue(FrameWatcher.onEdt(() -> overlayPixels(frame)) > 0, "the labels and the cube are drawn");
            assertEquals("Z (axial)", FrameWatcher.onEdt(() -> frame.slices().axisLabel(SliceAxis.Z)));
            assertEquals("X (sagittal)", FrameWatcher.onEdt(() -> frame.slices().axisLabel(SliceAxis.X)));
            assertEquals(
                    new OrientationLabels("L", "R", "P", "A"),
                    FrameWatcher.onEdt(() -> frame.slices().orientation().labels()),
                    "the axial slice as stored: i to the right, j down");
        } finally {
            SwingUtilities.invokeAndWait(frame::dispose);
        }
    }

    /** The overlay's labels once the final frame of the camera at {@code azimuth}, elevation 0, is on screen. */
    private static OrientationLabels turnedTo(ViewerFrame frame, FrameWatcher watcher, double azimuth)
            throws Exception {
        SwingUtilities.invokeAndWait(
                () -> frame.volumeView().setCamera(Camera.defaults().withOrbit(azimuth, 0, 3)));
        watcher.awaitFinal();
        return FrameWatcher.onEdt(() -> frame.orientation().labels());
    }

    @Test
    void withoutAnAffineNothingChanges() throws Exception {
        UiTests.assumeDisplay();
        ViewerFrame frame = open(SyntheticVolumes.marschnerLobb(17));
        try {
            FrameWatcher.on(frame.volumeView()).awaitFinal();
            assertNull(FrameWatcher.onEdt(() -> frame.orientation().labels()));
            assertEquals(0, FrameWatcher.onEdt(() -> overlayPixels(frame)), "the overlay paints the view as it is");
            assertEquals("Z", FrameWatcher.onEdt(() -> frame.slices().axisLabel(SliceAxis.Z)), "the index axis only");
            assertNull(FrameWatcher.onEdt(() -> frame.slices().orientation().labels()));
        } finally {
            SwingUtilities.invokeAndWait(frame::dispose);
        }
    }

    /**
     * The slice view shows the value normalized by the file's window, as the 3D view does: an 8×8×3 volume of 60
     * (0 and 100 in two corners) in the window [40, 80] is grey 0.5 in the middle, 128 on screen, where its own range
     * would give 0.6, 153; ±1 for the driver's float-to-8-bit rounding.
     */
    @Test
    void theSlicesUseTheVolumesWindow() throws Exception {
        UiTests.assumeDisplay();
        float[] values = new float[8 * 8 * 3];
        java.util.Arrays.fill(values, 60);
        for (int z = 0; z < 3; z++) {
            values[64 * z] = 0;
            values[64 * z + 63] = 100;
        }
        Volume plain = TestVolumes.of(8, 8, 3, values);
        ViewerFrame frame = open(plain.withWindow(new ValueRange(40, 80)));
        try {
            SwingUtilities.invokeAndWait(() ->
                    UiTests.find(frame.getContentPane(), JTabbedPane.class).setSelectedIndex(1));
            assertEquals(128, sliceCentre(frame), 1, "normalized by the window");
            SwingUtilities.invokeAndWait(() -> frame.showVolume(plain, "plain"));
            assertEquals(153, sliceCentre(frame), 1, "normalized by its own range");
        } finally {
            SwingUtilities.invokeAndWait(frame::dispose);
        }
    }

    /**
     * The grey at the middle of the slice view once it shows the current slice: repainted and read back from the
     * screen until the GL surface has drawn (its background is 26 grey until then).
     */
    private static int sliceCentre(ViewerFrame frame) throws Exception {
        Robot robot = new Robot();
        SwingGLView gl = FrameWatcher.onEdt(() -> UiTests.find(frame.slices(), SwingGLView.class));
        long end = System.currentTimeMillis() + 60_000;
        while (true) {
            Point centre = FrameWatcher.onEdt(() -> {
                gl.paintImmediately(0, 0, gl.getWidth(), gl.getHeight());
                java.awt.Toolkit.getDefaultToolkit().sync();
                Point p = gl.getLocationOnScreen();
                p.translate(gl.getWidth() / 2, gl.getHeight() / 2);
                return p;
            });
            robot.waitForIdle();
            Color c = robot.getPixelColor(centre.x, centre.y);
            if (c.getRed() != 26 && c.getRed() != 0) return c.getRed();
            assertTrue(System.currentTimeMillis() < end, "the slice view never drew");
        }
    }

    /** How many pixels of the 3D tab the overlay changes: its layer painted against the view alone. */
    private static int overlayPixels(ViewerFrame frame) {
        JLayer<?> layer = UiTests.find(frame.getContentPane(), JLayer.class);
        JComponent view = (JComponent) layer.getView();
        BufferedImage with = paint(layer), without = paint(view);
        int changed = 0;
        for (int y = 0; y < with.getHeight(); y++)
            for (int x = 0; x < with.getWidth(); x++) if (with.getRGB(x, y) != without.getRGB(x, y)) changed++;
        return changed;
    }

    private static BufferedImage paint(JComponent c) {
        BufferedImage img = new BufferedImage(c.getWidth(), c.getHeight(), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        c.paint(g);
        g.dispose();
        return img;
    }
}
