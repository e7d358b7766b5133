package tiger.ui;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Path2D;
import javax.swing.Painter;

/**
 * Paints a histogram of normalized values as a filled outline on a log scale ({@link LogScale}), across the whole
 * width it is given: bin {@code i} of {@code n} covers values {@code [i/n, (i+1)/n)}.
 */
final class HistogramPainter implements Painter<Object> {
    private final long[] counts;
    private final LogScale scale;

    HistogramPainter(long[] counts) {
        if (counts.length == 0) throw new IllegalArgumentException("a histogram needs at least one bin");
        this.counts = counts.clone();
        scale = new LogScale(LogScale.max(counts));
    }

    @Override
    public void paint(Graphics2D g, Object object, int width, int height) {
        int n = counts.length;
        Path2D.Double outline = new Path2D.Double();
        outline.moveTo(0, height);
        for (int i = 0; i < n; i++) {
            double top = height * (1 - scale.of(counts[i]));
            outline.lineTo(width * (double) i / n, top);
            outline.lineTo(width * (double) (i + 1) / n, top);
        }
        outline.lineTo(width, height);
        outline.closePath();
        Color ink = EditorColors.foreground();
        g.setColor(EditorColors.withAlpha(ink, 46));
        g.fill(outline);
        g.setColor(EditorColors.withAlpha(ink, 90));
        g.draw(outline);
    }
}
