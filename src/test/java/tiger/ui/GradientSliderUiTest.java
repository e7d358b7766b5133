package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static tiger.ui.EditorRobot.onEdt;

import java.awt.Point;
import java.awt.event.KeyEvent;
import java.io.IOException;
import java.nio.file.Path;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JFormattedTextField;
import org.assertj.swing.core.GenericTypeMatcher;
import org.assertj.swing.edt.FailOnThreadViolationRepaintManager;
import org.assertj.swing.finder.WindowFinder;
import org.assertj.swing.fixture.DialogFixture;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import tiger.math.Rgba;
import tiger.tf.ControlPoint;
import tiger.tf.TransferFunction1D;
import tiger.tf.TransferFunctionFiles;
import tiger.tf.TransferFunctionImage;
import tiger.volume.ValueRange;

/** The gradient slider in the editor window, worked with mouse and keyboard as a person would. */
@Tag("ui")
class GradientSliderUiTest {
    private static final Rgba CLEAR_BLACK = new Rgba(0, 0, 0, 0), WHITE = new Rgba(1, 1, 1, 1);
    private static final TransferFunction1D RAMP =
            TransferFunction1D.of(new ControlPoint(0, CLEAR_BLACK), new ControlPoint(1, WHITE));

    private EditorRobot person;
    private GradientSlider slider;
    /** One pixel of the track in normalized value: how close a hand can place a thumb. */
    private double pixel;

    @BeforeAll
    static void needsDisplay() {
        UiTests.assumeDisplay();
        FailOnThreadViolationRepaintManager.install();
    }

    @BeforeEach
    void openEditor() {
        person = new EditorRobot(RAMP);
        slider = person.window.robot().finder().findByName("gradientSlider", GradientSlider.class);
        pixel = onEdt(
                () -> 1.0 / (slider.getUI().stripPoint(1).x - slider.getUI().stripPoint(0).x));
    }

    @AfterEach
    void close() {
        person.close();
    }

    @Test
    void addDragRecolourDeleteUndoAndSave(@TempDir Path dir) throws IOException {
        person.click(slider, onEdt(() -> slider.getUI().stripPoint(0.5)));
        assertEquals(3, tf().size(), "a click on the strip adds a thumb");
        assertEquals(0.5, tf().point(2).position(), 1.5 * pixel);
        assertEquals(tf().evaluate(0.5 + 0.01), RAMP.evaluate(0.5 + 0.01), "with the colour the TF had there");

        Point thumb = onEdt(() -> slider.getUI().thumbPoint(2));
        person.drag(slider, thumb, new Point(onEdt(() -> slider.getUI().stripPoint(0.25)).x, thumb.y));
        assertEquals(0.25, tf().point(2).position(), 1.5 * pixel, "dragging moves the thumb");

        person.doubleClick(slider, onEdt(() -> slider.getUI().thumbPoint(2)));
        DialogFixture chooser =
                WindowFinder.findDialog(titled("Thumb colour and opacity")).using(person.robot);
        person.robot.waitForIdle(); // the colour chooser's panels settle on the initial colour after the dialog shows
        chooser.textBox("hex").setText("#ff0000").pressAndReleaseKeys(KeyEvent.VK_ENTER);
        chooser.textBox("hex").requireText("#ff0000");
        chooser.textBox(formattedFieldIn("opacity")).setText("0.5").pressAndReleaseKeys(KeyEvent.VK_TAB);
        chooser.button(withText("OK")).click();
        assertEquals(new Rgba(1, 0, 0, 0.5), tf().point(2).colour(), "the chooser sets colour and opacity");
        double red = tf().point(2).position();

        person.click(slider, onEdt(() -> slider.getUI().thumbPoint(2)));
        person.key(KeyEvent.VK_DELETE);
        assertEquals(2, tf().size(), "Delete removes the selected thumb");

        person.undo();
        assertEquals(3, tf().size(), "undo brings it back");
        assertEquals(new Rgba(1, 0, 0, 0.5), tf().point(2).colour());

        Path png = dir.resolve("edited.png");
        person.saveAs(png.toFile());
        TransferFunctionImage saved = TransferFunctionImage.read(png);
        assertEquals(256, saved.width());
        TransferFunction1D expected = TransferFunction1D.of(
                new ControlPoint(0, CLEAR_BLACK),
                new ControlPoint(red, new Rgba(1, 0, 0, 0.5)),
                new ControlPoint(1, WHITE));
        for (int x = 0; x < 256; x++) {
            Rgba want = expected.evaluate((x + 0.5) / 256), got = saved.texel(x, 0);
            double[] w = {want.r(), want.g(), want.b(), want.a()}, g = {got.r(), got.g(), got.b(), got.a()};
            for (int c = 0; c < 4; c++)
                assertEquals(Math.round(w[c] * 255) / 255.0, g[c], 1e-6, "texel " + x + " channel " + c);
        }
        assertEquals(tf(), TransferFunctionFiles.open(png), "the sidecar reopens the TF as edited");
    }

