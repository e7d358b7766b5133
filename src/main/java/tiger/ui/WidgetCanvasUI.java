package tiger.ui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Cursor;
import java.awt.Dimension;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Insets;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.geom.AffineTransform;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Locale;
import javax.swing.ActionMap;
import javax.swing.InputMap;
import javax.swing.JComponent;
import javax.swing.KeyStroke;
import javax.swing.LookAndFeel;
import javax.swing.SwingUtilities;
import javax.swing.plaf.ComponentUI;
import tiger.math.Rgba;
import tiger.tf.RectangleWidget;
import tiger.tf.TransferFunction2D;
import tiger.tf.TriangleWidget;
import tiger.tf.Widget;
import tiger.ui.WidgetCanvas.Tool;

/**
 * Paints a {@link WidgetCanvas} and turns its mouse and keyboard input into edits of its model; the gestures are
 * listed on {@link WidgetCanvas}. The plot shows the histogram, the TF baked over it, the axes in data units and
 * normalized gradient magnitude, and the widgets' outlines, the selected one on top with its handles.
 */
final class WidgetCanvasUI extends ComponentUI {
    private static final Insets PLOT_MARGIN = new Insets(10, 48, 34, 14);
    private static final int HANDLE_HALF_SIZE = 4;
    private static final int PICK_DISTANCE = 6;
    private static final double STEP = 0.01, FINE_STEP = 0.001;
    private static final double NEW_OPACITY = 0.6, NEW_SOFTNESS = 0.3;
    private static final Color[] NEW_COLOURS = {
        new Color(0xff9a4d),
        new Color(0x59b8ff),
        new Color(0x7ee07e),
        new Color(0xff6fb0),
        new Color(0xffe066),
        new Color(0xb18cff)
    };

    private WidgetCanvas canvas;
    private final Mouse mouse = new Mouse();
    private final Backbuffer buffer = new Backbuffer();
    /** The TF baked at a quarter of the plot's pixels, kept until the TF or the plot's size changes. */
    private TransferFunction2D bakedSource;

    private BufferedImage baked;

    /**
     * The UI factory for a {@link WidgetCanvas}.
     * @param c the canvas
     * @return a new UI delegate
     */
    public static WidgetCanvasUI createUI(JComponent c) {
        return new WidgetCanvasUI();
    }

    @Override
    public void installUI(JComponent c) {
        canvas = (WidgetCanvas) c;
        LookAndFeel.installProperty(c, "opaque", true); // the back buffer fills every pixel
        Actions.installEditorInput(canvas, mouse, this::bindKeys);
    }

    @Override
    public void uninstallUI(JComponent c) {
        Actions.uninstallEditorInput(canvas, mouse);
        canvas = null;
        bakedSource = null;
    }

    @Override
    public Dimension getPreferredSize(JComponent c) {
        return new Dimension(480, 320);
    }

    @Override
    public Dimension getMinimumSize(JComponent c) {
        return new Dimension(200, 150);
    }

    /** The pixel of plot point (value, gradient), for tests that act as a user would. */
    Point pixelOf(double value, double gradient) {
        Point2D p = toPixels().transform(new Point2D.Double(value, gradient), null);
        return new Point((int) Math.round(p.getX()), (int) Math.round(p.getY()));
    }

    /** Edits widget {@code index}'s colour and opacity in the chooser dialog, as one edit. */
    void editColour(int index) {
        TransferFunction2D start = canvas.getModel().getValue();
        Widget w = start.widgets().get(index);
        RgbaChooser.edit(
                canvas,
                "Widget colour and opacity",
                canvas.getModel(),
                w.colour(),
                c -> start.withWidget(index, w.withColour(c)));
    }

    /** Removes the selected widget, if any. */
    void removeSelected() {
        int removed = canvas.getSelectedIndex();
        if (removed < 0) return;
        canvas.setSelectedIndex(-1);
        canvas.getModel().setValue(canvas.getModel().getValue().withoutWidget(removed));
    }

    private List<Widget> widgets() {
        return canvas.getModel().getValue().widgets();
    }

    // ---- geometry ----

