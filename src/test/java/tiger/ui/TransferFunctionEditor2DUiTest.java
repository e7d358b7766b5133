package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static tiger.ui.EditorRobot.onEdt;

import java.awt.Point;
import java.awt.event.KeyEvent;
import java.awt.image.Raster;
import java.io.IOException;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.assertj.swing.edt.FailOnThreadViolationRepaintManager;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.math.Rgba;
import tiger.tf.FixedTransferFunction;
import tiger.tf.PngDepth;
import tiger.tf.RectangleWidget;
import tiger.tf.TransferFunction2D;
import tiger.tf.TransferFunctionImage;
import tiger.tf.TransferFunctionPngWriter;
import tiger.tf.TransferFunctionPresets;
import tiger.tf.TriangleWidget;

/** The 2D editor and the editor's files, worked as a person would. */
@Tag("ui")
class TransferFunctionEditor2DUiTest {
    private EditorRobot person;

    @BeforeAll
    static void needsDisplay() {
        UiTests.assumeDisplay();
        FailOnThreadViolationRepaintManager.install();
    }

    @BeforeEach
    void openEditor() {
        person = new EditorRobot(TransferFunctionPresets.darkRampToWhite());
    }

    @AfterEach
    void close() {
        person.close();
    }

    @Test
    void drawMoveUndoAndSaveARectangle(@TempDir Path dir) throws IOException {
        person.window.menuItemWithPath("Presets", "New 2D").click();
        WidgetCanvas canvas = person.window.robot().finder().findByName("widgetCanvas", WidgetCanvas.class);
        person.window.toggleButton("rectangleTool").click();
        person.drag(canvas, pixel(canvas, 0.2, 0.2), pixel(canvas, 0.5, 0.6));
        RectangleWidget drawn =
                assertInstanceOf(RectangleWidget.class, widgets().widgets().get(0));
        double tolerance = 2.0 / onEdt(canvas::getWidth);
        assertEquals(0.2, drawn.left(), tolerance);
        assertEquals(0.5, drawn.right(), tolerance);
        assertEquals(0.2, drawn.bottom(), 0.02);
        assertEquals(0.6, drawn.top(), 0.02);
        assertTrue(person.window.toggleButton("selectTool").target().isSelected(), "drawing returns to Select");

        person.drag(canvas, pixel(canvas, 0.35, 0.4), pixel(canvas, 0.45, 0.5));
        RectangleWidget moved = (RectangleWidget) widgets().widgets().get(0);
        assertEquals(drawn.left() + 0.1, moved.left(), 0.02);
        assertEquals(drawn.bottom() + 0.1, moved.bottom(), 0.02);
        person.undo();
        assertEquals(drawn, widgets().widgets().get(0), "undo takes back the whole move");

        Path png = dir.resolve("box.png");
        person.saveAs(png.toFile());
        TransferFunctionImage saved = TransferFunctionImage.read(png);
        assertEquals(256, saved.height());
        Rgba colour = drawn.colour();
        int column = (int) ((drawn.left() + drawn.right()) / 2 * 256),
                row = (int) ((drawn.bottom() + drawn.top()) / 2 * 256);
        assertRgba8(colour, saved.texel(column, row));
        assertEquals(0, saved.texel(column, 250).a(), "above the rectangle is clear");
        Raster raster = ImageIO.read(png.toFile()).getRaster();
        assertEquals(
                Math.round(colour.a() * 255), raster.getSample(column, 255 - row, 3), "gradient 0 is the bottom row");
    }

    @Test
    void aTriangleIsDrawnFromItsApexOnTheValueAxis() {
        person.window.menuItemWithPath("Presets", "New 2D").click();
        WidgetCanvas canvas = person.window.robot().finder().findByName("widgetCanvas", WidgetCanvas.class);
        person.window.toggleButton("triangleTool").click();
        person.drag(canvas, pixel(canvas, 0.4, 0.3), pixel(canvas, 0.5, 0.8));
        TriangleWidget t =
                assertInstanceOf(TriangleWidget.class, widgets().widgets().get(0));
        assertEquals(0.4, t.apex(), 0.01);
        assertEquals(0.2, t.width(), 0.02);
        assertEquals(0.8, t.height(), 0.02);
        person.key(KeyEvent.VK_DELETE);
        assertEquals(0, widgets().widgets().size(), "Delete removes the selected widget");
    }

    /** The key bindings the canvas's UI delegate installs: Tab selects, an arrow moves by 1%, Delete removes. */
    @Test
    void theKeyboardSelectsMovesAndRemovesWidgets() {
        person.window.menuItemWithPath("Presets", "New 2D").click();
        WidgetCanvas canvas = person.window.robot().finder().findByName("widgetCanvas", WidgetCanvas.class);
        Rgba orange = new Rgba(1, 0.5, 0, 0.6);
        onEdt(() -> {
            canvas.getModel()
                    .setValue(TransferFunction2D.of(
                            new RectangleWidget(0.2, 0.2, 0.3, 0.4, orange, 0.3),
                            new RectangleWidget(0.6, 0.5, 0.7, 0.7, orange, 0.3)));
            return null;
        });
        person.click(canvas, pixel(canvas, 0.9, 0.9));
        assertEquals(-1, (int) onEdt(canvas::getSelectedIndex), "a press on empty space selects nothing");
        person.key(KeyEvent.VK_TAB);
        assertEquals(0, (int) onEdt(canvas::getSelectedIndex), "Tab selects the first widget");
        person.key(KeyEvent.VK_RIGHT);
        RectangleWidget moved = (RectangleWidget) widgets().widgets().get(0);
        assertEquals(0.21, moved.left(), 1e-9, "Right moves it by 1% of the value range");
        assertEquals(0.31, moved.right(), 1e-9);
        assertEquals(0.2, moved.bottom(), 1e-9, "and not along the gradient");
        person.key(KeyEvent.VK_TAB);
        assertEquals(1, (int) onEdt(canvas::getSelectedIndex), "Tab selects the next");
        person.key(KeyEvent.VK_DELETE);
        assertEquals(1, widgets().widgets().size(), "Delete removes the selected widget");
        assertEquals(0.21, ((RectangleWidget) widgets().widgets().get(0)).left(), 1e-9, "the other stays");
        assertEquals(-1, (int) onEdt(canvas::getSelectedIndex));
    }

    @Test
    void aPngWithoutSidecarOpensReadOnly(@TempDir Path dir) throws IOException {
        Path png = dir.resolve("plain.png");
        TransferFunctionPngWriter.write(TransferFunctionPresets.highBand().bake(128), PngDepth.BITS_8, png);
        person.open(png.toFile());
        assertInstanceOf(FixedTransferFunction.class, person.value());
        assertTrue(onEdt(() ->
                UiTests.find(person.frame, FixedTransferFunctionView.class).isShowing()));
    }

    private TransferFunction2D widgets() {
        return (TransferFunction2D) person.value();
    }

    private static Point pixel(WidgetCanvas canvas, double value, double gradient) {
        return onEdt(() -> canvas.getUI().pixelOf(value, gradient));
    }

    private static void assertRgba8(Rgba expected, Rgba actual) {
        double[] e = {expected.r(), expected.g(), expected.b(), expected.a()},
                a = {actual.r(), actual.g(), actual.b(), actual.a()};
        for (int c = 0; c < 4; c++)
            assertEquals(Math.round(e[c] * 255) / 255.0, a[c], 1e-6, "channel " + c + " of " + actual);
    }
}
