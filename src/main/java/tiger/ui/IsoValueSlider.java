package tiger.ui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Point;
import java.awt.RenderingHints;
import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.geom.Path2D;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JComponent;
import javax.swing.event.ChangeEvent;
import javax.swing.event.ChangeListener;
import tiger.render.IsoSurface;

/**
 * The iso scheme's surfaces as thumbs over the volume's histogram: each thumb stands at its iso-value (normalized,
 * 0 at the left, 1 at the right) in its surface's colour, with a line up through the histogram, so that a surface
 * can be put on the peak or the edge of a material. One to {@link IsoSurface#MAX_SURFACES} surfaces.
 *
 * <p><b>Mouse:</b> drag a thumb sideways to move it (one adjusting gesture, from press to release); double-click
 * where there is none to add a surface there. <b>Keyboard</b>, when focused: Left / Right move the selected thumb by
 * 0.01 (with Shift 0.001); Delete or Backspace removes it (the last one stays). Every change fires a change event,
 * with {@link #getValueIsAdjusting()} true during a drag. EDT only.
 *
 * @serial exclude
 */
final class IsoValueSlider extends JComponent {
    private static final long serialVersionUID = 1L;
    /** Room left and right so that thumbs at 0 and 1 can be grabbed, the thumbs' height, and how near grabs one. */
    private static final int INSET = 7, THUMB = 12, GRAB = 7;

    private final transient List<IsoSurface> surfaces = new ArrayList<>();
    private transient HistogramPainter histogram;
    private int selected;
    private boolean adjusting;

    /** A slider of {@code initial}'s surfaces, the first selected, no histogram yet. */
    IsoValueSlider(List<IsoSurface> initial) {
        setSurfaces(initial);
        setFocusable(true);
        setPreferredSize(new Dimension(300, 64));
        setName("isoValues");
        Mouse mouse = new Mouse();
        addMouseListener(mouse);
        addMouseMotionListener(mouse);
        addKeyListener(new Keys());
    }

    /** {@return the surfaces, in the order they were added} */
    List<IsoSurface> surfaces() {
        return List.copyOf(surfaces);
    }

    /**
     * Replaces the surfaces; fires a change.
     * @throws IllegalArgumentException for none or more than {@link IsoSurface#MAX_SURFACES}
     */
    void setSurfaces(List<IsoSurface> s) {
        if (s.isEmpty() || s.size() > IsoSurface.MAX_SURFACES) {
            throw new IllegalArgumentException(
                    "the iso scheme shows 1 to " + IsoSurface.MAX_SURFACES + " surfaces, got " + s.size());
        }
        surfaces.clear();
        surfaces.addAll(s);
        selected = Math.min(selected, s.size() - 1);
        changed();
    }

    /** Replaces surface {@code i}; fires a change. */
    void set(int i, IsoSurface s) {
        surfaces.set(i, s);
        changed();
    }

    int selectedIndex() {
        return selected;
    }

    /** Selects thumb {@code i}; fires a {@code "selectedIndex"} property change. */
    void select(int i) {
        int old = selected;
        selected = java.util.Objects.checkIndex(i, surfaces.size());
        firePropertyChange("selectedIndex", old, i);
        repaint();
    }

    /** Adds {@code s} and selects it, when there is room for one more; fires a change. */
    void addSurface(IsoSurface s) {
        if (surfaces.size() == IsoSurface.MAX_SURFACES) return;
        surfaces.add(s);
        changed();
        select(surfaces.size() - 1);
    }

    /** Removes surface {@code i} unless it is the last; fires a change. */
    void removeSurface(int i) {
        if (surfaces.size() == 1) return;
        surfaces.remove(i);
        selected = Math.min(selected, surfaces.size() - 1); // listeners of the change read the selected surface
        changed();
    }

    boolean getValueIsAdjusting() {
        return adjusting;
    }

    /** Shows {@code counts}, a histogram of normalized values over [0, 1], behind the thumbs; null shows none. */
    void setHistogram(long[] counts) {
        histogram = counts == null ? null : new HistogramPainter(counts);
        repaint();
    }

    /**
     * Calls {@code l} after every change of the surfaces.
     * @param l the listener
     */
    void addChangeListener(ChangeListener l) {
        listenerList.add(ChangeListener.class, l);
    }

    /** {@return where a person grabs thumb {@code i}, in this component's coordinates} */
    Point thumbPoint(int i) {
        return new Point((int) Math.round(xOf(surfaces.get(i).value())), getHeight() - THUMB / 2);
    }

