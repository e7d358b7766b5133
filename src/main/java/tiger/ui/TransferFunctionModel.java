package tiger.ui;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import javax.swing.event.ChangeEvent;
import javax.swing.event.ChangeListener;
import tiger.tf.TransferFunction;

/**
 * The transfer function being edited, and whether an edit of it is still going on: the model an editor's views
 * share, as a {@code BoundedRangeModel} is a {@code JSlider}'s. Values are immutable, so listeners may keep them.
 *
 * <p>A drag sets {@link #setValueIsAdjusting valueIsAdjusting} to true, then sets values, then sets it to false,
 * which fires once more; so a listener that should act only on finished edits (an undo history, a costly
 * upload) skips events while the model is adjusting, and sees every drag end.
 *
 * <p>EDT only. Listeners run in the order they were added; an exception from one reaches whoever changed the model.
 *
 * @param <T> the kind of TF this model holds
 */
public final class TransferFunctionModel<T extends TransferFunction> {
    private final List<ChangeListener> listeners = new ArrayList<>();
    private T value;
    private boolean valueIsAdjusting;

    /**
     * A model holding {@code initial}, not adjusting.
     * @param initial the TF, not null
     */
    public TransferFunctionModel(T initial) {
        value = Objects.requireNonNull(initial, "initial");
    }

    /** {@return the TF held} */
    public T getValue() {
        return value;
    }

    /**
     * Sets the TF, firing a change unless it equals the current one.
     * @param newValue the TF, not null
     */
    public void setValue(T newValue) {
        Objects.requireNonNull(newValue, "transfer function");
        if (newValue.equals(value)) return;
        value = newValue;
        fireStateChanged();
    }

    /**
     * Sets the TF and whether the edit goes on, in the order that lets listeners tell: a value that starts or
     * continues an edit arrives while adjusting; one that ends it arrives with the adjusting flag cleared, as a
     * finished change.
     * @param newValue the TF, not null
     * @param adjusting whether the edit goes on after this value
     */
    public void setValue(T newValue, boolean adjusting) {
        if (adjusting) {
            setValueIsAdjusting(true);
            setValue(newValue);
        } else {
            setValue(newValue);
            setValueIsAdjusting(false);
        }
    }

    /** {@return true while the user is in the middle of an edit, such as a drag} */
    public boolean getValueIsAdjusting() {
        return valueIsAdjusting;
    }

    /**
     * Sets whether an edit is going on, firing a change if that differs.
     * @param adjusting true while the user is in the middle of an edit
     */
    public void setValueIsAdjusting(boolean adjusting) {
        if (adjusting == valueIsAdjusting) return;
        valueIsAdjusting = adjusting;
        fireStateChanged();
    }

    /**
     * Calls {@code l} after every change of the TF or of the adjusting flag, on the thread that made it.
     * @param l the listener, not null
     */
    public void addChangeListener(ChangeListener l) {
        listeners.add(Objects.requireNonNull(l, "listener"));
    }

    /**
     * Stops calling {@code l}.
     * @param l a listener added before
     */
    public void removeChangeListener(ChangeListener l) {
        listeners.remove(l);
    }

    /** Tells the listeners in the order they were added, over a copy, so that a listener may add or remove one. */
    private void fireStateChanged() {
        ChangeEvent event = new ChangeEvent(this);
        for (ChangeListener l : List.copyOf(listeners)) l.stateChanged(event);
    }
}
