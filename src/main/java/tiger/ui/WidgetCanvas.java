package tiger.ui;

import java.awt.Color;
import java.awt.Cursor;
import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Objects;
import javax.swing.JComponent;
import javax.swing.ToolTipManager;
import tiger.tf.TransferFunction2D;
import tiger.tf.Widget;
import tiger.volume.ValueRange;

/**
 * The 2D editor's plot of value (across, in data units) against normalized gradient magnitude (up): the volume's
 * 2D histogram on a log scale, the TF as baked over it, and the widgets' outlines, which the mouse draws, moves and
 * reshapes. The TF lives in a {@link TransferFunctionModel}; this component keeps only view state (the selected
 * widget, the tool, the data range its labels speak in, the histogram) and its {@link WidgetCanvasUI} paints it and
 * turns input into model edits. Each gesture is one edit: the model adjusts from press to release.
 *
 * <p><b>Mouse.</b> With the {@link Tool#SELECT} tool, press a widget to select it and drag it, a handle (a square
 * on the selected widget) to reshape it, empty space to deselect; double-click a widget to edit its colour and
 * opacity. With {@link Tool#RECTANGLE}, drag out a rectangle's diagonal; with {@link Tool#TRIANGLE}, press at the
 * boundary's value and drag out a top corner; a click instead of a drag gives a widget of default size. After
 * drawing, the tool returns to Select.
 *
 * <p><b>Keyboard</b>, when focused: Tab / Shift+Tab select the next / previous widget; the arrows move the selected
 * one by 1% (with Shift 0.1%); Delete or Backspace removes it; Enter edits its colour; Escape returns to Select, or
 * deselects. Ctrl+Tab moves the focus on.
 *
 * <p>EDT only.
 */
final class WidgetCanvas extends JComponent {
    /** What a press in the plot does. */
    enum Tool {
        SELECT,
        RECTANGLE,
        TRIANGLE
    }

    private final TransferFunctionModel<TransferFunction2D> model;
    private int selectedIndex = -1;
    private Tool tool = Tool.SELECT;
    private ValueRange dataRange = new ValueRange(0, 1);
    private BufferedImage histogram;

    WidgetCanvas(TransferFunctionModel<TransferFunction2D> model) {
        this.model = Objects.requireNonNull(model, "model");
        model.addChangeListener(e -> modelChanged());
        setFocusable(true);
        ToolTipManager.sharedInstance().registerComponent(this);
        updateUI();
    }

    TransferFunctionModel<TransferFunction2D> getModel() {
        return model;
    }

    int getSelectedIndex() {
        return selectedIndex;
    }

    /** Selects a widget, or none with −1; fires a {@code "selectedIndex"} property change. */
    void setSelectedIndex(int index) {
        if (index < -1 || index >= widgets().size())
            throw new IndexOutOfBoundsException(
                    "widget " + index + " of " + widgets().size());
        int old = selectedIndex;
        selectedIndex = index;
        firePropertyChange("selectedIndex", old, index);
        repaint();
    }

    Tool getTool() {
        return tool;
    }

    /** Sets what a press does; fires a {@code "tool"} property change. */
    void setTool(Tool newTool) {
        Tool old = tool;
        tool = Objects.requireNonNull(newTool, "tool");
        setCursor(Cursor.getPredefinedCursor(tool == Tool.SELECT ? Cursor.DEFAULT_CURSOR : Cursor.CROSSHAIR_CURSOR));
        firePropertyChange("tool", old, newTool);
    }

    /** {@return the data values normalized 0 and 1 stand for, in which the value axis is labelled} */
    ValueRange getDataRange() {
        return dataRange;
    }

    void setDataRange(ValueRange range) {
        dataRange = Objects.requireNonNull(range, "range");
        repaint();
    }

    /** {@return the histogram as an image, value across and gradient 0 at the bottom row, or null for none} */
    BufferedImage getHistogram() {
        return histogram;
    }

    /** See {@link TransferFunctionEditor2D#setHistogram}. */
    void setHistogram(long[][] counts) {
        histogram = counts == null || counts.length == 0 || counts[0].length == 0 ? null : histogramImage(counts);
        repaint();
    }

    @Override
    public WidgetCanvasUI getUI() {
        return (WidgetCanvasUI) ui;
    }

    /** The delegate is set directly, not looked up in UIManager: no look and feel knows this component. */
    @Override
    public void updateUI() {
        setUI(WidgetCanvasUI.createUI(this));
    }

    private List<Widget> widgets() {
        return model.getValue().widgets();
    }

    /** Keeps the selection on a widget that still exists when an edit or an undo removed widgets. */
    private void modelChanged() {
        if (selectedIndex >= widgets().size()) setSelectedIndex(widgets().size() - 1);
        repaint();
    }

    /** The histogram in the foreground colour, more opaque where more voxels fall; gradient 0 at the bottom. */
    private static BufferedImage histogramImage(long[][] counts) {
        int nv = counts.length, ng = counts[0].length;
        LogScale scale = new LogScale(LogScale.max(counts));
        Color ink = EditorColors.foreground();
        BufferedImage image = new BufferedImage(nv, ng, BufferedImage.TYPE_INT_ARGB);
        for (int i = 0; i < nv; i++) {
            if (counts[i].length != ng)
                throw new IllegalArgumentException(
                        "histogram column " + i + " has " + counts[i].length + " bins, not " + ng);
            for (int j = 0; j < ng; j++) {
                int alpha = (int) Math.round(230 * scale.of(counts[i][j]));
                image.setRGB(i, ng - 1 - j, EditorColors.withAlpha(ink, alpha).getRGB());
            }
        }
        return image;
    }
}
