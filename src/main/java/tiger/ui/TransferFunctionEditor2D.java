package tiger.ui;

import java.awt.FlowLayout;
import java.util.EnumMap;
import java.util.Locale;
import java.util.Map;
import javax.swing.BorderFactory;
import javax.swing.ButtonGroup;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JToggleButton;
import tiger.tf.TransferFunction2D;
import tiger.volume.ValueRange;

/**
 * The 2D transfer-function editor: widgets drawn over the volume's 2D histogram of value and gradient magnitude
 * (the gestures are on {@code WidgetCanvas}), a tool bar choosing what a press in the plot does, and the selected
 * widget in numbers beneath.
 *
 * @serial exclude
 */
public class TransferFunctionEditor2D extends JPanel {
    private final WidgetCanvas canvas;

    /**
     * An editor of {@code model}'s 2D TF: a canvas of its widgets with an inspector of the selected one; on the EDT.
     * @param model the TF edited
     */
    public TransferFunctionEditor2D(TransferFunctionModel<TransferFunction2D> model) {
        canvas = new WidgetCanvas(model);
        canvas.setName("widgetCanvas");
        TransferFunctionEditor.layOutPart(this, tools(), canvas, new WidgetInspector(canvas));
    }

    private JPanel tools() {
        JPanel bar = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
        bar.add(new JLabel("Tool"));
        ButtonGroup group = new ButtonGroup();
        Map<WidgetCanvas.Tool, JToggleButton> buttons = new EnumMap<>(WidgetCanvas.Tool.class);
        tool(bar, group, buttons, WidgetCanvas.Tool.SELECT, "Select", "Select, move and reshape widgets");
        tool(
                bar,
                group,
                buttons,
                WidgetCanvas.Tool.RECTANGLE,
                "Rectangle",
                "Drag out a rectangle: a value range at a range of gradients");
        tool(
                bar,
                group,
                buttons,
                WidgetCanvas.Tool.TRIANGLE,
                "Triangle",
                "Press at a boundary's value and drag out a triangle that widens with gradient magnitude");
        buttons.get(canvas.getTool()).setSelected(true);
        canvas.addPropertyChangeListener(
                "tool", e -> buttons.get(canvas.getTool()).setSelected(true));
        JLabel hint = new JLabel("drag to move · squares reshape · double-click to recolour · Delete removes");
        hint.setEnabled(false);
        hint.setBorder(BorderFactory.createEmptyBorder(0, 12, 0, 0));
        bar.add(hint);
        return bar;
    }

    private void tool(
            JPanel bar,
            ButtonGroup group,
            Map<WidgetCanvas.Tool, JToggleButton> buttons,
            WidgetCanvas.Tool tool,
            String name,
            String tip) {
        JToggleButton button = new JToggleButton(name);
        button.setName(name.toLowerCase(Locale.ROOT) + "Tool");
        button.setToolTipText(tip);
        button.addActionListener(e -> canvas.setTool(tool));
        group.add(button);
        bar.add(button);
        buttons.put(tool, button);
    }

    /**
     * Shows the volume's 2D histogram behind the widgets: {@code counts[i][j]} voxels have normalized values in bin
     * {@code i} of {@code counts.length} and normalized gradient magnitudes in bin {@code j} of
     * {@code counts[i].length}, bin 0 at gradient 0; null or empty shows none.
     * @param counts the voxel counts, or null
     */
    public void setHistogram(long[][] counts) {
        canvas.setHistogram(counts);
    }

    /**
     * Sets the data values normalized 0 and 1 stand for, in which the value axis is labelled.
     * @param range the data range
     */
    public void setDataRange(ValueRange range) {
        canvas.setDataRange(range);
    }
}
