package tiger.ui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Cursor;
import java.awt.Dimension;
import java.awt.Font;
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
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.RoundRectangle2D;
import java.awt.image.BufferedImage;
import java.awt.image.DataBufferInt;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import javax.swing.ActionMap;
import javax.swing.InputMap;
import javax.swing.JComponent;
import javax.swing.KeyStroke;
import javax.swing.LookAndFeel;
import javax.swing.Painter;
import javax.swing.SwingUtilities;
import javax.swing.event.ChangeListener;
import javax.swing.plaf.ComponentUI;
import tiger.math.Rgba;
import tiger.tf.ControlPoint;
import tiger.tf.TransferFunction1D;
import tiger.volume.ValueRange;

/**
 * Paints a {@link GradientSlider} and turns its mouse and keyboard input into edits of its model; the gestures are
 * listed on {@link GradientSlider}. From top to bottom the slider shows the curve area — the backdrop, the colour
 * of the TF filled up to its opacity, and the opacity curve with a dot per thumb, opacity 0 at the bottom and 1 at
 * the top — then the colour strip, the TF over a checkerboard, then the thumbs, pointers under the strip.
 */
public class GradientSliderUI extends ComponentUI {
    private static final int DOT_RADIUS = 5;
    private static final int THUMB_HALF_WIDTH = 6;
    private static final int THUMB_HEIGHT = 14;
    private static final int STRIP_HEIGHT = 20;
    private static final int GAP = 5;
    /** How far beyond the slider's top or bottom a dragged thumb must go to count as removed. */
    private static final int REMOVE_DISTANCE = 40;
    /** The opacity of the TF's colour filled under the opacity curve, so that the grid and backdrop show through. */
    private static final float FILL_OPACITY = 0.55f;

    private static final double STEP = 0.01, FINE_STEP = 0.001, OPACITY_STEP = 0.05, FINE_OPACITY_STEP = 0.01;

    private GradientSlider slider;
    private final Handler handler = new Handler();
    private final ChangeListener repainter = e -> repaintChange();
    private final Backbuffer buffer = new Backbuffer();
    /** The curve area's frame, backdrop and grid, which no edit of the TF changes, for {@link #backgroundKey}. */
    private BufferedImage background;

    private BackgroundKey backgroundKey;
    /**
     * The TF baked across the track, one texel per pixel column, kept until the TF or the layout changes: the texels,
     * the colour strip, and the curve area's fill under the opacity curve, written pixel by pixel (hundreds of
     * one-pixel antialiased rectangles cost a paint more than everything else in it).
     */
    private TransferFunction1D bakedSource;

    private float[] bakedTexels;
    private BufferedImage bakedStrip, bakedFill;

    /**
     * The UI factory Swing calls for a {@link GradientSlider}.
     * @param c the slider
     * @return a new UI delegate
     */
    public static GradientSliderUI createUI(JComponent c) {
        return new GradientSliderUI();
    }

    @Override
    public void installUI(JComponent c) {
        slider = (GradientSlider) c;
        LookAndFeel.installProperty(c, "opaque", true); // the back buffer fills every pixel
        slider.getModel().addChangeListener(repainter);
        Actions.installEditorInput(slider, handler, this::bindKeys);
    }

    @Override
    public void uninstallUI(JComponent c) {
        slider.getModel().removeChangeListener(repainter);
        Actions.uninstallEditorInput(slider, handler);
        slider = null;
        bakedSource = null;
        background = null;
        backgroundKey = null;
    }

    @Override
    public Dimension getPreferredSize(JComponent c) {
        return new Dimension(480, 150);
    }

    @Override
    public Dimension getMinimumSize(JComponent c) {
        return new Dimension(160, 90);
    }

    /** The centre of thumb {@code index}'s pointer, where a user grabs it to move it sideways. */
    Point thumbPoint(int index) {
        Layout l = layout();
        return new Point(l.x(tf().point(index).position()), (l.thumbTop + l.thumbBottom) / 2);
    }

    /** The centre of thumb {@code index}'s dot on the opacity curve. */
    Point dotPoint(int index) {
        Layout l = layout();
        ControlPoint p = tf().point(index);
        return new Point(l.x(p.position()), l.y(p.colour().a()));
    }