    private Rectangle plot() {
        Insets in = canvas.getInsets();
        return new Rectangle(
                in.left + PLOT_MARGIN.left,
                in.top + PLOT_MARGIN.top,
                Math.max(1, canvas.getWidth() - in.left - in.right - PLOT_MARGIN.left - PLOT_MARGIN.right),
                Math.max(1, canvas.getHeight() - in.top - in.bottom - PLOT_MARGIN.top - PLOT_MARGIN.bottom));
    }

    /** (value, gradient) to pixels: value 0..1 across the plot, gradient 0..1 up it. */
    private AffineTransform toPixels() {
        Rectangle plot = plot();
        AffineTransform t = AffineTransform.getTranslateInstance(plot.x, plot.y + plot.height);
        t.scale(plot.width, -plot.height);
        return t;
    }

    /** The plot point under pixel {@code p}, clamped into the plot. */
    private Point2D.Double plotPoint(Point p) {
        Rectangle plot = plot();
        return new Point2D.Double(
                DataValues.clampNormalized((p.x - plot.x) / (double) plot.width),
                DataValues.clampNormalized((plot.y + plot.height - p.y) / (double) plot.height));
    }

    /** A widget index and, if a handle was hit, its index (else −1, the body). */
    private record Hit(int index, int handle) {}

    /** The selected widget's handle under {@code p}, else the topmost widget there, else null. */
    private Hit hitTest(Point p) {
        AffineTransform t = toPixels();
        if (canvas.getSelectedIndex() >= 0) {
            List<Point2D> handles = widgets().get(canvas.getSelectedIndex()).handles();
            for (int h = 0; h < handles.size(); h++) {
                if (t.transform(handles.get(h), null).distance(p) <= PICK_DISTANCE)
                    return new Hit(canvas.getSelectedIndex(), h);
            }
        }
        for (int i = widgets().size() - 1; i >= 0; i--) {
            Shape outline = t.createTransformedShape(widgets().get(i).outline());
            if (outline.contains(p)
                    || new BasicStroke(2 * PICK_DISTANCE)
                            .createStrokedShape(outline)
                            .contains(p)) return new Hit(i, -1);
        }
        return null;
    }

    /** {@code w} moved by (dv, dg), but no further than keeps it inside the plot if it was inside. */
    private static Widget movedWithin(Widget w, double dv, double dg) {
        Rectangle2D b = w.outline().getBounds2D();
        double v = Math.max(Math.min(0, -b.getMinX()), Math.min(Math.max(0, 1 - b.getMaxX()), dv));
        double g = Math.max(Math.min(0, -b.getMinY()), Math.min(Math.max(0, 1 - b.getMaxY()), dg));
        return w.translated(v, g);
    }

    private Rgba newColour() {
        return RgbaColors.of(NEW_COLOURS[widgets().size() % NEW_COLOURS.length], NEW_OPACITY);
    }

    /** What a click with a drawing tool makes: a widget of default size at {@code p}. */
    private Widget defaultWidget(Tool drawing, Point2D p, Rgba colour) {
        if (drawing == Tool.TRIANGLE) return new TriangleWidget(p.getX(), 0.2, 1, colour, NEW_SOFTNESS);
        return RectangleWidget.spanning(
                p.getX() - 0.08, p.getY() - 0.15, p.getX() + 0.08, p.getY() + 0.15, colour, NEW_SOFTNESS);
    }

    // ---- painting ----

    /** Paints into the {@link Backbuffer}, within the clip, and shows it in one blit. */
    @Override
    public void paint(Graphics graphics, JComponent c) {
        Graphics2D target = (Graphics2D) graphics;
        Graphics2D g = buffer.begin(target, c);
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        Rectangle plot = plot();
        g.setColor(EditorColors.plotBackground());
        g.fill(plot);
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        if (canvas.getHistogram() != null)
            g.drawImage(canvas.getHistogram(), plot.x, plot.y, plot.width, plot.height, null);
        g.drawImage(baked(plot), plot.x, plot.y, plot.width, plot.height, null);
        paintAxes(g, plot);
        paintWidgets(g);
        if (widgets().isEmpty()) paintHint(g, plot);
        g.dispose();
        buffer.show(target, c);
    }

