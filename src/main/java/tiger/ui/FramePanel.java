package tiger.ui;

import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Image;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.awt.image.VolatileImage;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JComponent;

/**
 * Paints a {@link VolumeView}'s frames on the EDT: the latest image, centred and scaled to fit (a frame of the
 * component's size is drawn pixel for pixel), or the message of an error that stopped frames from rendering.
 */
final class FramePanel extends JComponent {
    private static final long serialVersionUID = 1L;
    private static final Color BACKGROUND = new Color(26, 26, 26);

    private transient BufferedImage image;
    /** {@link #image} as {@link FrameUpload} put it on the screen's side, or the image itself. */
    private transient Image shown;

    private String error;

    FramePanel() {
        setOpaque(true);
        setFocusable(true);
    }

    /**
     * Shows {@code img}, painted from {@code uploaded}, the same pixels on the screen's side, while that holds them.
     */
    void showImage(BufferedImage img, Image uploaded) {
        image = img;
        shown = uploaded;
        error = null;
        repaint();
    }

    void showError(String message) {
        error = message;
        repaint();
    }

    /** The message shown instead of a frame, or null. */
    String error() {
        return error;
    }

    @Override
    protected void paintComponent(Graphics g) {
        g.setColor(BACKGROUND);
        g.fillRect(0, 0, getWidth(), getHeight());
        if (image != null && error == null) {
            double scale = Math.min((double) getWidth() / image.getWidth(), (double) getHeight() / image.getHeight());
            int w = (int) Math.round(image.getWidth() * scale), h = (int) Math.round(image.getHeight() * scale);
            Image src = shown instanceof VolatileImage v && v.contentsLost() ? image : shown;
            g.drawImage(src, (getWidth() - w) / 2, (getHeight() - h) / 2, w, h, null);
        }
        if (error != null) paintMessage((Graphics2D) g);
    }

    private void paintMessage(Graphics2D g) {
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setFont(
                getFont() != null ? getFont().deriveFont(Font.PLAIN, 13f) : new Font(Font.SANS_SERIF, Font.PLAIN, 13));
        FontMetrics fm = g.getFontMetrics();
        List<String> lines = wrap("The view cannot render: " + error, fm, Math.max(100, getWidth() - 40));
        g.setColor(new Color(255, 140, 120));
        int y = 20 + fm.getAscent();
        for (String line : lines) {
            g.drawString(line, 20, y);
            y += fm.getHeight();
        }
    }

    private static List<String> wrap(String text, FontMetrics fm, int width) {
        List<String> lines = new ArrayList<>();
        for (String paragraph : text.split("\n")) {
            StringBuilder line = new StringBuilder();
            for (String word : paragraph.split(" ")) {
                if (line.length() > 0 && fm.stringWidth(line + " " + word) > width) {
                    lines.add(line.toString());
                    line.setLength(0);
                }
                if (line.length() > 0) line.append(' ');
                line.append(word);
            }
            lines.add(line.toString());
        }
        return lines;
    }
}
