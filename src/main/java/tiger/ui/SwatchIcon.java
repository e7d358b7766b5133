package tiger.ui;

import java.awt.Component;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.RoundRectangle2D;
import javax.swing.Icon;
import tiger.math.Rgba;

/**
 * A colour and its opacity as an icon: the left half opaque, the right half as translucent as the opacity, over a
 * checkerboard. The owner repaints after {@link #setColour}.
 */
final class SwatchIcon implements Icon {
    private final int width, height;
    private Rgba colour;

    SwatchIcon(int width, int height, Rgba colour) {
        this.width = width;
        this.height = height;
        this.colour = colour;
    }

    void setColour(Rgba newColour) {
        colour = newColour;
    }

    @Override
    public void paintIcon(Component c, Graphics graphics, int x, int y) {
        Graphics2D g = (Graphics2D) graphics.create();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.translate(x, y);
        RoundRectangle2D box = new RoundRectangle2D.Float(0.5f, 0.5f, width - 1, height - 1, 6, 6);
        g.clip(box);
        g.setPaint(Checkerboard.paint());
        g.fill(box);
        if (c.isEnabled()) {
            g.setColor(RgbaColors.opaque(colour));
            g.fillRect(0, 0, width / 2, height);
            g.setColor(RgbaColors.toColor(colour));
            g.fillRect(width / 2, 0, width - width / 2, height);
        }
        g.setClip(null);
        g.setColor(EditorColors.border());
        g.draw(box);
        g.dispose();
    }

    @Override
    public int getIconWidth() {
        return width;
    }

    @Override
    public int getIconHeight() {
        return height;
    }
}
