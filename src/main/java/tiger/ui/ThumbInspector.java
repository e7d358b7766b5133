package tiger.ui;

import java.awt.Component;
import java.awt.FlowLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.util.function.UnaryOperator;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JPanel;
import tiger.math.Rgba;
import tiger.tf.ControlPoint;
import tiger.tf.TransferFunction1D;
import tiger.volume.ValueRange;

/**
 * The selected thumb of a {@link GradientSlider} in numbers — its value in data units, its opacity, its colour —
 * to set exactly what dragging sets roughly. A drag of either slider here is one edit, as on the gradient slider.
 */
final class ThumbInspector extends JPanel {
    private final GradientSlider slider;
    private final FloatSlider value = new FloatSlider(0, 1, 0);
    private final FloatSlider opacity = new FloatSlider(0, 1, 0);
    private final SwatchIcon swatch = new SwatchIcon(40, 18, new Rgba(0, 0, 0, 0));
    private final JButton colour = new JButton(swatch);
    private final JButton remove = new JButton("Remove");
    /** True while the controls are being set from the model, so that doing so is no edit. */
    private boolean showing;

    ThumbInspector(GradientSlider slider) {
        super(new GridBagLayout());
        this.slider = slider;
        value.setName("thumbValue");
        value.setToolTipText("The selected thumb's value, in data units");
        opacity.setName("thumbOpacity");
        opacity.setFractionDigits(3);
        opacity.setToolTipText("The selected thumb's opacity per reference step");
        colour.setName("thumbColour");
        colour.setToolTipText("Edit the selected thumb's colour and opacity");
        remove.setToolTipText("Remove the selected thumb (Delete)");

        value.addChangeListener(e ->
                apply(value, p -> p.withPosition(slider.getDataRange().normalize(value.getValue()))));
        opacity.addChangeListener(e ->
                apply(opacity, p -> p.withColour(RgbaColors.withAlpha(p.colour(), opacity.getValue()))));
        colour.addActionListener(e -> slider.getUI().editColour(slider.getSelectedIndex()));
        remove.addActionListener(e -> slider.getUI().removeSelected());
        slider.getModel().addChangeListener(e -> refresh());
        slider.addPropertyChangeListener("selectedIndex", e -> refresh());
        slider.addPropertyChangeListener("dataRange", e -> rangeChanged());

        GridBagConstraints c = new GridBagConstraints();
        c.insets = new Insets(2, 4, 2, 4);
        add(new JLabel("Value"), c);
        c.fill = GridBagConstraints.HORIZONTAL;
        c.weightx = 1;
        add(value, c);
        c.weightx = 0.7;
        c.fill = GridBagConstraints.NONE;
        add(new JLabel("Opacity"), c);
        c.fill = GridBagConstraints.HORIZONTAL;
        add(opacity, c);
        c.weightx = 0;
        c.fill = GridBagConstraints.NONE;
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
        buttons.setOpaque(false);
        buttons.add(colour);
        buttons.add(remove);
        add(buttons, c);
        rangeChanged();
    }

    /** One change of a control as an edit of the selected thumb, adjusting while the control is dragged. */
    private void apply(FloatSlider control, UnaryOperator<ControlPoint> change) {
        int i = slider.getSelectedIndex();
        if (showing || i < 0) return;
        TransferFunction1D tf = slider.getModel().getValue();
        slider.getModel().setValue(tf.withPoint(i, change.apply(tf.point(i))), control.getValueIsAdjusting());
    }

    private void rangeChanged() {
        ValueRange range = slider.getDataRange();
        showing = true;
        try {
            value.setRange(range.lo(), range.isEmpty() ? range.lo() + 1 : range.hi());
            value.setFractionDigits(DataValues.decimals(range));
        } finally {
            showing = false;
        }
        refresh();
    }

    /** Shows the selected thumb, or disables the controls when none is selected. */
    private void refresh() {
        showing = true;
        try {
            TransferFunction1D tf = slider.getModel().getValue();
            int i = slider.getSelectedIndex();
            // Listeners hear an edit in turn: the slider may not yet have moved its selection off a removed thumb.
            boolean any = i >= 0 && i < tf.size();
            for (Component c : new Component[] {value, opacity, colour}) c.setEnabled(any);
            ValueRange range = slider.getDataRange();
            remove.setEnabled(any && tf.size() > 1);
            if (!any) return;
            ControlPoint p = tf.point(i);
            value.setValue(DataValues.toData(range, p.position()));
            opacity.setValue(p.colour().a());
            swatch.setColour(p.colour());
            colour.repaint();
        } finally {
            showing = false;
        }
    }
}
