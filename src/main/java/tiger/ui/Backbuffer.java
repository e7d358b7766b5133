package tiger.ui;

import java.awt.AlphaComposite;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.geom.AffineTransform;
import java.awt.image.BufferedImage;
import javax.swing.JComponent;

/**
 * An opaque image in the JVM that an editor paints into and then shows in one blit. Under X11 (Xvfb included)
 * Java2D's XRender pipeline sends each antialiased shape, text run and colour change to the X server as requests of
 * their own, so the 1D editor (a fill of one-pixel columns, a histogram outline of 512 segments) kept the event
 * thread 15-60 ms a repaint under Xvfb during a TF drag; drawn here by Java2D's software loops, the picture costs a
 * few milliseconds of CPU and one image upload. The image is opaque and copied with {@link AlphaComposite#Src}:
 * a translucent one went through XRender's general mask blit, through a temporary pixmap, on every paint. The
 * component using it is therefore opaque, its background filled here. The image has the component's size in device
 * pixels, so it stays sharp on a scaled screen. EDT only.
 */
final class Backbuffer {
    private BufferedImage image;

    /**
     * A graphics onto this buffer for component {@code c} painted through {@code target}: in component coordinates,
     * clipped to {@code target}'s clip and filled there with {@code c}'s background. Dispose it, then {@link #show}.
     */
    Graphics2D begin(Graphics2D target, JComponent c) {
        AffineTransform device = target.getTransform();
        double scaleX = device.getScaleX(), scaleY = device.getScaleY();
        int w = Math.max(1, (int) Math.ceil(c.getWidth() * scaleX));
        int h = Math.max(1, (int) Math.ceil(c.getHeight() * scaleY));
        if (image == null || image.getWidth() != w || image.getHeight() != h) {
            image = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        }
        Graphics2D g = image.createGraphics();
        g.scale(scaleX, scaleY);
        Rectangle clip = target.getClipBounds();
        g.clip(clip != null ? clip : new Rectangle(0, 0, c.getWidth(), c.getHeight()));
        g.setColor(c.getBackground());
        g.fill(g.getClip());
        return g;
    }

    /**
     * Copies the part of the buffer under {@code target}'s clip, as {@link #begin} left it, into {@code target} over
     * component {@code c}'s box: only that part travels to the X server (an edit's repaint is a few columns).
     */
    void show(Graphics2D target, JComponent c) {
        Rectangle box = new Rectangle(0, 0, c.getWidth(), c.getHeight()), clip = target.getClipBounds();
        Rectangle area = clip != null ? clip.intersection(box) : box;
        if (area.isEmpty()) return;
        double sx = (double) image.getWidth() / c.getWidth(), sy = (double) image.getHeight() / c.getHeight();
        Graphics2D g = (Graphics2D) target.create();
        try {
            g.setComposite(AlphaComposite.Src);
            g.drawImage(
                    image,
                    area.x,
                    area.y,
                    area.x + area.width,
                    area.y + area.height,
                    (int) Math.floor(area.x * sx),
                    (int) Math.floor(area.y * sy),
                    (int) Math.ceil((area.x + area.width) * sx),
                    (int) Math.ceil((area.y + area.height) * sy),
                    null);
        } finally {
            g.dispose();
        }
    }
}