    @Test
    void aDragIsOneEditAndDraggingFarOffRemovesTheThumb() {
        person.click(slider, onEdt(() -> slider.getUI().stripPoint(0.6)));
        TransferFunction1D added = tf();
        Point thumb = onEdt(() -> slider.getUI().thumbPoint(2));
        person.drag(slider, thumb, new Point(thumb.x - 120, thumb.y));
        person.undo();
        assertEquals(added, tf(), "one undo takes back the whole drag");

        person.drag(slider, thumb, new Point(thumb.x, thumb.y + 120));
        assertEquals(2, tf().size(), "a thumb dragged far below the slider is gone");
        person.undo();
        assertEquals(added, tf());
    }

    @Test
    void theCurveDotSetsOpacityAndTheKeyboardEditsTheSelectedThumb() {
        Point dot = onEdt(() -> slider.getUI().dotPoint(1));
        Point half = onEdt(() -> {
            Point bottom = slider.getUI().dotPoint(0);
            return new Point(dot.x, (dot.y + bottom.y) / 2);
        });
        person.drag(slider, dot, half);
        assertEquals(0.5, tf().point(1).colour().a(), 0.02, "dragging the dot halfway down halves the opacity");
        assertEquals(1, tf().point(1).position(), 1e-9);

        person.key(KeyEvent.VK_LEFT);
        assertEquals(0.99, tf().point(1).position(), 1e-9, "Left moves the selected thumb by 1%");
        person.key(KeyEvent.VK_TAB);
        assertEquals(0, onEdt(slider::getSelectedIndex), "Tab selects the next thumb along, wrapping");
        person.key(KeyEvent.VK_UP);
        assertEquals(0.05, tf().point(0).colour().a(), 1e-9, "Up raises its opacity");
        person.key(KeyEvent.VK_INSERT);
        assertEquals(3, tf().size(), "Insert adds a thumb beside it");
        assertEquals(0.495, tf().point(2).position(), 1e-9);
        person.key(KeyEvent.VK_DELETE);
        assertEquals(2, tf().size(), "Delete removes it again");
    }

    @Test
    void theTooltipGivesTheValueInDataUnits() {
        onEdt(() -> {
            slider.setDataRange(new ValueRange(-1000, 3000));
            return null;
        });
        person.robot.moveMouse(slider, onEdt(() -> slider.getUI().stripPoint(0.5)));
        String tip = onEdt(slider::getToolTipText);
        assertTrue(tip.startsWith("Value 1000 ") || tip.startsWith("Value 999 ") || tip.startsWith("Value 1001 "), tip);
    }

    private TransferFunction1D tf() {
        return onEdt(() -> slider.getModel().getValue());
    }

    static GenericTypeMatcher<JDialog> titled(String title) {
        return new GenericTypeMatcher<>(JDialog.class) {
            @Override
            protected boolean isMatching(JDialog d) {
                return title.equals(d.getTitle()) && d.isShowing();
            }
        };
    }

    static GenericTypeMatcher<JButton> withText(String text) {
        return new GenericTypeMatcher<>(JButton.class) {
            @Override
            protected boolean isMatching(JButton b) {
                return text.equals(b.getText()) && b.isShowing();
            }
        };
    }

    /** The number field of the {@link FloatSlider} named {@code name}. */
    static GenericTypeMatcher<JFormattedTextField> formattedFieldIn(String name) {
        return new GenericTypeMatcher<>(JFormattedTextField.class) {
            @Override
            protected boolean isMatching(JFormattedTextField f) {
                return f.getParent() != null && name.equals(f.getParent().getName()) && f.isShowing();
            }
        };
    }
}
