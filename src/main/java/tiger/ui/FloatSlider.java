package tiger.ui;

import java.awt.BorderLayout;
import java.text.DecimalFormat;
import java.text.DecimalFormatSymbols;
import java.util.Locale;
import javax.swing.JFormattedTextField;
import javax.swing.JPanel;
import javax.swing.JSlider;
import javax.swing.event.ChangeEvent;
import javax.swing.event.ChangeListener;
import javax.swing.text.DefaultFormatterFactory;
import javax.swing.text.NumberFormatter;

/**
 * A slider for a real number in [minimum, maximum], with the number beside it to read or type. The track moves in
 * {@value #STEPS} steps; a typed number is kept exactly. Like {@code JSlider} it fires a {@link ChangeEvent} on
 * every change and reports {@link #getValueIsAdjusting()} while its knob is dragged, so listeners can wait for the
 * drag to end. EDT only.
 *
 * @serial exclude
 */
public final class FloatSlider extends JPanel {
    static final int STEPS = 1000;

    private final JSlider slider = new JSlider(0, STEPS, 0);
    private final JFormattedTextField field = new JFormattedTextField();
    private double minimum, maximum;
    private double value;
    /** True while this class moves the knob itself, so that the knob's event is not taken for the user's. */
    private boolean movingKnob;

    /**
     * A slider over {@code [minimum, maximum]}.
     * @param minimum the lowest value
     * @param maximum the highest value, above {@code minimum}
     * @param value the initial value, clamped into [minimum, maximum]
     * @throws IllegalArgumentException when the range is not finite or {@code minimum ≥ maximum}
     */
    public FloatSlider(double minimum, double maximum, double value) {
        super(new BorderLayout(6, 0));
        checkRange(minimum, maximum);
        this.minimum = minimum;
        this.maximum = maximum;
        setOpaque(false);
        setFractionDigits(2);
        field.setColumns(5);
        field.setHorizontalAlignment(JFormattedTextField.RIGHT);
        field.addPropertyChangeListener("value", e -> {
            if (e.getNewValue() instanceof Number n) setValue(n.doubleValue());
        });
        slider.setOpaque(false);
        slider.addChangeListener(e -> knobMoved());
        add(slider, BorderLayout.CENTER);
        add(field, BorderLayout.EAST);
        this.value = clamp(value);
        showValue();
    }

    /** {@return the value, in [minimum, maximum]} */
    public double getValue() {
        return value;
    }

    /**
     * Sets the value, clamped into [minimum, maximum]; fires a change if it differs.
     * @param newValue the value
     */
    public void setValue(double newValue) {
        if (Double.isNaN(newValue)) throw new IllegalArgumentException("slider value must be a number");
        double clamped = clamp(newValue);
        if (clamped == value) {
            showValue();
            return;
        }
        value = clamped;
        showValue();
        fireStateChanged();
    }

    /**
     * Sets the range; the value is clamped into it, firing a change if that moves it.
     * @param newMinimum the lowest value
     * @param newMaximum the highest value, above {@code newMinimum}
     * @throws IllegalArgumentException when the range is not finite or {@code newMinimum ≥ newMaximum}
     */
    public void setRange(double newMinimum, double newMaximum) {
        checkRange(newMinimum, newMaximum);
        minimum = newMinimum;
        maximum = newMaximum;
        setValue(value);
    }

    /** {@return the lowest value} */
    public double getMinimum() {
        return minimum;
    }

    /** {@return the highest value} */
    public double getMaximum() {
        return maximum;
    }

    /** {@return true while the user drags the knob} */
    public boolean getValueIsAdjusting() {
        return slider.getValueIsAdjusting();
    }

    /**
     * Sets how many decimals the number shows and takes.
     * @param digits the number of decimals
     */
    public void setFractionDigits(int digits) {
        DecimalFormat format = new DecimalFormat("0", DecimalFormatSymbols.getInstance(Locale.ROOT));
        format.setMinimumFractionDigits(digits);
        format.setMaximumFractionDigits(digits);
        NumberFormatter formatter = new NumberFormatter(format);
        formatter.setValueClass(Double.class);
        field.setFormatterFactory(new DefaultFormatterFactory(formatter));
        field.setValue(value);
    }

    @Override
    public void setEnabled(boolean enabled) {
        super.setEnabled(enabled);
        slider.setEnabled(enabled);
        field.setEnabled(enabled);
    }

    @Override
    public void setToolTipText(String text) {
        slider.setToolTipText(text);
        field.setToolTipText(text);
    }

    /**
     * Calls {@code l} on the EDT after every change of the value.
     * @param l the listener
     */
    public void addChangeListener(ChangeListener l) {
        listenerList.add(ChangeListener.class, l);
    }

    /**
     * Stops calling {@code l}.
     * @param l a listener added before
     */
    public void removeChangeListener(ChangeListener l) {
        listenerList.remove(ChangeListener.class, l);
    }

    private void knobMoved() {
        if (movingKnob) return;
        double knobValue = minimum + (maximum - minimum) * slider.getValue() / STEPS;
        if (knobValue != value) {
            value = knobValue;
            field.setValue(value);
            fireStateChanged();
        } else if (!slider.getValueIsAdjusting()) {
            fireStateChanged();
        }
    }

    /** Shows the value in the field and the knob, without the knob's event counting as an edit. */
    private void showValue() {
        field.setValue(value);
        movingKnob = true;
        try {
            slider.setValue((int) Math.round((value - minimum) / (maximum - minimum) * STEPS));
        } finally {
            movingKnob = false;
        }
    }

    private static void checkRange(double min, double max) {
        if (!(min < max) || Double.isInfinite(min) || Double.isInfinite(max)) {
            throw new IllegalArgumentException(
                    "slider range must be finite with minimum < maximum, got [" + min + ", " + max + "]");
        }
    }

    private double clamp(double x) {
        return Math.max(minimum, Math.min(maximum, x));
    }

    private void fireStateChanged() {
        ChangeEvent event = new ChangeEvent(this);
        for (ChangeListener l : listenerList.getListeners(ChangeListener.class)) l.stateChanged(event);
    }
}
