package tiger.ui;

import java.awt.AlphaComposite;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.geom.AffineTransform;
import java.awt.image.BufferedImage;

/**
 * An image in the JVM that an editor paints into and then shows in one blit. Under X11 (Xvfb included) Java2D's
 * XRender pipeline sends each antialiased shape, text run and colour change to the X server as requests of their
 * own, so the 1D editor (a fill of one-pixel columns, a histogram outline of 512 segments) kept the event thread
 * 15-60 ms a repaint under Xvfb during a TF drag; drawn here by Java2D's software loops, the picture costs a few
 * milliseconds of CPU and one image upload. The image has the
 * component's size in device pixels, so it stays sharp on a scaled screen. EDT only.
 */
final class Backbuffer {
    private BufferedImage image;
    private double scaleX = 1, scaleY = 1;

    /**
     * A graphics onto this buffer for a {@code width}×{@code height} component painted through {@code target}: in
     * component coordinates, clipped to {@code target}'s clip and cleared there. Dispose it, then
     * {@link #show}.
     */
    Graphics2D begin(Graphics2D target, int width, int height) {
        AffineTransform device = target.getTransform();
        scaleX = device.getScaleX();
        scaleY = device.getScaleY();
        int w = Math.max(1, (int) Math.ceil(width * scaleX)), h = Math.max(1, (int) Math.ceil(height * scaleY));
        if (image == null || image.getWidth() != w || image.getHeight() != h) {
            image = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB_PRE);
        }
        Graphics2D g = image.createGraphics();
        g.scale(scaleX, scaleY);
        Rectangle clip = target.getClipBounds();
        g.clip(clip != null ? clip : new Rectangle(0, 0, width, height));
        g.setComposite(AlphaComposite.Clear);
        g.fill(g.getClip());
        g.setComposite(AlphaComposite.SrcOver);
        return g;
    }

    /** Draws the buffer, as {@link #begin} left it, into {@code target} over a {@code width}×{@code height} box. */
    void show(Graphics2D target, int width, int height) {
        target.drawImage(image, 0, 0, width, height, null);
    }
}
