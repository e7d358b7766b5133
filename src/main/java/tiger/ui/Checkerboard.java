package tiger.ui;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.Paint;
import java.awt.Rectangle;
import java.awt.TexturePaint;
import java.awt.image.BufferedImage;

/** The grey checkerboard drawn under translucent colours, which makes their opacity visible. */
final class Checkerboard {
    private static final int CELL = 6;
    private static final Paint PAINT = createPaint();

    private Checkerboard() {}

    /** A paint of mid-grey cells, anchored at the origin, that shows both dark and light colours. */
    static Paint paint() {
        return PAINT;
    }

    private static Paint createPaint() {
        BufferedImage tile = new BufferedImage(2 * CELL, 2 * CELL, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = tile.createGraphics();
        g.setColor(new Color(0x9a9a9a));
        g.fillRect(0, 0, 2 * CELL, 2 * CELL);
        g.setColor(new Color(0x6a6a6a));
        g.fillRect(0, 0, CELL, CELL);
        g.fillRect(CELL, CELL, CELL, CELL);
        g.dispose();
        return new TexturePaint(tile, new Rectangle(0, 0, 2 * CELL, 2 * CELL));
    }
}
