package tiger.ui;

import java.awt.Dimension;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Consumer;
import javax.imageio.ImageIO;
import javax.swing.JComponent;
import javax.swing.SwingUtilities;
import tiger.math.Rgba;
import tiger.tf.ControlPoint;
import tiger.tf.RectangleWidget;
import tiger.tf.TransferFunction;
import tiger.tf.TransferFunction1D;
import tiger.tf.TransferFunction2D;
import tiger.tf.TriangleWidget;
import tiger.volume.ValueRange;

/**
 * Pictures of the 1D and 2D editors for the README, over the histograms of {@link SyntheticCt}: a documentation
 * program, not a test (it checks nothing). docs/make-images.sh compiles and runs it in this package, beside the
 * built main and test classes, since the canvas it selects in is package-private: {@code EditorScreenshots DIR} writes
 * DIR/editor-1d.png and DIR/editor-2d.png.
 */
final class EditorScreenshots {
    private static Path out;
    private static SyntheticCt ct;

    public static void main(String[] args) throws Exception {
        if (args.length != 1) throw new IllegalArgumentException("usage: EditorScreenshots DIR");
        out = Path.of(args[0]);
        ct = new SyntheticCt(96);
        oneDimensionalEditor();
        twoDimensionalEditor();
    }

    static void oneDimensionalEditor() throws Exception {
        ValueRange r = ct.range();
        TransferFunction1D tf = TransferFunction1D.of(
                point(r, -700, 0.55, 0.3, 0.25, 0),
                point(r, -350, 0.85, 0.5, 0.4, 0.12),
                point(r, -60, 0.95, 0.72, 0.58, 0.28),
                point(r, 150, 0.85, 0.25, 0.2, 0.08),
                point(r, 500, 0.95, 0.85, 0.65, 0.45),
                point(r, 1300, 1, 1, 0.97, 0.92));
        shoot("editor-1d.png", tf, frame -> {
            frame.getEditor().setHistogram(ct.histogram(256));
            UiTests.find(frame, GradientSlider.class).setSelectedIndex(4);
        });
    }

    static void twoDimensionalEditor() throws Exception {
        ValueRange r = ct.range();
        TransferFunction2D tf = TransferFunction2D.of(
                new TriangleWidget(
                        r.normalize((SyntheticCt.AIR + SyntheticCt.FAT) / 2),
                        0.36,
                        1,
                        new Rgba(1, 0.72, 0.55, 0.35),
                        0.6),
                new TriangleWidget(
                        r.normalize((SyntheticCt.TISSUE + SyntheticCt.BONE) / 2),
                        0.3,
                        0.9,
                        new Rgba(0.55, 0.8, 1, 0.8),
                        0.5),
                RectangleWidget.spanning(
                        r.normalize(1000), 0, r.normalize(1500), 0.18, new Rgba(1, 0.95, 0.8, 0.9), 0.3));
        shoot("editor-2d.png", tf, frame -> {
            frame.getEditor().setHistogram2D(ct.histogram2D(256, 160));
            UiTests.find(frame, WidgetCanvas.class).setSelectedIndex(1);
        });
    }

    /** Opens the editor on {@code tf} over the synthetic CT's range, lets {@code setup} dress it, and prints it. */
    private static void shoot(String name, TransferFunction tf, Consumer<TransferFunctionEditorFrame> setup)
            throws Exception {
        AtomicReference<BufferedImage> shot = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            TransferFunctionEditorFrame frame = new TransferFunctionEditorFrame();
            frame.getEditor().setDataRange(ct.range());
            frame.getEditor().getModel().setValue(tf);
            frame.setSize(new Dimension(900, 460));
            frame.setVisible(true);
            frame.validate();
            setup.accept(frame);
            JComponent root = frame.getRootPane();
            BufferedImage picture = new BufferedImage(root.getWidth(), root.getHeight(), BufferedImage.TYPE_INT_RGB);
            Graphics2D g = picture.createGraphics();
            root.printAll(g);
            g.dispose();
            frame.dispose();
            shot.set(picture);
        });
        Files.createDirectories(out);
        ImageIO.write(shot.get(), "png", out.resolve(name).toFile());
    }

    private static ControlPoint point(ValueRange range, double hu, double r, double g, double b, double a) {
        return new ControlPoint(range.normalize(hu), new Rgba(r, g, b, a));
    }
}
