package tiger.ui;

import java.util.Objects;
import javax.swing.JComponent;
import javax.swing.Painter;
import javax.swing.ToolTipManager;
import tiger.tf.TransferFunction1D;
import tiger.volume.ValueRange;

/**
 * A multi-thumb gradient slider editing a {@link TransferFunction1D}: each thumb is a control point with a colour
 * and an opacity, and between thumbs the colour is interpolated linearly, as the TF is. The TF lives in a
 * {@link TransferFunctionModel}; this component keeps only view state — the selected thumb, the data range its
 * tooltips speak in, a backdrop — and its {@link GradientSliderUI} paints it and turns input into model edits.
 * Each gesture is one transaction: the model is adjusting from press to release and the value at release is one
 * undoable edit.
 *
 * <p><b>Mouse.</b>
 * <ul>
 *   <li>Click where there is no thumb: add one there with the colour the TF has there; in the curve area above the
 *       colour strip its opacity is the height clicked. Keep the button down to drag it on.</li>
 *   <li>Drag a thumb (the pointer under the strip) sideways to move it. Drag it far above or below the slider to
 *       remove it: it vanishes while out there and comes back if dragged back in.</li>
 *   <li>Drag a thumb's dot on the opacity curve to move it and set its opacity at once.</li>
 *   <li>Double-click a thumb or its dot to edit its colour and opacity.</li>
 *   <li>Hover for the value under the pointer in data units, and the TF there.</li>
 * </ul>
 *
 * <p><b>Keyboard</b>, when focused:
 * <ul>
 *   <li>Tab / Shift+Tab: select the next / previous thumb along the slider; Home / End: the first / last.</li>
 *   <li>Left / Right: move the selected thumb by 1% of the range, with Shift by 0.1%.</li>
 *   <li>Up / Down: raise / lower its opacity by 0.05, with Shift by 0.01.</li>
 *   <li>Delete or Backspace: remove it. Insert: add a thumb halfway to its neighbour.</li>
 *   <li>Enter or Space: edit its colour and opacity.</li>
 *   <li>Ctrl+Tab / Ctrl+Shift+Tab: move the focus on, as Tab does elsewhere.</li>
 * </ul>
 * The last thumb stays: a TF needs one. EDT only.
 *
 * @serial exclude
 */
public class GradientSlider extends JComponent {
    private final TransferFunctionModel<TransferFunction1D> model;
    private int selectedIndex = -1;
    private ValueRange dataRange = new ValueRange(0, 1);
    private Painter<? super GradientSlider> backdrop;

    /**
     * A slider showing and editing {@code model}'s 1D TF, no thumb selected; on the EDT.
     * @param model the TF edited
     */
    public GradientSlider(TransferFunctionModel<TransferFunction1D> model) {
        this.model = Objects.requireNonNull(model, "model");
        model.addChangeListener(e -> modelChanged());
        setFocusable(true);
        ToolTipManager.sharedInstance().registerComponent(this);
        updateUI();
    }

    /** {@return the model of the TF shown and edited} */
    public TransferFunctionModel<TransferFunction1D> getModel() {
        return model;
    }

    /** {@return the index (in the TF's list) of the selected thumb, or −1 for none} */
    public int getSelectedIndex() {
        return selectedIndex;
    }

    /**
     * Selects a thumb, or none with −1; fires a {@code "selectedIndex"} property change.
     * @param index the thumb's index in the TF's list, or −1
     */
    public void setSelectedIndex(int index) {
        if (index < -1 || index >= model.getValue().size()) {
            throw new IndexOutOfBoundsException(
                    "thumb " + index + " of " + model.getValue().size());
        }
        int old = selectedIndex;
        if (old == index) return;
        selectedIndex = index;
        firePropertyChange("selectedIndex", old, index);
        repaint();
    }

    /** {@return the data values that normalized 0 and 1 stand for, in which tooltips give values; default [0, 1]} */
    public ValueRange getDataRange() {
        return dataRange;
    }

    /**
     * Sets the data values that normalized 0 and 1 stand for; fires a {@code "dataRange"} property change.
     * @param range the range, not null
     */
    public void setDataRange(ValueRange range) {
        ValueRange old = dataRange;
        dataRange = Objects.requireNonNull(range, "range");
        firePropertyChange("dataRange", old, range);
        repaint();
    }

    /** {@return what is painted behind the opacity curve, or null for nothing} */
    public Painter<? super GradientSlider> getBackdrop() {
        return backdrop;
    }

    /**
     * Sets what is painted behind the opacity curve, across the slider's value range (the 1D editor's histogram),
     * or null for nothing. The painter gets a graphics translated to the curve area and that area's size.
     * @param painter the painter, or null
     */
    public void setBackdrop(Painter<? super GradientSlider> painter) {
        backdrop = painter;
        repaint();
    }

    public GradientSliderUI getUI() {
        return (GradientSliderUI) ui;
    }

    /** The delegate is set directly, not looked up in UIManager: no look and feel knows this component. */
    @Override
    public void updateUI() {
        setUI(GradientSliderUI.createUI(this));
    }

    /**
     * Keeps the selection on a thumb that still exists when an edit or an undo removed thumbs; the delegate repaints
     * what the edit changed.
     */
    private void modelChanged() {
        int size = model.getValue().size();
        if (selectedIndex >= size) setSelectedIndex(size - 1);
    }
}