    private double xOf(double value) {
        return INSET + value * (getWidth() - 2 * INSET);
    }

    private double valueAt(int x) {
        return Math.max(0, Math.min(1, (x - INSET) / (double) Math.max(1, getWidth() - 2 * INSET)));
    }

    private void changed() {
        ChangeEvent e = new ChangeEvent(this);
        for (ChangeListener l : listenerList.getListeners(ChangeListener.class)) l.stateChanged(e);
        repaint();
    }

    private void move(int i, double value) {
        IsoSurface s = surfaces.get(i);
        set(i, new IsoSurface(Math.max(0, Math.min(1, value)), s.colour()));
    }

    @Override
    protected void paintComponent(Graphics g) {
        Graphics2D g2 = (Graphics2D) g.create();
        try {
            g2.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            int w = getWidth(), plot = getHeight() - THUMB;
            g2.setColor(EditorColors.plotBackground());
            g2.fillRect(INSET, 0, w - 2 * INSET, plot);
            if (histogram != null) {
                Graphics2D h = (Graphics2D) g2.create(INSET, 0, w - 2 * INSET, plot);
                histogram.paint(h, null, w - 2 * INSET, plot);
                h.dispose();
            }
            for (int i = 0; i < surfaces.size(); i++) {
                Color colour = RgbaColors.opaque(surfaces.get(i).colour());
                double x = xOf(surfaces.get(i).value());
                g2.setStroke(new BasicStroke(i == selected ? 2.5f : 1.5f));
                g2.setColor(EditorColors.halo());
                g2.draw(new java.awt.geom.Line2D.Double(x + 1, 0, x + 1, plot));
                g2.setColor(colour);
                g2.draw(new java.awt.geom.Line2D.Double(x, 0, x, plot));
                Path2D.Double thumb = new Path2D.Double();
                thumb.moveTo(x, plot);
                thumb.lineTo(x + THUMB / 2.0, plot + THUMB - 1);
                thumb.lineTo(x - THUMB / 2.0, plot + THUMB - 1);
                thumb.closePath();
                g2.fill(thumb);
                g2.setStroke(new BasicStroke(1f));
                g2.setColor(i == selected ? EditorColors.accent() : EditorColors.border());
                g2.draw(thumb);
            }
        } finally {
            g2.dispose();
        }
    }

    /** The thumb nearest to {@code x} within grabbing distance, or −1. */
    private int thumbAt(int x) {
        int best = -1;
        double bestDistance = GRAB;
        for (int i = 0; i < surfaces.size(); i++) {
            double d = Math.abs(xOf(surfaces.get(i).value()) - x);
            if (d <= bestDistance) {
                best = i;
                bestDistance = d;
            }
        }
        return best;
    }

    private final class Mouse extends MouseAdapter {
        private int grabbedOffset;

        @Override
        public void mousePressed(MouseEvent e) {
            requestFocusInWindow();
            int i = thumbAt(e.getX());
            if (i < 0) return;
            select(i);
            grabbedOffset = (int) Math.round(xOf(surfaces.get(i).value())) - e.getX();
            adjusting = true;
        }

        @Override
        public void mouseDragged(MouseEvent e) {
            if (adjusting) move(selected, valueAt(e.getX() + grabbedOffset));
        }

        @Override
        public void mouseReleased(MouseEvent e) {
            if (!adjusting) return;
            adjusting = false;
            changed(); // the gesture's end, for listeners that wait for it
        }

        @Override
        public void mouseClicked(MouseEvent e) {
            if (e.getClickCount() == 2 && thumbAt(e.getX()) < 0) {
                IsoSurface like = surfaces.get(selected);
                addSurface(new IsoSurface(valueAt(e.getX()), like.colour()));
            }
        }
    }

    private final class Keys extends KeyAdapter {
        @Override
        public void keyPressed(KeyEvent e) {
            double step = e.isShiftDown() ? 0.001 : 0.01;
            switch (e.getKeyCode()) {
                case KeyEvent.VK_LEFT -> move(selected, surfaces.get(selected).value() - step);
                case KeyEvent.VK_RIGHT -> move(selected, surfaces.get(selected).value() + step);
                case KeyEvent.VK_DELETE, KeyEvent.VK_BACK_SPACE -> removeSurface(selected);
                default -> {
                    return;
                }
            }
            e.consume();
        }
    }
}