    /** The point of the colour strip at {@code position}. */
    Point stripPoint(double position) {
        Layout l = layout();
        return new Point(l.x(position), l.stripTop + STRIP_HEIGHT / 2);
    }

    // ---- painting ----

    /** Paints into the {@link Backbuffer}, within the clip, which after an edit is what {@link #repaintChange} asked. */
    @Override
    public void paint(Graphics graphics, JComponent c) {
        Graphics2D target = (Graphics2D) graphics;
        Graphics2D g = buffer.begin(target, c);
        antialias(g);
        Layout l = layout();
        TransferFunction1D tf = tf();
        bake(tf, l);
        paintCurveArea(g, l, tf);
        paintStrip(g, l);
        paintThumbs(g, l, tf);
        g.dispose();
        buffer.show(target, c);
    }

    private static void antialias(Graphics2D g) {
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
    }

    /**
     * After an edit, repaints the columns where the baked TF changed and around the thumbs that moved, not the whole
     * slider: a thumb drag changes the TF between its neighbours only. Compares with the TF baked last, which every
     * edit bakes here, so edits between two paints add up to the union of their areas in the repaint manager.
     */
    private void repaintChange() {
        Rectangle area = changedArea();
        if (area != null) slider.repaint(area);
    }

    /** The part of the slider that shows {@link #bakedSource} differently from the model's TF; null if none. */
    private Rectangle changedArea() {
        Layout l = layout();
        TransferFunction1D before = bakedSource, now = tf();
        float[] texels = bakedTexels;
        if (before == null || !bakedFor(l) || before.size() != now.size()) {
            return new Rectangle(0, 0, slider.getWidth(), slider.getHeight());
        }
        bake(now, l);
        int from = Integer.MAX_VALUE, to = Integer.MIN_VALUE;
        for (int x = 0; x < l.width; x++) {
            if (!Arrays.equals(texels, 4 * x, 4 * x + 4, bakedTexels, 4 * x, 4 * x + 4)) {
                from = Math.min(from, l.left + x);
                to = Math.max(to, l.left + x);
            }
        }
        for (int i = 0; i < now.size(); i++) {
            if (now.point(i).equals(before.point(i))) continue;
            for (ControlPoint p : List.of(before.point(i), now.point(i))) {
                from = Math.min(from, l.x(p.position()));
                to = Math.max(to, l.x(p.position()));
            }
        }
        if (from > to) return null;
        // a column's fill, the curve through it and any dot or thumb pointer drawn over it, with its outline
        int margin = DOT_RADIUS + 3 + 3;
        return new Rectangle(from - margin, 0, to - from + 2 * margin + 1, slider.getHeight());
    }

    private boolean bakedFor(Layout l) {
        return bakedStrip.getWidth() == l.width && bakedFill.getHeight() == fillHeight(l);
    }

    /** Rows from opacity 1 to opacity 0, both included. */
    private static int fillHeight(Layout l) {
        return l.y(0) - l.y(1) + 1;
    }

    private void bake(TransferFunction1D tf, Layout l) {
        if (tf == bakedSource && bakedFor(l)) return;
        int width = l.width, height = fillHeight(l);
        bakedTexels = tf.bake(width).texels();
        if (bakedStrip == null || !bakedFor(l)) { // each drag event bakes: reuse the images
            bakedStrip = new BufferedImage(width, 1, BufferedImage.TYPE_INT_ARGB);
            bakedFill = new BufferedImage(width, height, BufferedImage.TYPE_INT_ARGB);
        }
        int[] strip = ((DataBufferInt) bakedStrip.getRaster().getDataBuffer()).getData();
        int[] fill = ((DataBufferInt) bakedFill.getRaster().getDataBuffer()).getData();
        for (int x = 0; x < width; x++) {
            int at = 4 * x;
            float r = bakedTexels[at], g = bakedTexels[at + 1], b = bakedTexels[at + 2];
            strip[x] = RgbaColors.argb(r, g, b, bakedTexels[at + 3]);
            int colour = RgbaColors.argb(r, g, b, FILL_OPACITY);
            int top = l.y(bakedTexels[at + 3]) - l.y(1);
            for (int row = 0; row < height; row++) fill[row * width + x] = row < top ? 0 : colour;
        }
        bakedSource = tf;
    }