    private BufferedImage baked(Rectangle plot) {
        int w = Math.max(1, plot.width / 2), h = Math.max(1, plot.height / 2);
        TransferFunction2D tf = canvas.getModel().getValue();
        if (tf == bakedSource && baked.getWidth() == w && baked.getHeight() == h) return baked;
        float[] texels = tf.bake(w, h).texels();
        baked = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        for (int row = 0; row < h; row++) {
            for (int x = 0; x < w; x++) {
                int at = (row * w + x) * 4;
                baked.setRGB(
                        x, h - 1 - row, RgbaColors.argb(texels[at], texels[at + 1], texels[at + 2], texels[at + 3]));
            }
        }
        bakedSource = tf;
        return baked;
    }

    private void paintAxes(Graphics2D g, Rectangle plot) {
        g.setFont(canvas.getFont().deriveFont(11f));
        FontMetrics fm = g.getFontMetrics();
        for (int k = 0; k <= 4; k++) {
            double t = k / 4.0;
            int x = plot.x + (int) Math.round(t * plot.width),
                    y = plot.y + plot.height - (int) Math.round(t * plot.height);
            g.setColor(EditorColors.grid());
            g.drawLine(x, plot.y, x, plot.y + plot.height);
            g.drawLine(plot.x, y, plot.x + plot.width, y);
            g.setColor(EditorColors.foreground());
            String value = DataValues.format(canvas.getDataRange(), t);
            g.drawString(
                    value,
                    Math.max(0, Math.min(canvas.getWidth() - fm.stringWidth(value), x - fm.stringWidth(value) / 2)),
                    plot.y + plot.height + fm.getAscent() + 3);
            String gradient = String.format(Locale.ROOT, "%.2f", t);
            g.drawString(gradient, plot.x - fm.stringWidth(gradient) - 5, y + fm.getAscent() / 2 - 1);
        }
        String across = "value";
        g.drawString(
                across,
                plot.x + (plot.width - fm.stringWidth(across)) / 2,
                plot.y + plot.height + 2 * fm.getHeight() + 2);
        Graphics2D rotated = (Graphics2D) g.create();
        rotated.rotate(-Math.PI / 2);
        String up = "gradient magnitude";
        rotated.drawString(up, -(plot.y + (plot.height + fm.stringWidth(up)) / 2), plot.x - 34);
        rotated.dispose();
        g.setColor(EditorColors.border());
        g.draw(plot);
    }

    private void paintWidgets(Graphics2D g) {
        AffineTransform t = toPixels();
        List<Widget> widgets = widgets();
        for (int i = 0; i < widgets.size(); i++)
            if (i != canvas.getSelectedIndex()) paintWidget(g, t, widgets.get(i), false);
        if (canvas.getSelectedIndex() >= 0) paintWidget(g, t, widgets.get(canvas.getSelectedIndex()), true);
    }

