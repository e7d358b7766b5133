package tiger.ui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Path2D;
import java.util.List;
import java.util.Objects;
import javax.swing.JComponent;
import javax.swing.JLayer;
import javax.swing.plaf.LayerUI;
import tiger.math.Vec3;
import tiger.render.OrientationCube;
import tiger.render.OrientationLabels;

/**
 * Draws a view's patient orientation over it, as clinical viewers do: the direction each edge points to, written
 * at the middle of the edge, and, for a 3D view, the {@link OrientationCube} in the lower right corner. With no
 * orientation set (a volume without an affine) it draws nothing, and the view looks as it would without it. EDT only.
 *
 * @serial exclude
 */
final class OrientationOverlay extends LayerUI<JComponent> {
    private static final long serialVersionUID = 1L;
    /** The cube's side on screen, in pixels, and its distance from the view's edges. */
    private static final int CUBE_SIZE = 72, CUBE_MARGIN = 14, LABEL_MARGIN = 8;

    private static final Color TEXT = new Color(255, 236, 150), SHADOW = new Color(0, 0, 0, 170);

    private transient OrientationLabels labels;
    private transient List<OrientationCube.Face> cube = List.of();
    private transient JLayer<?> layer;

    /** The 3D view wrapped in a layer whose overlay follows each frame shown: its camera, and its volume's affine. */
    static JLayer<JComponent> over(VolumeView view, OrientationOverlay overlay) {
        JLayer<JComponent> l = new JLayer<>(view, overlay);
        // the view fills the layer: opaque, a repaint starts at the layer, not at the tabs and window around it
        l.setOpaque(true);
        view.addFrameListener(f -> {
            boolean oriented = f.volume().affine().isPresent();
            overlay.show(
                    oriented ? OrientationLabels.ofView(f.settings().camera()) : null,
                    oriented ? OrientationCube.visibleFaces(f.settings().camera()) : List.of());
        });
        return l;
    }

    /**
     * Shows {@code edges} and {@code faces}, or nothing when {@code edges} is null.
     * @param edges the directions of the view's edges, or null
     * @param faces the cube's visible faces, empty for none
     */
    void show(OrientationLabels edges, List<OrientationCube.Face> faces) {
        List<OrientationCube.Face> next = List.copyOf(faces);
        // unchanged (a TF edit): the layer paints over the new frame anyway, as it is the frame's painting origin
        if (Objects.equals(edges, labels) && next.equals(cube)) return;
        labels = edges;
        cube = next;
        if (layer != null) layer.repaint();
    }

    OrientationLabels labels() {
        return labels;
    }

    List<OrientationCube.Face> cube() {
        return cube;
    }

    @Override
    public void installUI(JComponent c) {
        super.installUI(c);
        layer = (JLayer<?>) c;
    }

    @Override
    public void uninstallUI(JComponent c) {
        layer = null;
        super.uninstallUI(c);
    }

    @Override
    public void paint(Graphics g, JComponent c) {
        super.paint(g, c);
        if (labels == null) return;
        Graphics2D g2 = (Graphics2D) g.create();
        try {
            g2.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g2.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g2.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 16));
            int w = c.getWidth(), h = c.getHeight();
            FontMetrics fm = g2.getFontMetrics();
            int midY = h / 2 + (fm.getAscent() - fm.getDescent()) / 2;
            text(g2, labels.left(), LABEL_MARGIN, midY);
            text(g2, labels.right(), w - LABEL_MARGIN - fm.stringWidth(labels.right()), midY);
            text(g2, labels.top(), (w - fm.stringWidth(labels.top())) / 2, LABEL_MARGIN + fm.getAscent());
            text(g2, labels.bottom(), (w - fm.stringWidth(labels.bottom())) / 2, h - LABEL_MARGIN - fm.getDescent());
            if (!cube.isEmpty()) paintCube(g2, w - CUBE_MARGIN - CUBE_SIZE / 2.0, h - CUBE_MARGIN - CUBE_SIZE / 2.0);
        } finally {
            g2.dispose();
        }
    }

    private static void text(Graphics2D g, String s, int x, int y) {
        g.setColor(SHADOW);
        g.drawString(s, x + 1, y + 1);
        g.setColor(TEXT);
        g.drawString(s, x, y);
    }

    /** The cube centred on (cx, cy): a half-edge of size/(2√3), so that it fits the size seen from any side. */
    private void paintCube(Graphics2D g, double cx, double cy) {
        double unit = CUBE_SIZE / (2 * Math.sqrt(3));
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 13));
        FontMetrics fm = g.getFontMetrics();
        g.setStroke(new BasicStroke(1.2f));
        for (OrientationCube.Face f : cube) {
            Path2D.Double outline = new Path2D.Double();
            for (Vec3 p : f.corners()) {
                double x = cx + p.x() * unit, y = cy - p.y() * unit;
                if (outline.getCurrentPoint() == null) outline.moveTo(x, y);
                else outline.lineTo(x, y);
            }
            outline.closePath();
            g.setColor(shade(faceColour(f.normal()), 0.45 + 0.55 * f.facing()));
            g.fill(outline);
            g.setColor(SHADOW);
            g.draw(outline);
            if (f.facing() > 0.3) { // a label on a face seen nearly edge-on would not be legible
                Vec3 centre = f.centre();
                g.setColor(Color.WHITE);
                g.drawString(f.label(), (float) (cx + centre.x() * unit - fm.stringWidth(f.label()) / 2.0), (float)
                        (cy - centre.y() * unit + (fm.getAscent() - fm.getDescent()) / 2.0));
            }
        }
    }

    /** Left–right faces red, superior–inferior blue, anterior–posterior green, as the display frame's x, y, z. */
    private static Color faceColour(Vec3 normal) {
        if (normal.x() != 0) return new Color(190, 70, 70);
        return normal.y() != 0 ? new Color(70, 100, 200) : new Color(60, 150, 80);
    }

    private static Color shade(Color c, double k) {
        return new Color((int) (c.getRed() * k), (int) (c.getGreen() * k), (int) (c.getBlue() * k));
    }
}
