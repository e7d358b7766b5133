package tiger.ui;

import java.awt.AlphaComposite;
import java.awt.Graphics2D;
import java.awt.GraphicsConfiguration;
import java.awt.Image;
import java.awt.image.BufferedImage;
import java.awt.image.VolatileImage;

/**
 * Copies each frame into an image of the screen's own (a pixmap of the X server under X11) on the render thread,
 * so that the EDT paints a frame with a copy inside the X server. Drawn from the JVM's memory, Java2D's XRender
 * pipeline sends the whole frame to the X server on every paint (640×640 pixels are 1.6 MB), and the EDT held the
 * window's tree lock 25-90 ms a frame doing it under Xvfb on a loaded machine. Two images alternate: the render
 * thread writes one while the EDT shows the other, which holds because the render thread starts no frame before
 * the EDT has taken the last one ({@link VolumeView}). One per frame loop, used on its render thread only.
 */
final class FrameUpload {
    private final GraphicsConfiguration screen;
    private final VolatileImage[] images = new VolatileImage[2];
    private int next;

    /** Uploads into images compatible with {@code screen}, the view's configuration when it was added. */
    FrameUpload(GraphicsConfiguration screen) {
        this.screen = screen;
    }

    /**
     * {@return {@code frame} on the screen's side, or {@code frame} itself when the screen lost that image; a lost
     * image (a display change) is also seen by the painter through {@link VolatileImage#contentsLost}}
     */
    Image upload(BufferedImage frame) {
        VolatileImage v = images[next];
        if (v == null
                || v.getWidth() != frame.getWidth()
                || v.getHeight() != frame.getHeight()
                || v.validate(screen) == VolatileImage.IMAGE_INCOMPATIBLE) {
            if (v != null) v.flush();
            v = screen.createCompatibleVolatileImage(frame.getWidth(), frame.getHeight());
            images[next] = v;
        }
        Graphics2D g = v.createGraphics();
        try {
            g.setComposite(AlphaComposite.Src);
            g.drawImage(frame, 0, 0, null);
        } finally {
            g.dispose();
        }
        if (v.contentsLost()) return frame;
        next = 1 - next;
        return v;
    }
}
