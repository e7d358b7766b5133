package tiger.ui;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import tiger.render.CompositingMode;
import tiger.tf.TransferFunctionPresets;
import tiger.volume.SyntheticVolumes;

import javax.imageio.ImageIO;
import javax.swing.SwingUtilities;
import java.awt.GraphicsEnvironment;
import java.awt.image.BufferedImage;
import java.io.File;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

/**
 * The viewer as a person uses it, under Xvfb: it opens a volume and shows it, a scheme switch changes the picture,
 * and so does a TF edit. With {@code -Dtiger.screenshots=DIR} it also saves the window for the README.
 */
@Tag("ui")
class ViewerUiTest {
    @Test
    void schemeAndTfChangesShowAtOnce() throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(), "needs a display (run under xvfb-run)");
        ViewerFrame[] frame = new ViewerFrame[1];
        SwingUtilities.invokeAndWait(() -> {
            LookAndFeels.install();
            frame[0] = new ViewerFrame(SyntheticVolumes.marschnerLobb(), "Marschner-Lobb", TransferFunctionPresets.middleBand());
            frame[0].setSize(1200, 720);
            frame[0].setVisible(true);
        });
        try {
            BufferedImage composite = frameAfter(frame[0], () -> {});
            assertTrue(nonBlank(composite), "the volume shows");
            BufferedImage mip = frameAfter(frame[0], () -> frame[0].modeChooser().setSelectedItem(CompositingMode.MIP));
            assertTrue(differ(composite, mip), "switching to MIP changes the picture");
            frameAfter(frame[0], () -> frame[0].modeChooser().setSelectedItem(CompositingMode.FRONT_TO_BACK));
            BufferedImage edited = frameAfter(frame[0],
                    () -> frame[0].editor().getModel().setValue(TransferFunctionPresets.highBand()));
            assertTrue(differ(composite, edited), "a TF edit changes the picture");
            String dir = System.getProperty("tiger.screenshots");
            if (dir != null) {
                // the README's picture: the bundled engine CT with the industrial-CT preset
                tiger.volume.Volume engine = tiger.volume.io.Volumes.read(java.nio.file.Path.of("datasets/engine/engine_256x256x128_uint8.raw.gz"),
                        tiger.volume.io.ReadOptions.builder().raw(256, 256, 128, tiger.volume.VoxelType.UINT8,
                                java.nio.ByteOrder.LITTLE_ENDIAN, 1, 1, 1).build());
                frameAfter(frame[0], () -> {
                    frame[0].showVolume(engine, "engine (bundled)");
                    frame[0].editor().getModel().setValue(TransferFunctionPresets.industrialCt());
                    frame[0].volumeView().setCamera(tiger.math.Camera.defaults().withOrbit(40, 25, 2.3));
                });
                // the frame is drawn inside the panel's paint on the EDT: past it, with X flushed, the screen shows it
                SwingUtilities.invokeAndWait(java.awt.Toolkit.getDefaultToolkit()::sync);
                BufferedImage window = new java.awt.Robot().createScreenCapture(frame[0].getBounds());
                ImageIO.write(window, "png", new File(dir, "viewer.png"));
            }
        } finally {
            SwingUtilities.invokeAndWait(() -> frame[0].dispose());
        }
    }

    /**
     * Does {@code change} on the EDT and returns the next frame the view renders: the snapshot is taken on the GL
     * thread after that frame, which already holds the change, as the settings are set on the EDT before it.
     */
    private static BufferedImage frameAfter(ViewerFrame frame, Runnable change) throws Exception {
        SwingUtilities.invokeAndWait(change);
        CompletableFuture<BufferedImage> shot = new CompletableFuture<>();
        SwingUtilities.invokeAndWait(() -> frame.volumeView().snapshot(shot::complete));
        BufferedImage image = shot.get(30, TimeUnit.SECONDS);
        assertNotNull(image, "a frame was rendered");
        return image;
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
        if (a.getWidth() != b.getWidth() || a.getHeight() != b.getHeight()) return true;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                if (a.getRGB(x, y) != b.getRGB(x, y)) return true;
            }
        }
        return false;
    }
}
