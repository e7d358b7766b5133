package tiger.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.awt.GraphicsEnvironment;
import java.awt.Image;
import java.awt.image.BufferedImage;
import java.awt.image.VolatileImage;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * A frame put on the screen's side holds the frame's pixels exactly (a copy, no blending or conversion: the view
 * must show the one-shot image bit for bit), and the two screen images alternate, so the one the EDT shows is not
 * written by the next upload. Exact on a 24-bit screen, as the tests' Xvfb has.
 */
@Tag("ui")
class FrameUploadTest {
    @Test
    void anUploadedFrameHoldsItsPixelsAndTheImagesAlternate() {
        FrameUpload upload = new FrameUpload(GraphicsEnvironment.getLocalGraphicsEnvironment()
                .getDefaultScreenDevice()
                .getDefaultConfiguration());
        BufferedImage a = frame(97, 61, 1), b = frame(97, 61, 2);
        Image first = upload.upload(a), second = upload.upload(b), third = upload.upload(a);
        assertNotSame(first, second, "the second frame went into the image the EDT shows");
        assertSame(first, third, "two images take turns");
        assertEquals(0, differing(a, ((VolatileImage) third).getSnapshot()), "pixels that differ from the frame");
        assertEquals(0, differing(b, ((VolatileImage) second).getSnapshot()), "pixels that differ from the frame");
    }

    /** A 24-bit frame where every pixel differs from its neighbours, so a shift or filter would show. */
    private static BufferedImage frame(int w, int h, int seed) {
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) img.setRGB(x, y, mix(x, y, seed));
        return img;
    }

    private static int mix(int x, int y, int seed) {
        return ((x * 13 + seed * 50) & 0xff) << 16 | ((y * 29 + seed) & 0xff) << 8 | ((x * y + seed * 90) & 0xff);
    }

    private static int differing(BufferedImage expected, BufferedImage actual) {
        int n = 0;
        for (int y = 0; y < expected.getHeight(); y++)
            for (int x = 0; x < expected.getWidth(); x++)
                if ((expected.getRGB(x, y) & 0xffffff) != (actual.getRGB(x, y) & 0xffffff)) n++;
        return n;
    }
}
