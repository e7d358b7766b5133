package tiger.ui;

import java.awt.Component;
import java.awt.FlowLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.util.List;
import java.util.function.UnaryOperator;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JPanel;
import tiger.math.Rgba;
import tiger.tf.TransferFunction2D;
import tiger.tf.Widget;

/**
 * The selected widget of a {@link WidgetCanvas} in numbers — opacity, softness, colour — to set exactly what
 * the mouse cannot. A drag of either slider here is one edit.
 */
final class WidgetInspector extends JPanel {
    private final WidgetCanvas canvas;
    private final FloatSlider opacity = new FloatSlider(0, 1, 0);
    private final FloatSlider softness = new FloatSlider(0, 1, 0);
    private final SwatchIcon swatch = new SwatchIcon(40, 18, new Rgba(0, 0, 0, 0));
    private final JButton colour = new JButton(swatch);
    private final JButton remove = new JButton("Remove");
    /** True while the controls are being set from the model, so that doing so is no edit. */
    private boolean showing;

    WidgetInspector(WidgetCanvas canvas) {
        super(new GridBagLayout());
        this.canvas = canvas;
        opacity.setName("widgetOpacity");
        opacity.setFractionDigits(3);
        opacity.setToolTipText("The selected widget's full opacity, per reference step");
        softness.setName("widgetSoftness");
        softness.setToolTipText(
                "How far in from its edges the selected widget fades in: 0 hard, 1 all the way to its centre");
        colour.setName("widgetColour");
        colour.setToolTipText("Edit the selected widget's colour and opacity");
        remove.setToolTipText("Remove the selected widget (Delete)");

        opacity.addChangeListener(e ->
                apply(opacity, w -> w.withColour(RgbaColors.withAlpha(w.colour(), opacity.getValue()))));
        softness.addChangeListener(e -> apply(softness, w -> w.withSoftness(softness.getValue())));
        colour.addActionListener(e -> canvas.getUI().editColour(canvas.getSelectedIndex()));
        remove.addActionListener(e -> canvas.getUI().removeSelected());
        canvas.getModel().addChangeListener(e -> refresh());
        canvas.addPropertyChangeListener("selectedIndex", e -> refresh());

        GridBagConstraints c = new GridBagConstraints();
        c.insets = new Insets(2, 4, 2, 4);
        add(new JLabel("Opacity"), c);
        c.fill = GridBagConstraints.HORIZONTAL;
        c.weightx = 1;
        add(opacity, c);
        c.fill = GridBagConstraints.NONE;
        c.weightx = 0;
        add(new JLabel("Softness"), c);
        c.fill = GridBagConstraints.HORIZONTAL;
        c.weightx = 1;
        add(softness, c);
        c.fill = GridBagConstraints.NONE;
        c.weightx = 0;
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
        buttons.setOpaque(false);
        buttons.add(colour);
        buttons.add(remove);
        add(buttons, c);
        refresh();
    }

    /** One change of a control as an edit of the selected widget, adjusting while the control is dragged. */
    private void apply(FloatSlider control, UnaryOperator<Widget> change) {
        int i = canvas.getSelectedIndex();
        if (showing || i < 0) return;
        TransferFunction2D tf = canvas.getModel().getValue();
        canvas.getModel().setValue(tf.withWidget(i, change.apply(tf.widgets().get(i))), control.getValueIsAdjusting());
    }

    /** Shows the selected widget, or disables the controls when none is selected. */
    private void refresh() {
        showing = true;
        try {
            List<Widget> widgets = canvas.getModel().getValue().widgets();
            int i = canvas.getSelectedIndex();
            // Listeners hear an edit in turn: the canvas may not yet have moved its selection off a removed widget.
            boolean any = i >= 0 && i < widgets.size();
            for (Component c : new Component[] {opacity, softness, colour, remove}) c.setEnabled(any);
            if (!any) return;
            Widget w = widgets.get(i);
            opacity.setValue(w.colour().a());
            softness.setValue(w.softness());
            swatch.setColour(w.colour());
            colour.repaint();
        } finally {
            showing = false;
        }
    }
}