    private void paintWidget(Graphics2D g, AffineTransform t, Widget w, boolean selected) {
        Shape outline = t.createTransformedShape(w.outline());
        g.setStroke(new BasicStroke(selected ? 4.5f : 3.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.setColor(EditorColors.halo());
        g.draw(outline);
        g.setStroke(new BasicStroke(selected ? 2f : 1.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.setColor(selected ? Color.WHITE : RgbaColors.opaque(w.colour()));
        g.draw(outline);
        if (!selected) return;
        g.setStroke(new BasicStroke(1));
        for (Point2D h : w.handles()) {
            Point2D p = t.transform(h, null);
            Rectangle2D square = new Rectangle2D.Double(
                    p.getX() - HANDLE_HALF_SIZE,
                    p.getY() - HANDLE_HALF_SIZE,
                    2 * HANDLE_HALF_SIZE,
                    2 * HANDLE_HALF_SIZE);
            g.setColor(EditorColors.accent());
            g.fill(square);
            g.setColor(Color.WHITE);
            g.draw(square);
        }
    }

    private void paintHint(Graphics2D g, Rectangle plot) {
        String hint = "Pick Rectangle or Triangle above, then drag here to add a widget";
        FontMetrics fm = g.getFontMetrics();
        g.setColor(EditorColors.foreground());
        g.drawString(hint, plot.x + (plot.width - fm.stringWidth(hint)) / 2, plot.y + plot.height / 2);
    }

    // ---- input ----

    private void bindKeys(InputMap keys, ActionMap actions) {
        int shift = InputEvent.SHIFT_DOWN_MASK;
        Actions.bind(keys, actions, "nextWidget", () -> selectAlong(1), KeyStroke.getKeyStroke(KeyEvent.VK_TAB, 0));
        Actions.bind(
                keys, actions, "previousWidget", () -> selectAlong(-1), KeyStroke.getKeyStroke(KeyEvent.VK_TAB, shift));
        Actions.bind(keys, actions, "moveLeft", () -> nudge(-STEP, 0), KeyStroke.getKeyStroke(KeyEvent.VK_LEFT, 0));
        Actions.bind(keys, actions, "moveRight", () -> nudge(STEP, 0), KeyStroke.getKeyStroke(KeyEvent.VK_RIGHT, 0));
        Actions.bind(keys, actions, "moveUp", () -> nudge(0, STEP), KeyStroke.getKeyStroke(KeyEvent.VK_UP, 0));
        Actions.bind(keys, actions, "moveDown", () -> nudge(0, -STEP), KeyStroke.getKeyStroke(KeyEvent.VK_DOWN, 0));
        Actions.bind(
                keys,
                actions,
                "moveLeftFine",
                () -> nudge(-FINE_STEP, 0),
                KeyStroke.getKeyStroke(KeyEvent.VK_LEFT, shift));
        Actions.bind(
                keys,
                actions,
                "moveRightFine",
                () -> nudge(FINE_STEP, 0),
                KeyStroke.getKeyStroke(KeyEvent.VK_RIGHT, shift));
        Actions.bind(
                keys, actions, "moveUpFine", () -> nudge(0, FINE_STEP), KeyStroke.getKeyStroke(KeyEvent.VK_UP, shift));
        Actions.bind(
                keys,
                actions,
                "moveDownFine",
                () -> nudge(0, -FINE_STEP),
                KeyStroke.getKeyStroke(KeyEvent.VK_DOWN, shift));
        Actions.bind(
                keys,
                actions,
                "removeWidget",
                this::removeSelected,
                KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, 0),
                KeyStroke.getKeyStroke(KeyEvent.VK_BACK_SPACE, 0));
        Actions.bind(
                keys,
                actions,
                "editColour",
                () -> {
                    if (canvas.getSelectedIndex() >= 0) editColour(canvas.getSelectedIndex());
                },
                KeyStroke.getKeyStroke(KeyEvent.VK_ENTER, 0));
        Actions.bind(
                keys,
                actions,
                "escape",
                () -> {
                    if (canvas.getTool() != Tool.SELECT) canvas.setTool(Tool.SELECT);
                    else canvas.setSelectedIndex(-1);
                },
                KeyStroke.getKeyStroke(KeyEvent.VK_ESCAPE, 0));
    }

    private void selectAlong(int step) {
        int n = widgets().size();
        if (n == 0) return;
        canvas.setSelectedIndex(
                canvas.getSelectedIndex() < 0
                        ? (step > 0 ? 0 : n - 1)
                        : Math.floorMod(canvas.getSelectedIndex() + step, n));
    }

    private void nudge(double dv, double dg) {
        if (canvas.getSelectedIndex() < 0) return;
        TransferFunction2D tf = canvas.getModel().getValue();
        canvas.getModel()
                .setValue(tf.withWidget(
                        canvas.getSelectedIndex(), movedWithin(tf.widgets().get(canvas.getSelectedIndex()), dv, dg)));
    }

    /** The mouse: one gesture at a time, applied to the TF as it was when the gesture began. */
    private final class Mouse extends MouseAdapter {
        private Drag drag;

        @Override
        public void mousePressed(MouseEvent e) {
            if (!SwingUtilities.isLeftMouseButton(e)) return;
            canvas.requestFocusInWindow();
            if (e.getClickCount() > 1) return;
            TransferFunction2D tf = canvas.getModel().getValue();
            Point2D.Double p = plotPoint(e.getPoint());
            if (canvas.getTool() == Tool.SELECT) {
                Hit hit = hitTest(e.getPoint());
                canvas.setSelectedIndex(hit == null ? -1 : hit.index);
                if (hit == null) return;
                canvas.getModel().setValueIsAdjusting(true);
                drag = new Drag(tf, tf, hit.index, hit.handle, p, null);
                return;
            }
            Rgba colour = newColour();
            Widget seed = canvas.getTool() == Tool.TRIANGLE
                    ? new TriangleWidget(p.x, 0, 0, colour, NEW_SOFTNESS)
                    : new RectangleWidget(p.x, p.y, p.x, p.y, colour, NEW_SOFTNESS);
            TransferFunction2D drawn = tf.withAddedWidget(seed);
            canvas.getModel().setValue(drawn, true);
            canvas.setSelectedIndex(drawn.widgets().size() - 1);
            int corner = canvas.getTool() == Tool.TRIANGLE ? 1 : 2;
            drag = new Drag(tf, drawn, drawn.widgets().size() - 1, corner, p, canvas.getTool());
        }

        @Override
        public void mouseDragged(MouseEvent e) {
            if (drag == null) return;
            Point2D.Double p = plotPoint(e.getPoint());
            Widget w = drag.start.widgets().get(drag.index);
            Widget changed = drag.handle < 0
                    ? movedWithin(w, p.x - drag.grab.x, p.y - drag.grab.y)
                    : w.withHandle(drag.handle, p.x, p.y);
            canvas.getModel().setValue(drag.start.withWidget(drag.index, changed));
        }

        @Override
        public void mouseReleased(MouseEvent e) {
            if (drag == null) return;
            if (drag.drawing != null) {
                Widget drawn = widgets().get(drag.index);
                Rectangle bounds =
                        toPixels().createTransformedShape(drawn.outline()).getBounds();
                if (bounds.width < 3 || bounds.height < 3) {
                    canvas.getModel()
                            .setValue(drag.before.withAddedWidget(
                                    defaultWidget(drag.drawing, drag.grab, drawn.colour())));
                }
                canvas.setTool(Tool.SELECT);
            }
            drag = null;
            canvas.getModel().setValueIsAdjusting(false);
        }

        @Override
        public void mouseClicked(MouseEvent e) {
            if (!SwingUtilities.isLeftMouseButton(e) || e.getClickCount() != 2 || canvas.getTool() != Tool.SELECT)
                return;
            Hit hit = hitTest(e.getPoint());
            if (hit != null) SwingUtilities.invokeLater(() -> editColour(hit.index));
        }

        @Override
        public void mouseMoved(MouseEvent e) {
            Point2D.Double p = plotPoint(e.getPoint());
            Rgba c = canvas.getModel().getValue().evaluate(p.x, p.y);
            canvas.setToolTipText(String.format(
                    Locale.ROOT,
                    "Value %s · gradient %.3f · opacity %.3f",
                    DataValues.format(canvas.getDataRange(), p.x),
                    p.y,
                    c.a()));
            if (canvas.getTool() != Tool.SELECT) return;
            Hit hit = hitTest(e.getPoint());
            int cursor = hit == null
                    ? Cursor.DEFAULT_CURSOR
                    : hit.handle >= 0 ? Cursor.CROSSHAIR_CURSOR : Cursor.MOVE_CURSOR;
            canvas.setCursor(Cursor.getPredefinedCursor(cursor));
        }
    }

    /**
     * A gesture on widget {@code index}: {@code before} is the TF before the press, {@code start} the one the drag
     * applies to (with the widget being drawn, if any), {@code handle} the handle dragged or −1 to move the whole
     * widget from where it was grabbed, and {@code drawing} the tool drawing it, or null.
     */
    private record Drag(
            TransferFunction2D before,
            TransferFunction2D start,
            int index,
            int handle,
            Point2D.Double grab,
            Tool drawing) {}
}