    private void paintCurveArea(Graphics2D g, Layout l, TransferFunction1D tf) {
        Rectangle box = l.curveBox;
        Shape frame = curveFrame(box);
        g.drawImage(background(g, l), box.x, box.y, box.width, box.height, null);
        Shape clip = g.getClip();
        g.clip(box); // a rectangle: Java2D clips each antialiased shape to a rounded one slowly
        g.drawImage(bakedFill, l.left, l.y(1), null);
        Path2D.Double curve = new Path2D.Double();
        int[] order = tf.indicesByPosition();
        curve.moveTo(l.left, l.y(tf.point(order[0]).colour().a()));
        for (int i : order)
            curve.lineTo(
                    l.xExact(tf.point(i).position()), l.y(tf.point(i).colour().a()));
        curve.lineTo(
                l.left + l.width, l.y(tf.point(order[order.length - 1]).colour().a()));
        g.setStroke(new BasicStroke(3.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.setColor(EditorColors.halo());
        g.draw(curve);
        g.setStroke(new BasicStroke(1.6f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.setColor(EditorColors.foreground());
        g.draw(curve);
        g.setClip(clip);
        g.setStroke(new BasicStroke(1));
        g.setColor(EditorColors.border());
        g.draw(frame);
        for (int i : paintOrder(order)) paintDot(g, l, tf.point(i), i == slider.getSelectedIndex());
    }

    private static Shape curveFrame(Rectangle box) {
        return new RoundRectangle2D.Float(box.x, box.y, box.width, box.height, 8, 8);
    }

    /** What the curve area's background depends on; the device scale, so that it stays sharp on a scaled screen. */
    private record BackgroundKey(
            Rectangle box,
            int left,
            int width,
            Painter<?> backdrop,
            ValueRange range,
            Font font,
            double sx,
            double sy) {}

    /**
     * The curve area's frame filled, the backdrop and the grid, in device pixels of {@code g}; redrawn only when
     * the size, the backdrop, the data range or the font change, as the histogram's long antialiased outline is
     * most of a paint's cost.
     */
    private BufferedImage background(Graphics2D g, Layout l) {
        Rectangle box = l.curveBox;
        double sx = g.getTransform().getScaleX(), sy = g.getTransform().getScaleY();
        BackgroundKey key = new BackgroundKey(
                new Rectangle(box),
                l.left,
                l.width,
                slider.getBackdrop(),
                slider.getDataRange(),
                slider.getFont(),
                sx,
                sy);
        if (key.equals(backgroundKey)) return background;
        background = new BufferedImage(
                Math.max(1, (int) Math.ceil(box.width * sx)),
                Math.max(1, (int) Math.ceil(box.height * sy)),
                BufferedImage.TYPE_INT_ARGB_PRE);
        Graphics2D b = background.createGraphics();
        antialias(b);
        b.scale(sx, sy);
        b.translate(-box.x, -box.y);
        Shape frame = curveFrame(box);
        b.setColor(EditorColors.plotBackground());
        b.fill(frame);
        b.clip(frame);
        if (slider.getBackdrop() != null) {
            Graphics2D h = (Graphics2D) b.create(l.left, box.y, l.width, box.height);
            slider.getBackdrop().paint(h, slider, l.width, box.height);
            h.dispose();
        }
        paintGrid(b, l);
        b.dispose();
        backgroundKey = key;
        return background;
    }

    /** Faint lines at quarters of opacity and of the value range, the value ones labelled in data units. */
    private void paintGrid(Graphics2D g, Layout l) {
        Rectangle box = l.curveBox;
        g.setColor(EditorColors.grid());
        for (int k = 1; k < 4; k++) {
            g.drawLine(box.x, l.y(k / 4.0), box.x + box.width, l.y(k / 4.0));
            g.drawLine(l.x(k / 4.0), box.y, l.x(k / 4.0), box.y + box.height);
        }
        g.setFont(slider.getFont().deriveFont(10f));
        FontMetrics fm = g.getFontMetrics();
        g.setColor(EditorColors.withAlpha(EditorColors.foreground(), 150));
        for (int k = 0; k <= 4; k++) {
            String label = DataValues.format(slider.getDataRange(), k / 4.0);
            int x = k == 0
                    ? l.left + 3
                    : k == 4 ? l.left + l.width - fm.stringWidth(label) - 3 : l.x(k / 4.0) - fm.stringWidth(label) / 2;
            g.drawString(label, x, box.y + fm.getAscent() + 2);
        }
    }

    private void paintDot(Graphics2D g, Layout l, ControlPoint p, boolean selected) {
        double x = l.xExact(p.position()), y = l.y(p.colour().a());
        if (selected) {
            g.setColor(EditorColors.accent());
            g.fill(circle(x, y, DOT_RADIUS + 3));
        }
        Shape dot = circle(x, y, DOT_RADIUS);
        g.setColor(RgbaColors.opaque(p.colour()));
        g.fill(dot);
        g.setStroke(new BasicStroke(1.5f));
        g.setColor(selected ? Color.WHITE : EditorColors.foreground());
        g.draw(dot);
    }

    private void paintStrip(Graphics2D g, Layout l) {
        Shape frame = new RoundRectangle2D.Float(l.left, l.stripTop, l.width, STRIP_HEIGHT, 6, 6);
        Shape clip = g.getClip();
        g.clip(frame);
        g.setPaint(Checkerboard.paint());
        g.fill(frame);
        g.drawImage(bakedStrip, l.left, l.stripTop, l.width, STRIP_HEIGHT, null);
        g.setClip(clip);
        g.setStroke(new BasicStroke(1));
        g.setColor(EditorColors.border());
        g.draw(frame);
    }

    private void paintThumbs(Graphics2D g, Layout l, TransferFunction1D tf) {
        for (int i : paintOrder(tf.indicesByPosition())) {
            ControlPoint p = tf.point(i);
            boolean selected = i == slider.getSelectedIndex();
            double x = l.xExact(p.position());
            Path2D.Double pointer = new Path2D.Double();
            pointer.moveTo(x, l.thumbTop);
            pointer.lineTo(x + THUMB_HALF_WIDTH, l.thumbTop + THUMB_HALF_WIDTH);
            pointer.lineTo(x + THUMB_HALF_WIDTH, l.thumbBottom);
            pointer.lineTo(x - THUMB_HALF_WIDTH, l.thumbBottom);
            pointer.lineTo(x - THUMB_HALF_WIDTH, l.thumbTop + THUMB_HALF_WIDTH);
            pointer.closePath();
            g.setColor(RgbaColors.opaque(p.colour()));
            g.fill(pointer);
            if (selected) {
                g.setStroke(new BasicStroke(2.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
                g.setColor(EditorColors.accent());
                g.draw(pointer);
                g.setStroke(new BasicStroke(1));
                g.setColor(Color.WHITE);
                g.draw(pointer);
                g.draw(new Line2D.Double(x, l.stripTop, x, l.thumbTop));
            } else {
                g.setStroke(new BasicStroke(1));
                g.setColor(EditorColors.foreground());
                g.draw(pointer);
            }
        }
    }

    /** Thumbs along the slider, the selected one last so that it is drawn on top. */
    private int[] paintOrder(int[] order) {
        int selected = slider.getSelectedIndex();
        int[] painted = new int[order.length];
        int n = 0;
        for (int i : order) if (i != selected) painted[n++] = i;
        if (n < order.length) painted[n] = selected;
        return painted;
    }

    private static Shape circle(double x, double y, double r) {
        return new Ellipse2D.Double(x - r, y - r, 2 * r, 2 * r);
    }

    // ---- geometry ----

    private TransferFunction1D tf() {
        return slider.getModel().getValue();
    }

    private Layout layout() {
        return new Layout(slider);
    }

    /** Where the parts lie at the slider's current size. */
    private static final class Layout {
        /** The track: x of value 0, and the pixels to value 1. */
        final int left, width;

        final Rectangle curveBox;
        final int stripTop, thumbTop, thumbBottom;

        Layout(JComponent c) {
            Insets in = c.getInsets();
            int margin = DOT_RADIUS + 3;
            left = in.left + margin;
            width = Math.max(1, c.getWidth() - in.left - in.right - 2 * margin);
            thumbBottom = c.getHeight() - in.bottom - 2;
            thumbTop = thumbBottom - THUMB_HEIGHT;
            stripTop = thumbTop - STRIP_HEIGHT;
            int top = in.top + 1;
            curveBox = new Rectangle(
                    in.left + 1,
                    top,
                    c.getWidth() - in.left - in.right - 2,
                    Math.max(2 * margin, stripTop - GAP - top));
        }

        int x(double position) {
            return (int) Math.round(xExact(position));
        }

        double xExact(double position) {
            return left + position * width;
        }

        double position(int x) {
            return DataValues.clampNormalized((x - left) / (double) width);
        }

        private int opacityBottom() {
            return curveBox.y + curveBox.height - DOT_RADIUS - 2;
        }

        private int opacityTop() {
            return curveBox.y + DOT_RADIUS + 2;
        }

        int y(double alpha) {
            return opacityBottom() - (int) Math.round(alpha * (opacityBottom() - opacityTop()));
        }

        double alpha(int y) {
            return DataValues.clampNormalized((opacityBottom() - y) / (double) (opacityBottom() - opacityTop()));
        }

        boolean inCurveBox(Point p) {
            return p.y < curveBox.y + curveBox.height;
        }

        /** Whether a dragged thumb is far enough above or below the slider to be removed. */
        boolean isFarOff(int y) {
            return y < curveBox.y - REMOVE_DISTANCE || y > thumbBottom + REMOVE_DISTANCE;
        }
    }

    private enum Part {
        THUMB,
        DOT
    }

    private record Hit(int index, Part part) {}

    /** The thumb or dot under {@code p}, the nearest if several; the selected one wins a tie, as it is drawn on top. */
    private Hit hitTest(Layout l, TransferFunction1D tf, Point p) {
        Hit best = null;
        double bestDistance = Double.POSITIVE_INFINITY;
        for (int i = 0; i < tf.size(); i++) {
            ControlPoint point = tf.point(i);
            double dx = Math.abs(p.x - l.xExact(point.position()));
            double dot = Math.hypot(dx, p.y - l.y(point.colour().a()));
            boolean preferred = i == slider.getSelectedIndex();
            if (dot <= DOT_RADIUS + 2 && (dot < bestDistance || dot == bestDistance && preferred)) {
                best = new Hit(i, Part.DOT);
                bestDistance = dot;
            }
            boolean underStrip = p.y >= l.stripTop && p.y <= l.thumbBottom + 2;
            if (underStrip && dx <= THUMB_HALF_WIDTH + 1 && (dx < bestDistance || dx == bestDistance && preferred)) {
                best = new Hit(i, Part.THUMB);
                bestDistance = dx;
            }
        }
        return best;
    }

    // ---- editing ----

    private void edit(TransferFunction1D changed) {
        slider.getModel().setValue(changed);
    }

    private void moveSelected(double delta) {
        int i = slider.getSelectedIndex();
        if (i < 0) return;
        ControlPoint p = tf().point(i);
        edit(tf().withPoint(i, p.withPosition(DataValues.clampNormalized(p.position() + delta))));
    }

    private void changeSelectedOpacity(double delta) {
        int i = slider.getSelectedIndex();
        if (i < 0) return;
        ControlPoint p = tf().point(i);
        edit(tf().withPoint(
                        i,
                        p.withColour(RgbaColors.withAlpha(
                                p.colour(),
                                DataValues.clampNormalized(p.colour().a() + delta)))));
    }

    /** Removes the selected thumb and selects its neighbour along the slider, so that Delete can be repeated. */
    void removeSelected() {
        int i = slider.getSelectedIndex();
        TransferFunction1D tf = tf();
        if (i < 0 || tf.size() == 1) return;
        int[] order = tf.indicesByPosition();
        int rank = rankOf(order, i);
        int neighbour = rank + 1 < order.length ? order[rank + 1] : order[rank - 1];
        edit(tf.withoutPoint(i));
        slider.setSelectedIndex(neighbour > i ? neighbour - 1 : neighbour);
    }

    /** Adds a thumb halfway between the selected one and its neighbour along the slider, with the TF's colour there. */
    private void insertBesideSelected() {
        int i = slider.getSelectedIndex();
        TransferFunction1D tf = tf();
        if (i < 0) return;
        int[] order = tf.indicesByPosition();
        int rank = rankOf(order, i);
        double here = tf.point(i).position();
        double there = rank + 1 < order.length
                ? tf.point(order[rank + 1]).position()
                : rank > 0 ? tf.point(order[rank - 1]).position() : (here < 0.5 ? 1 : 0);
        double at = (here + there) / 2;
        edit(tf.withAddedPoint(new ControlPoint(at, tf.evaluate(at))));
        slider.setSelectedIndex(tf.size());
    }

    private void selectAlong(int step) {
        int[] order = tf().indicesByPosition();
        int n = order.length, selected = slider.getSelectedIndex();
        int rank = selected < 0 ? (step > 0 ? 0 : n - 1) : Math.floorMod(rankOf(order, selected) + step, n);
        slider.setSelectedIndex(order[rank]);
    }

    private void selectRank(boolean last) {
        int[] order = tf().indicesByPosition();
        slider.setSelectedIndex(order[last ? order.length - 1 : 0]);
    }

    private static int rankOf(int[] order, int index) {
        for (int rank = 0; rank < order.length; rank++) if (order[rank] == index) return rank;
        throw new IllegalArgumentException("no thumb " + index);
    }

    /** Edits thumb {@code index}'s colour and opacity in the chooser dialog, as one edit. */
    void editColour(int index) {
        TransferFunction1D start = tf();
        ControlPoint p = start.point(index);
        RgbaChooser.edit(
                slider,
                "Thumb colour and opacity",
                slider.getModel(),
                p.colour(),
                c -> start.withPoint(index, p.withColour(c)));
    }

    private void editSelectedColour() {
        if (slider.getSelectedIndex() >= 0) editColour(slider.getSelectedIndex());
    }

    private void bindKeys(InputMap keys, ActionMap actions) {
        int shift = InputEvent.SHIFT_DOWN_MASK;
        Actions.bind(keys, actions, "nextThumb", () -> selectAlong(1), key(KeyEvent.VK_TAB, 0));
        Actions.bind(keys, actions, "previousThumb", () -> selectAlong(-1), key(KeyEvent.VK_TAB, shift));
        Actions.bind(keys, actions, "firstThumb", () -> selectRank(false), key(KeyEvent.VK_HOME, 0));
        Actions.bind(keys, actions, "lastThumb", () -> selectRank(true), key(KeyEvent.VK_END, 0));
        Actions.bind(
                keys,
                actions,
                "moveLeft",
                () -> moveSelected(-STEP),
                key(KeyEvent.VK_LEFT, 0),
                key(KeyEvent.VK_KP_LEFT, 0));
        Actions.bind(
                keys,
                actions,
                "moveRight",
                () -> moveSelected(STEP),
                key(KeyEvent.VK_RIGHT, 0),
                key(KeyEvent.VK_KP_RIGHT, 0));
        Actions.bind(keys, actions, "moveLeftFine", () -> moveSelected(-FINE_STEP), key(KeyEvent.VK_LEFT, shift));
        Actions.bind(keys, actions, "moveRightFine", () -> moveSelected(FINE_STEP), key(KeyEvent.VK_RIGHT, shift));
        Actions.bind(
                keys,
                actions,
                "raiseOpacity",
                () -> changeSelectedOpacity(OPACITY_STEP),
                key(KeyEvent.VK_UP, 0),
                key(KeyEvent.VK_KP_UP, 0));
        Actions.bind(
                keys,
                actions,
                "lowerOpacity",
                () -> changeSelectedOpacity(-OPACITY_STEP),
                key(KeyEvent.VK_DOWN, 0),
                key(KeyEvent.VK_KP_DOWN, 0));
        Actions.bind(
                keys,
                actions,
                "raiseOpacityFine",
                () -> changeSelectedOpacity(FINE_OPACITY_STEP),
                key(KeyEvent.VK_UP, shift));
        Actions.bind(
                keys,
                actions,
                "lowerOpacityFine",
                () -> changeSelectedOpacity(-FINE_OPACITY_STEP),
                key(KeyEvent.VK_DOWN, shift));
        Actions.bind(
                keys,
                actions,
                "removeThumb",
                this::removeSelected,
                key(KeyEvent.VK_DELETE, 0),
                key(KeyEvent.VK_BACK_SPACE, 0));
        Actions.bind(keys, actions, "insertThumb", this::insertBesideSelected, key(KeyEvent.VK_INSERT, 0));
        Actions.bind(
                keys,
                actions,
                "editColour",
                this::editSelectedColour,
                key(KeyEvent.VK_ENTER, 0),
                key(KeyEvent.VK_SPACE, 0));
    }

    private static KeyStroke key(int code, int modifiers) {
        return KeyStroke.getKeyStroke(code, modifiers);
    }

    /** The mouse: one drag at a time, applied to the TF as it was when the drag began. */
    private final class Handler extends MouseAdapter {
        /** The drag under way, or null. */
        private Drag drag;

        @Override
        public void mousePressed(MouseEvent e) {
            if (!SwingUtilities.isLeftMouseButton(e)) return;
            slider.requestFocusInWindow();
            if (e.getClickCount() > 1) return;
            Layout l = layout();
            TransferFunctionModel<TransferFunction1D> model = slider.getModel();
            TransferFunction1D tf = model.getValue();
            model.setValueIsAdjusting(true);
            Hit hit = hitTest(l, tf, e.getPoint());
            if (hit == null) {
                double position = l.position(e.getX());
                boolean inCurve = l.inCurveBox(e.getPoint());
                Rgba colour = inCurve
                        ? RgbaColors.withAlpha(tf.evaluate(position), l.alpha(e.getY()))
                        : tf.evaluate(position);
                tf = tf.withAddedPoint(new ControlPoint(position, colour));
                model.setValue(tf);
                hit = new Hit(tf.size() - 1, inCurve ? Part.DOT : Part.THUMB);
            }
            slider.setSelectedIndex(hit.index);
            ControlPoint p = tf.point(hit.index);
            int grabY = hit.part == Part.DOT ? e.getY() - l.y(p.colour().a()) : 0;
            drag = new Drag(tf, hit.index, hit.part, e.getX() - l.x(p.position()), grabY);
        }

        @Override
        public void mouseDragged(MouseEvent e) {
            if (drag == null) return;
            Layout l = layout();
            ControlPoint p = drag.start.point(drag.index).withPosition(l.position(e.getX() - drag.grabX));
            TransferFunction1D changed;
            if (drag.part == Part.DOT) {
                changed = drag.start.withPoint(
                        drag.index, p.withColour(RgbaColors.withAlpha(p.colour(), l.alpha(e.getY() - drag.grabY))));
            } else if (l.isFarOff(e.getY()) && drag.start.size() > 1) {
                changed = drag.start.withoutPoint(drag.index);
            } else {
                changed = drag.start.withPoint(drag.index, p);
            }
            slider.getModel().setValue(changed);
            slider.setSelectedIndex(changed.size() == drag.start.size() ? drag.index : -1);
        }

        @Override
        public void mouseReleased(MouseEvent e) {
            if (drag == null) return;
            drag = null;
            slider.getModel().setValueIsAdjusting(false);
        }

        @Override
        public void mouseClicked(MouseEvent e) {
            if (!SwingUtilities.isLeftMouseButton(e) || e.getClickCount() != 2) return;
            Hit hit = hitTest(layout(), tf(), e.getPoint());
            if (hit != null) SwingUtilities.invokeLater(() -> editColour(hit.index));
        }

        @Override
        public void mouseMoved(MouseEvent e) {
            Layout l = layout();
            TransferFunction1D tf = tf();
            Hit hit = hitTest(l, tf, e.getPoint());
            double position = hit != null ? tf.point(hit.index).position() : l.position(e.getX());
            Rgba c = hit != null ? tf.point(hit.index).colour() : tf.evaluate(position);
            slider.setToolTipText(String.format(
                    Locale.ROOT,
                    "%s %s · opacity %.3f · rgb %d %d %d",
                    hit != null ? "Thumb at" : "Value",
                    DataValues.format(slider.getDataRange(), position),
                    c.a(),
                    Math.round(c.r() * 255),
                    Math.round(c.g() * 255),
                    Math.round(c.b() * 255)));
            slider.setCursor(hit != null ? Cursor.getPredefinedCursor(Cursor.HAND_CURSOR) : Cursor.getDefaultCursor());
        }
    }

    /**
     * A drag of one thumb from the TF {@code start} it began on; {@code grabX, grabY} keep the pointer where it
     * took hold of the thumb or dot, so that the thumb does not jump to it.
     */
    private record Drag(TransferFunction1D start, int index, Part part, int grabX, int grabY) {}
}
