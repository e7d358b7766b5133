package tiger.ui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.FlowLayout;
import java.util.ArrayList;
import java.util.List;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JColorChooser;
import javax.swing.JPanel;
import javax.swing.event.ChangeEvent;
import javax.swing.event.ChangeListener;
import tiger.math.Rgba;
import tiger.render.IsoSurface;

/**
 * The iso scheme's surfaces (docs/rendering.md section 5): their values as thumbs over the volume's histogram
 * ({@link IsoValueSlider}), and for the selected one its colour and opacity; Add puts a new surface in the widest gap
 * between the others, up to {@link IsoSurface#MAX_SURFACES}; Remove takes the selected one away (one stays). Every
 * edit fires a change event, with {@link #getValueIsAdjusting()} while a thumb or the opacity is dragged. EDT only.
 *
 * @serial exclude
 */
final class IsoSurfacePanel extends JPanel {
    private static final long serialVersionUID = 1L;
    /** The colours of the first, second, ... surface: ivory bone, then a warm, a cool and a green tint. */
    private static final Rgba[] COLOURS = {
        new Rgba(1, 0.9, 0.75, 1),
        new Rgba(0.95, 0.55, 0.4, 0.5),
        new Rgba(0.45, 0.65, 0.95, 0.5),
        new Rgba(0.55, 0.9, 0.5, 0.5)
    };

    private final IsoValueSlider values = new IsoValueSlider(List.of(new IsoSurface(0.5, COLOURS[0])));
    private final FloatSlider opacity = new FloatSlider(0, 1, 1);
    private final JButton add = new JButton("Add"), remove = new JButton("Remove"), colour = new JButton("Colour...");
    /** Set while the opacity slider is made to show the selected surface, so that it writes nothing back. */
    private boolean showingSelection;

    /** One surface at ½, ivory and opaque. */
    IsoSurfacePanel() {
        super(new BorderLayout(0, 4));
        setBorder(BorderFactory.createTitledBorder("Isosurfaces over the histogram"));
        values.setToolTipText("drag a thumb to move its surface; double-click to add one; Delete removes the selected");
        opacity.setName("isoOpacity");
        add.setName("isoAdd");
        remove.setName("isoRemove");
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
        buttons.add(add);
        buttons.add(remove);
        buttons.add(colour);
        JPanel below = new JPanel(new BorderLayout());
        below.add(ViewerFrame.row("Opacity", opacity), BorderLayout.CENTER);
        below.add(buttons, BorderLayout.SOUTH);
        add(values, BorderLayout.CENTER);
        add(below, BorderLayout.SOUTH);
        values.addChangeListener(e -> {
            showSelection();
            fire();
        });
        values.addPropertyChangeListener("selectedIndex", e -> showSelection());
        opacity.addChangeListener(e -> {
            if (showingSelection) return;
            int i = values.selectedIndex();
            IsoSurface was = values.surfaces().get(i);
            values.set(i, new IsoSurface(was.value(), RgbaColors.withAlpha(was.colour(), opacity.getValue())));
        });
        add.addActionListener(e -> values.addSurface(
                new IsoSurface(widestGap(), COLOURS[values.surfaces().size()])));
        remove.addActionListener(e -> values.removeSurface(values.selectedIndex()));
        colour.addActionListener(e -> chooseColour());
        showSelection();
    }

    /** {@return the surfaces, as the iso scheme renders them} */
    List<IsoSurface> isoSurfaces() {
        return values.surfaces();
    }

    /** {@return whether a thumb or the opacity is being dragged} */
    boolean getValueIsAdjusting() {
        return values.getValueIsAdjusting() || opacity.getValueIsAdjusting();
    }

    /**
     * Shows {@code counts}, the volume's histogram of normalized values, behind the thumbs; null shows none.
     * @param counts the histogram's bins over [0, 1], or null
     */
    void setHistogram(long[] counts) {
        values.setHistogram(counts);
    }

    /**
     * Calls {@code l} after every edit.
     * @param l the listener
     */
    void addChangeListener(ChangeListener l) {
        listenerList.add(ChangeListener.class, l);
    }

    IsoValueSlider slider() {
        return values;
    }

    private void fire() {
        ChangeEvent e = new ChangeEvent(this);
        for (ChangeListener l : listenerList.getListeners(ChangeListener.class)) l.stateChanged(e);
    }

    /** The opacity slider and the buttons follow the selected surface and the count. */
    private void showSelection() {
        showingSelection = true;
        try {
            opacity.setValue(
                    values.surfaces().get(values.selectedIndex()).colour().a());
        } finally {
            showingSelection = false;
        }
        add.setEnabled(values.surfaces().size() < IsoSurface.MAX_SURFACES);
        remove.setEnabled(values.surfaces().size() > 1);
    }

    /** The middle of the widest gap between the surfaces' values and the ends 0 and 1. */
    private double widestGap() {
        List<Double> at = new ArrayList<>(List.of(0.0, 1.0));
        for (IsoSurface s : values.surfaces()) at.add(s.value());
        at.sort(null);
        int widest = 0;
        for (int i = 1; i + 1 < at.size(); i++)
            if (at.get(i + 1) - at.get(i) > at.get(widest + 1) - at.get(widest)) widest = i;
        return (at.get(widest) + at.get(widest + 1)) / 2;
    }

    private void chooseColour() {
        int i = values.selectedIndex();
        IsoSurface s = values.surfaces().get(i);
        Color chosen = JColorChooser.showDialog(this, "Isosurface colour", RgbaColors.opaque(s.colour()));
        if (chosen != null)
            values.set(
                    i,
                    new IsoSurface(s.value(), RgbaColors.of(chosen, s.colour().a())));
    }
}
