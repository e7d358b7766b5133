package tiger.ui;

import java.awt.Component;
import java.util.function.Function;
import javax.swing.DefaultListCellRenderer;
import javax.swing.JList;

/**
 * A combo box's cells showing each item of {@code T} by a label of its own instead of its {@code toString}.
 *
 * @param <T> the type of the items
 * @serial exclude
 */
final class LabelRenderer<T> extends DefaultListCellRenderer {
    private static final long serialVersionUID = 1L;

    private final transient Class<T> type;
    private final transient Function<? super T, String> label;

    /**
     * @param type the items' type
     * @param label an item's label
     */
    LabelRenderer(Class<T> type, Function<? super T, String> label) {
        this.type = type;
        this.label = label;
    }

    @Override
    public Component getListCellRendererComponent(
            JList<?> list, Object value, int index, boolean selected, boolean focus) {
        String text = type.isInstance(value) ? label.apply(type.cast(value)) : String.valueOf(value);
        return super.getListCellRendererComponent(list, text, index, selected, focus);
    }
}
