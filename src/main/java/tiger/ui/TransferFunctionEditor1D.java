package tiger.ui;

import javax.swing.JPanel;
import tiger.tf.TransferFunction1D;
import tiger.volume.ValueRange;

/**
 * The 1D transfer-function editor: a {@link GradientSlider} with the volume's histogram behind its opacity curve
 * on a log scale, where the thumbs belong, and the selected thumb in numbers beneath it.
 *
 * @serial exclude
 */
public class TransferFunctionEditor1D extends JPanel {
    private final GradientSlider slider;

    /**
     * An editor of {@code model}'s 1D TF: a gradient slider with an inspector of its selected thumb; on the EDT.
     * @param model the TF edited
     */
    public TransferFunctionEditor1D(TransferFunctionModel<TransferFunction1D> model) {
        slider = new GradientSlider(model);
        slider.setName("gradientSlider");
        TransferFunctionEditor.layOutPart(this, null, slider, new ThumbInspector(slider));
    }

    /** {@return the gradient slider that shows and edits the TF} */
    public GradientSlider getSlider() {
        return slider;
    }

    /**
     * Shows the volume's histogram behind the curve: {@code counts[i]} voxels have normalized values in
     * {@code [i/n, (i+1)/n)}; null or empty shows none.
     * @param counts the voxel counts, {@code n} bins, or null
     */
    public void setHistogram(long[] counts) {
        slider.setBackdrop(counts == null || counts.length == 0 ? null : new HistogramPainter(counts));
    }

    /**
     * Sets the data values normalized 0 and 1 stand for, in which values are shown.
     * @param range the data range
     */
    public void setDataRange(ValueRange range) {
        slider.setDataRange(range);
    }
}
